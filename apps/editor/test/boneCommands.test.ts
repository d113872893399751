import { describe, expect, it } from 'vitest';
import { quat } from 'gl-matrix';
import { RigRuntime, restWorldMatrices, SkeletonError, type RigDocument } from '@bonework/skeleton';
import { deleteBoneIn, mergeJoint, renameBoneIn, reparentBoneIn, setBoneRestIn } from '../src/commands/boneCommands';
import { CommandError } from '../src/commands/command';
import { setBonePoseIn } from '../src/commands/poseCommands';
import { addTemplateIn, meshBounds, restHead, setRestMirroredCommand } from '../src/commands/rigCommands';
import { editStateOf } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';
import { makeRig } from './fixtures';
import { unriggedHumanoid } from '../../../scripts/make-unrigged-sample';

/** World-space vertices of the mesh with every bone at rest. */
function restShape(rig: RigDocument): Float32Array {
  const runtime = new RigRuntime(rig).evaluate(null, 0);
  const out = new Float32Array(rig.meshes[0].primitives[0].positions.length);
  runtime.skinPrimitive(0, 0, out, null);
  return out;
}

function worldOf(rig: RigDocument, name: string): Float32Array {
  const i = rig.skeleton.bones.findIndex((b) => b.name === name);
  return restWorldMatrices(rig.skeleton).slice(16 * i, 16 * i + 16);
}

function expectClose(a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-5) {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++)
    expect(Math.abs(a[i] - b[i]), `component ${i}: ${a[i]} vs ${b[i]}`).toBeLessThan(eps);
}

describe('rename', () => {
  it('renames the bone everywhere it is referenced and leaves the input untouched', () => {
    const state = setBonePoseIn(editStateOf(makeRig()), 'Spine', {
      translation: [0, 0, 0],
      rotation: [0, 0, 0, 1],
      scale: [2, 2, 2],
    });
    const next = renameBoneIn(state, 'Spine', 'Chest');
    const rig = next.rig;
    expect(rig.skeleton.bones.map((b) => b.name)).toEqual(['Body', 'Root', 'Hip', 'Chest', 'Head', 'Leg']);
    expect(rig.skins[0].joints).toEqual(['Hip', 'Chest', 'Head', 'Leg']);
    expect(rig.clips[0].tracks.map((t) => t.target)).toEqual(['Chest', 'Head']);
    expect(Object.keys(next.pose)).toEqual(['Chest']);
    expect(state.rig.skeleton.bones[3].name).toBe('Spine');
    expect(state.rig.skins[0].joints[1]).toBe('Spine');
    // Structural sharing: the mesh data is not copied.
    expect(rig.meshes).toBe(state.rig.meshes);
  });

  it('renames instance nodes, scene roots and the skin root', () => {
    const a = renameBoneIn(editStateOf(makeRig()), 'Body', 'Character').rig;
    expect(a.instances[0].node).toBe('Character');
    expect(a.scenes[0].roots).toEqual(['Character', 'Root']);
    const b = renameBoneIn(editStateOf(makeRig()), 'Hip', 'Pelvis').rig;
    expect(b.skins[0].skeletonRoot).toBe('Pelvis');
  });

  it('refuses a name that is taken, with a typed error', () => {
    expect(() => renameBoneIn(editStateOf(makeRig()), 'Spine', 'Head')).toThrow(SkeletonError);
  });
});

describe('reparent', () => {
  it('moves a bone under a new parent keeping its world rest, and the mesh keeps its shape', () => {
    const state = editStateOf(makeRig());
    const next = reparentBoneIn(state, 'Leg', 'Spine');
    expect(next.rig.skeleton.bones.find((b) => b.name === 'Leg')!.parent).toBe(
      next.rig.skeleton.bones.findIndex((b) => b.name === 'Spine'),
    );
    expectClose(worldOf(next.rig, 'Leg'), worldOf(state.rig, 'Leg'));
    expectClose(restShape(next.rig), restShape(state.rig));
  });

  it('unparenting makes the bone a root of its scene; parenting a root removes it from the roots', () => {
    const unparented = reparentBoneIn(editStateOf(makeRig()), 'Spine', null);
    expect(unparented.rig.scenes[0].roots).toEqual(['Body', 'Root', 'Spine']);
    const parented = reparentBoneIn(unparented, 'Root', 'Body');
    expect(parented.rig.scenes[0].roots).toEqual(['Body', 'Spine']);
  });

  it('refuses a cycle', () => {
    expect(() => reparentBoneIn(editStateOf(makeRig()), 'Hip', 'Head')).toThrow(SkeletonError);
  });
});

