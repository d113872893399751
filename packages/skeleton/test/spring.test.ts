// Spring chains: the edits refuse what cannot swing (naming the part, document unchanged), follow renames
// and deletions, survive the autosave's check; and the simulator swings a chain as @pixiv/three-vrm's
// VRMSpringBoneManager does (VRMC_springBone's reference behaviour), the oracle here, step for step.
import * as THREE from 'three';
import { VRMSpringBoneJoint, VRMSpringBoneManager } from '@pixiv/three-vrm';
import { describe, expect, it } from 'vitest';
import {
  compileSkeleton,
  createSkeleton,
  edits,
  emptyRigDocument,
  Pose,
  readRigDocument,
  SPRING_DEFAULTS,
  SpringSimulator,
  type RigDocument,
  type SpringChainSpec,
} from '../src/index';

type V3 = [number, number, number];
type Q = [number, number, number, number];
const turn = (axis: V3, angle: number): Q => {
  const q = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...axis).normalize(), angle);
  return [q.x, q.y, q.z, q.w];
};

/** Head → Hair1 → Hair2 → Hair3 → HairTip, bent and turned, beside an Arm with a Hand. */
const BONES: { name: string; parent: string | null; t: V3; r: Q; s?: V3 }[] = [
  { name: 'Head', parent: null, t: [0, 1.6, 0], r: turn([0, 1, 0], 0.3) },
  { name: 'Hair1', parent: 'Head', t: [0, 0.12, -0.05], r: turn([1, 0, 0.2], 2.4) },
  { name: 'Hair2', parent: 'Hair1', t: [0, 0.1, 0], r: turn([0.3, 0, 1], 0.4) },
  { name: 'Hair3', parent: 'Hair2', t: [0.01, 0.09, 0], r: turn([1, 0.5, 0], -0.3), s: [1.2, 1.2, 1.2] },
  { name: 'HairTip', parent: 'Hair3', t: [0, 0.08, 0.01], r: [0, 0, 0, 1] },
  { name: 'Arm', parent: 'Head', t: [0.2, -0.2, 0], r: [0, 0, 0, 1] },
  { name: 'Hand', parent: 'Arm', t: [0.3, 0, 0], r: [0, 0, 0, 1] },
];

function document(): RigDocument {
  const skeleton = createSkeleton(
    BONES.map((b) => ({
      name: b.name,
      parent: b.parent,
      rest: { translation: b.t, rotation: b.r, scale: b.s ?? [1, 1, 1] },
    })),
  );
  return { ...emptyRigDocument('hair'), skeleton, scenes: [{ name: 'Scene', roots: ['Head'] }], scene: 0 };
}

const HAIR = ['Hair1', 'Hair2', 'Hair3', 'HairTip'];

