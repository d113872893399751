// Issue 14 §1: moving a joint in Edit mode moves that joint only (unless "Move children too"), and the rig
// commands decompose matrices with packages/skeleton's matrixToTransform (gl-matrix's getRotation is wrong
// under non-uniform scale).
import { describe, expect, it } from 'vitest';
import { quat } from 'gl-matrix';
import { createSkeleton, RigRuntime, type RigDocument, type Vec3 } from '@bonework/skeleton';
import { addBonesIn, boneRoll, moveJointIn, restHead, setRestMirroredIn } from '../src/commands/rigCommands';
import { editStateOf, emptyDocument, type EditState } from '../src/model/editState';
import { rigOptions, rigOptionsStore } from '../src/rigging/rigOptions';
import { makeRig } from './fixtures';
import { unriggedHumanoid } from '../../../scripts/make-unrigged-sample';

const OFF = { mirror: false };
const close = (a: ArrayLike<number>, b: ArrayLike<number>, digits = 5) => {
  for (let k = 0; k < 3; k++) expect(a[k]).toBeCloseTo(b[k], digits);
};
const distance = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** Shoulder → Elbow → Wrist on the left, mirrored to the right. */
function arm(mirror: boolean): EditState {
  let s = editStateOf(unriggedHumanoid());
  s = addBonesIn(s, { parent: null, head: [0.2, 1.42, 0], stem: 'Shoulder' }, { mirror });
  const l = mirror ? '.L' : '';
  s = addBonesIn(s, { parent: `Shoulder${l}`, head: [0.45, 1.42, 0], stem: 'Elbow' }, { mirror });
  s = addBonesIn(s, { parent: `Elbow${l}`, head: [0.7, 1.42, 0], stem: 'Wrist' }, { mirror });
  return s;
}

/** The rest that the Edit-mode G drag hands to setRestMirroredIn: the same rest with a new translation. */
function grabbed(s: EditState, name: string, by: Vec3) {
  const bone = s.rig.skeleton.bones.find((b) => b.name === name)!;
  const t = bone.rest.translation;
  return { ...bone.rest, translation: [t[0] + by[0], t[1] + by[1], t[2] + by[2]] as Vec3 };
}

describe('Edit-mode G on a joint', () => {
  it('moves the joint only: the child keeps its world position, the bone above gets shorter', () => {
    const s = arm(false);
    const sk = s.rig.skeleton;
    const wrist = restHead(sk, 'Wrist');
    const next = setRestMirroredIn(s, 'Elbow', grabbed(s, 'Elbow', [0, -0.1, 0]), rigOptions());
    expect(distance(restHead(next.rig.skeleton, 'Elbow'), restHead(sk, 'Elbow'))).toBeCloseTo(0.1, 5);
    close(restHead(next.rig.skeleton, 'Wrist'), wrist);
    // The shoulder points its +Y at the elbow, so -0.1 along it shortens the shoulder bone by 0.1.
    expect(distance(restHead(next.rig.skeleton, 'Shoulder'), restHead(next.rig.skeleton, 'Elbow'))).toBeCloseTo(
      distance(restHead(sk, 'Shoulder'), restHead(sk, 'Elbow')) - 0.1,
      5,
    );
  });

  it('with "Move children too" the subtree moves with it', () => {
    const s = arm(false);
    const wrist = restHead(s.rig.skeleton, 'Wrist');
    rigOptionsStore.getState().setWithChildren(true);
    try {
      expect(rigOptions().withChildren).toBe(true);
      const elbow = restHead(s.rig.skeleton, 'Elbow');
      const next = setRestMirroredIn(s, 'Elbow', grabbed(s, 'Elbow', [0.03, -0.1, 0]), rigOptions());
      const moved = restHead(next.rig.skeleton, 'Elbow');
      expect(distance(moved, elbow)).toBeGreaterThan(0.1);
      close(
        restHead(next.rig.skeleton, 'Wrist'),
        [0, 1, 2].map((k) => wrist[k] + moved[k] - elbow[k]),
      );
    } finally {
      rigOptionsStore.getState().setWithChildren(false);
    }
    expect(rigOptions().withChildren).toBe(false);
  });

  it('with X-mirror the twin moves alone too, and its child stays', () => {
    const s = arm(true);
    const wristR = restHead(s.rig.skeleton, 'Wrist.R');
    const next = moveJointIn(s, 'Elbow.L', [0.4, 1.3, 0.05], { mirror: true });
    close(restHead(next.rig.skeleton, 'Elbow.R'), [-0.4, 1.3, 0.05]);
    close(restHead(next.rig.skeleton, 'Wrist.R'), wristR);
    close(restHead(next.rig.skeleton, 'Wrist.L'), [0.7, 1.42, 0]);
  });

  it('a bound mesh keeps its rest shape while only the joint moves', () => {
    const s = editStateOf(makeRig());
    const shape = (rig: RigDocument) => {
      const runtime = new RigRuntime(rig).evaluate(null, 0);
      const out = new Float32Array(rig.meshes[0].primitives[0].positions.length);
      runtime.skinPrimitive(0, 0, out, null);
      return out;
    };
    const head = restHead(s.rig.skeleton, 'Head');
    const next = moveJointIn(s, 'Spine', [0.2, 2.4, 0.3], OFF);
    close(restHead(next.rig.skeleton, 'Spine'), [0.2, 2.4, 0.3]);
    close(restHead(next.rig.skeleton, 'Head'), head);
    const before = shape(s.rig),
      after = shape(next.rig);
    for (let k = 0; k < before.length; k++) expect(after[k]).toBeCloseTo(before[k], 4);
  });
});