describe('delete', () => {
  it('moves children up, merges the weights into the parent joint and keeps the rest shape', () => {
    const state = editStateOf(makeRig());
    const next = deleteBoneIn(state, 'Spine');
    const rig = next.rig;
    expect(rig.skeleton.bones.map((b) => b.name)).toEqual(['Body', 'Root', 'Hip', 'Head', 'Leg']);
    expect(rig.skeleton.bones[3].parent).toBe(2);
    expect(rig.skins[0].joints).toEqual(['Hip', 'Head', 'Leg']);
    expect(rig.skins[0].inverseBindMatrices.length).toBe(48);
    expect(rig.clips[0].tracks.map((t) => t.target)).toEqual(['Head']);
    expectClose(worldOf(rig, 'Head'), worldOf(state.rig, 'Head'));
    expectClose(restShape(rig), restShape(state.rig));
    const skin = rig.meshes[0].primitives[0].skin!;
    // Vertex 1 was Spine 0.7 + Hip 0.3: now all Hip.
    expect(Array.from(skin.joints.subarray(4, 8))).toEqual([0, 0, 0, 0]);
    expect(skin.weights[4]).toBeCloseTo(1, 6);
    // Every vertex still sums to 1.
    for (let v = 0; v < 6; v++)
      expect(skin.weights.subarray(4 * v, 4 * v + 4).reduce((a, b) => a + b)).toBeCloseTo(1, 6);
    // The input document is untouched.
    expect(state.rig.skins[0].joints).toHaveLength(4);
  });

  it('hands a joint to a parent that is not a joint, keeping the bind shape', () => {
    const state = editStateOf(makeRig());
    const next = deleteBoneIn(state, 'Hip');
    expect(next.rig.skins[0].joints).toEqual(['Root', 'Spine', 'Head', 'Leg']);
    expect(next.rig.skins[0].skeletonRoot).toBe('Root');
    expectClose(restShape(next.rig), restShape(state.rig));
  });

  it('refuses a root joint and a bone carrying a mesh', () => {
    const state = editStateOf(makeRig());
    const noRoot = deleteBoneIn(state, 'Root'); // Root is no joint: allowed, Hip becomes a root
    expect(noRoot.rig.scenes[0].roots).toEqual(['Body', 'Hip']);
    expect(() => deleteBoneIn(noRoot, 'Hip')).toThrow(CommandError);
    expect(() => deleteBoneIn(state, 'Body')).toThrow(CommandError);
  });

  it('mergeJoint shifts the later joint indices down', () => {
    const merged = mergeJoint(
      { influences: 4, joints: Uint16Array.from([2, 3, 1, 0]), weights: Float32Array.from([0.4, 0.3, 0.2, 0.1]) },
      1,
      3,
    );
    expect(Array.from(merged.joints)).toEqual([1, 2, 2, 0].map((j, i) => (i === 2 ? 0 : j)));
    expect(merged.weights[1]).toBeCloseTo(0.5, 6);
    expect(merged.weights[2]).toBe(0);
  });
});