describe('spring chain edits', () => {
  it('marks a chain with VRM settings and refuses what cannot swing, naming it', () => {
    const doc = document();
    const marked = edits.addSpringChain(doc, { name: 'Hair', bones: HAIR, stiffness: 0.5 });
    expect(marked.springChains).toEqual([{ ...SPRING_DEFAULTS, name: 'Hair', bones: HAIR, stiffness: 0.5 }]);
    expect(doc.springChains).toBeUndefined();
    expect(edits.springChainBones(doc.skeleton, 'Hair1', 'HairTip')).toEqual(HAIR);
    expect(edits.springChainDown(doc.skeleton, 'Hair1')).toEqual(HAIR);
    const refused: [Parameters<typeof edits.addSpringChain>[1], RegExp][] = [
      [{ name: 'X', bones: ['Hair1', 'Hair3'] }, /"Hair3" is not a child of "Hair1"/],
      [{ name: 'X', bones: ['Hair1'] }, /needs at least 2 bones/],
      [{ name: 'X', bones: ['Hair1', 'Nope'] }, /"Nope" is not a bone/],
      [{ name: '', bones: ['Arm', 'Hand'] }, /needs a name/],
      [{ name: 'X', bones: ['Arm', 'Hand'], dragForce: 1.5 }, /spring chain "X": dragForce must be between 0 and 1/],
      [{ name: 'X', bones: ['Arm', 'Hand'], stiffness: NaN }, /stiffness must be a number ≥ 0/],
      [{ name: 'X', bones: ['Arm', 'Hand'], gravityDir: [0, -2, 0] }, /gravityDir must be a unit vector/],
    ];
    for (const [chain, message] of refused) expect(() => edits.addSpringChain(doc, chain)).toThrow(message);
    expect(() => edits.addSpringChain(marked, { name: 'Hair', bones: ['Arm', 'Hand'] })).toThrow(
      /already a spring chain called "Hair"/,
    );
    expect(() => edits.addSpringChain(marked, { name: 'Y', bones: ['Hair3', 'HairTip'] })).toThrow(
      /"Hair3" is already in the spring chain "Hair"/,
    );
    expect(() => edits.springChainBones(doc.skeleton, 'Hair2', 'Hand')).toThrow(/"Hand" is not below "Hair2"/);
    expect(() => edits.springChainDown(doc.skeleton, 'HairTip')).toThrow(/no bone below it/);
    expect(() => edits.removeSpringChain(doc, 'Hair')).toThrow(/no spring chain called "Hair"/);
    expect(edits.removeSpringChain(marked, 'Hair').springChains).toEqual([]);
    expect(edits.setSpringSettings(marked, 'Hair', { gravityPower: 1 }).springChains![0].gravityPower).toBe(1);
    expect(() => edits.setSpringSettings(marked, 'Hair', { hitRadius: -1 })).toThrow(/hitRadius/);
  });

  it('follows a rename, drops a chain a deletion breaks, and passes the autosave check', () => {
    const marked = edits.addSpringChain(document(), { name: 'Hair', bones: HAIR });
    expect(edits.renameBone(marked, 'Hair2', 'Strand').springChains![0].bones).toEqual([
      'Hair1',
      'Strand',
      'Hair3',
      'HairTip',
    ]);
    expect(edits.removeBone(marked, 'Hair2').springChains).toEqual([]);
    expect(edits.removeBone(marked, 'Hand').springChains).toHaveLength(1);
    const stored = structuredClone(marked);
    expect(readRigDocument(stored, 'rig').springChains).toEqual(marked.springChains);
    const broken = { ...stored, springChains: [{ ...stored.springChains![0], bones: ['Hair1', 'Hand'] }] };
    expect(() => readRigDocument(broken, 'rig')).toThrow(/rig\.springChains\[0\].*"Hand" is not a child of "Hair1"/);
  });
});

/** The same bones as three.js objects, and three-vrm's joints on the chain. */
function threeChain(chain: SpringChainSpec) {
  const objects = new Map<string, THREE.Object3D>();
  const scene = new THREE.Object3D();
  for (const b of BONES) {
    const o = new THREE.Object3D();
    o.name = b.name;
    o.position.set(...b.t);
    o.quaternion.set(...b.r);
    o.scale.set(...(b.s ?? [1, 1, 1]));
    (b.parent ? objects.get(b.parent)! : scene).add(o);
    objects.set(b.name, o);
  }
  scene.updateMatrixWorld(true);
  const manager = new VRMSpringBoneManager();
  const joints: VRMSpringBoneJoint[] = [];
  chain.bones.slice(0, -1).forEach((name, k) => {
    const settings = {
      stiffness: chain.stiffness,
      gravityPower: chain.gravityPower,
      gravityDir: new THREE.Vector3(...chain.gravityDir),
      dragForce: chain.dragForce,
      hitRadius: chain.hitRadius,
    };
    joints.push(new VRMSpringBoneJoint(objects.get(name)!, objects.get(chain.bones[k + 1])!, settings));
    manager.addJoint(joints[k]);
  });
  manager.setInitState();
  return { scene, objects, joints };
}