describe('adding a bone under the node that carries a mesh', () => {
  it('does not turn the node to point at the bone: the unbound mesh stays where it is', () => {
    const s = editStateOf(unriggedHumanoid());
    const carrier = s.rig.instances[0].node;
    const rest = s.rig.skeleton.bones.find((b) => b.name === carrier)!.rest;
    const next = addBonesIn(s, { parent: carrier, head: [0.3, 1.2, 0.1] }, OFF);
    expect(next.rig.skeleton.bones.find((b) => b.name === carrier)!.rest).toEqual(rest);
    close(restHead(next.rig.skeleton, 'Bone'), [0.3, 1.2, 0.1]);
  });
});

describe('rig commands decompose matrices with matrixToTransform', () => {
  it('the roll of a bone under the non-uniform scale (2, 1, 1) is the roll it was given', () => {
    const roll = quat.setAxisAngle(quat.create(), [0, 1, 0], (30 * Math.PI) / 180);
    const skeleton = createSkeleton([
      {
        name: 'Stretched',
        parent: null,
        rest: { translation: [0, 1, 0], rotation: [roll[0], roll[1], roll[2], roll[3]], scale: [2, 1, 1] },
      },
    ]);
    expect(boneRoll(skeleton, 'Stretched')).toBeCloseTo(30, 3);
  });

  it('extruding under a node scaled (2, 1, 1) and turned 60° puts each joint where it was clicked', () => {
    const turn = quat.setAxisAngle(quat.create(), [0, 0, 1], Math.PI / 3);
    const doc = emptyDocument();
    let s = editStateOf({
      ...doc,
      skeleton: createSkeleton([
        {
          name: 'Armature',
          parent: null,
          rest: { translation: [0, 0, 0], rotation: [turn[0], turn[1], turn[2], turn[3]], scale: [2, 1, 1] },
        },
      ]),
      scenes: [{ name: 'Scene', roots: ['Armature'] }],
    });
    s = addBonesIn(s, { parent: 'Armature', head: [0.1, 1, 0], stem: 'A' }, OFF);
    s = addBonesIn(s, { parent: 'A', head: [0.3, 1.5, 0.2], stem: 'B' }, OFF);
    s = addBonesIn(s, { parent: 'B', head: [0.2, 2, 0.4], stem: 'C' }, OFF);
    close(restHead(s.rig.skeleton, 'B'), [0.3, 1.5, 0.2], 4);
    close(restHead(s.rig.skeleton, 'C'), [0.2, 2, 0.4], 4);
  });
});