describe('set rest', () => {
  const moved = {
    translation: [0.5, 1.2, 0] as [number, number, number],
    rotation: [0, 0, 0, 1] as [number, number, number, number],
    scale: [1, 1, 1] as [number, number, number],
  };

  it('with rebind (Edit mode) the mesh keeps its rest shape while the bone and its children move', () => {
    const state = editStateOf(makeRig());
    const next = setBoneRestIn(state, 'Spine', moved, true);
    expect(next.rig.skeleton.bones[3].rest).toEqual(moved);
    expect(worldOf(next.rig, 'Head')[12]).not.toBeCloseTo(worldOf(state.rig, 'Head')[12], 3);
    expectClose(restShape(next.rig), restShape(state.rig));
    // Joints above the edit keep their inverse bind.
    expect(Array.from(next.rig.skins[0].inverseBindMatrices.subarray(0, 16))).toEqual(
      Array.from(state.rig.skins[0].inverseBindMatrices.subarray(0, 16)),
    );
  });

  it('without rebind (Object mode) the mesh follows the bones', () => {
    const state = editStateOf(makeRig());
    const next = setBoneRestIn(state, 'Spine', moved, false);
    expect(next.rig.skins).toBe(state.rig.skins);
    const a = restShape(state.rig);
    const b = restShape(next.rig);
    expect(Math.abs(a[3] - b[3]) + Math.abs(a[4] - b[4])).toBeGreaterThan(1e-3);
  });
});

describe('set rest typed in Edit mode (Properties)', () => {
  function humanoidStore() {
    const store = createEditorStore();
    const rig = unriggedHumanoid();
    store.getState().load(rig, null, null);
    store.getState().run({ label: 'Add humanoid', apply: (s) => addTemplateIn(s, 'humanoid', meshBounds(rig)!) });
    return store;
  }
  const typedZ = (store: ReturnType<typeof humanoidStore>, name: string, z: number) => {
    const { skeleton } = store.getState().edit.rig;
    const rest = skeleton.bones[skeleton.bones.findIndex((b) => b.name === name)].rest;
    return {
      skeleton,
      rest: { ...rest, translation: [rest.translation[0], rest.translation[1], z] as [number, number, number] },
    };
  };

  it('with X-mirror the twin follows to the mirror image, in one undo step', () => {
    const store = humanoidStore();
    const before = store.getState().edit;
    const { skeleton, rest } = typedZ(store, 'LowerArm.R', -0.01);
    const command = setRestMirroredCommand(skeleton, 'LowerArm.R', rest, { mirror: true });
    expect(command.label).toBe('Set rest of "LowerArm.R" and "LowerArm.L"');
    store.getState().run(command);
    const after = store.getState().edit.rig.skeleton;
    const r = restHead(after, 'LowerArm.R');
    const l = restHead(after, 'LowerArm.L');
    expect(r[2]).not.toBeCloseTo(restHead(before.rig.skeleton, 'LowerArm.R')[2], 4);
    expectClose(l, [-r[0], r[1], r[2]]);
    store.getState().undo();
    expect(store.getState().edit).toBe(before);
  });

  it('without X-mirror only the typed bone moves', () => {
    const store = humanoidStore();
    const before = store.getState().edit.rig.skeleton;
    const { skeleton, rest } = typedZ(store, 'LowerArm.R', -0.01);
    const command = setRestMirroredCommand(skeleton, 'LowerArm.R', rest, { mirror: false });
    expect(command.label).toBe('Set rest of "LowerArm.R"');
    store.getState().run(command);
    expectClose(restHead(store.getState().edit.rig.skeleton, 'LowerArm.L'), restHead(before, 'LowerArm.L'));
  });
});

describe('pose', () => {
  it('sets and clears a hand-set pose without touching the rest or the bind', () => {
    const state = editStateOf(makeRig());
    const q = quat.setAxisAngle(quat.create(), [1, 0, 0], 0.5);
    const posed = setBonePoseIn(state, 'Head', {
      translation: [0, 1, 0],
      rotation: [q[0], q[1], q[2], q[3]],
      scale: [1, 1, 1],
    });
    expect(posed.rig).toBe(state.rig);
    expect(posed.pose.Head.rotation[0]).toBeCloseTo(q[0], 6);
    expect(setBonePoseIn(posed, 'Head', null).pose).toEqual({});
  });
});