describe('SpringSimulator', () => {
  it('swings a chain as three-vrm does, every step of 2 s of a head that moves and turns', () => {
    const doc = edits.addSpringChain(document(), {
      name: 'Hair',
      bones: HAIR,
      stiffness: 0.8,
      gravityPower: 0.6,
      gravityDir: [0.6, -0.8, 0],
      dragForce: 0.3,
    });
    const chain = doc.springChains![0];
    const three = threeChain(chain);
    const layout = compileSkeleton(doc.skeleton);
    const pose = new Pose(layout);
    const simulator = new SpringSimulator(layout, doc.springChains!).reset(pose);
    const head = layout.indexOf('Head');
    const dt = 1 / 60;
    let worst = 0;
    let swing = 0;
    for (let frame = 1; frame <= 120; frame++) {
      const time = frame * dt;
      const position: V3 = [0.3 * Math.sin(3 * time), 1.6 + 0.1 * Math.sin(5 * time), 0.2 * time];
      const rotation = turn([0.2, 1, 0.1], 0.3 + 1.2 * Math.sin(4 * time));
      const headObject = three.objects.get('Head')!;
      headObject.position.set(...position);
      headObject.quaternion.set(...rotation);
      // three-vrm's joints, in chain order, each with its child's world brought up to date first: its manager
      // measures a bone's length to the child's world matrix as it was before the bone above swung (a frame
      // stale, its quirk), where ours and VRM's reference take the bone's own length.
      headObject.updateMatrixWorld(false);
      for (const joint of three.joints) {
        joint.bone.updateMatrix();
        joint.bone.updateWorldMatrix(false, false);
        joint.child!.updateMatrix();
        joint.child!.updateWorldMatrix(false, false);
        joint.update(dt);
      }
      three.scene.updateMatrixWorld(true);
      pose.translations.set(position, 3 * head);
      pose.rotations.set(rotation, 4 * head);
      pose.computeWorld();
      simulator.step(pose, dt);
      for (const name of [...HAIR, 'Hand']) {
        const theirs = new THREE.Vector3().setFromMatrixPosition(three.objects.get(name)!.matrixWorld);
        const m = pose.worldMatrix(layout.indexOf(name));
        worst = Math.max(worst, Math.hypot(m[12] - theirs.x, m[13] - theirs.y, m[14] - theirs.z));
      }
      // How far the tip swung from where the unswung pose holds it (the oracle must see motion).
      const rigid = new Pose(layout);
      rigid.translations.set(position, 3 * head);
      rigid.rotations.set(rotation, 4 * head);
      rigid.computeWorld();
      const [a, b] = [rigid.worldMatrix(layout.indexOf('HairTip')), pose.worldMatrix(layout.indexOf('HairTip'))];
      swing = Math.max(swing, Math.hypot(a[12] - b[12], a[13] - b[13], a[14] - b[14]));
    }
    expect(swing).toBeGreaterThan(0.05); // the hair is 0.3 m long: it really swings
    expect(worst).toBeLessThan(1e-5);
  });

  it('settles a chain under gravity alone hanging straight down (a closed form)', () => {
    const doc = edits.addSpringChain(document(), {
      name: 'Hair',
      bones: HAIR,
      stiffness: 0,
      gravityPower: 2,
      dragForce: 0.4,
    });
    const layout = compileSkeleton(doc.skeleton);
    const pose = new Pose(layout);
    const simulator = new SpringSimulator(layout, doc.springChains!).reset(pose);
    for (let i = 0; i < 600; i++) {
      pose.resetToRest().computeWorld();
      simulator.step(pose, 1 / 60);
    }
    // Each joint's tail lies straight below its head, at the bone's length.
    const at = (name: string) => pose.worldMatrix(layout.indexOf(name)).slice(12, 15);
    for (let k = 0; k + 1 < HAIR.length; k++) {
      const [h, t] = [at(HAIR[k]), at(HAIR[k + 1])];
      const length = Math.hypot(t[0] - h[0], t[1] - h[1], t[2] - h[2]);
      expect(Math.hypot(t[0] - h[0], t[2] - h[2]) / length, HAIR[k]).toBeLessThan(1e-4);
      expect(t[1]).toBeLessThan(h[1]);
    }
  });
});
