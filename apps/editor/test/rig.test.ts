import { describe, expect, it } from 'vitest';
import { vec3 } from 'gl-matrix';
import { boneIndex, restWorldMatrices, type Skeleton, type Vec3 } from '@bonework/skeleton';
import {
  addBoneCommand,
  addBonesIn,
  addTemplateIn,
  boneRoll,
  meshBounds,
  mirrorName,
  moveJointIn,
  restHead,
  setRestMirroredIn,
  setRollIn,
} from '../src/commands/rigCommands';
import { editStateOf } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';
import { unriggedHumanoid } from '../../../scripts/make-unrigged-sample';

const OFF = { mirror: false };
const MIRROR = { mirror: true };

function yAxis(s: Skeleton, name: string): Vec3 {
  const w = restWorldMatrices(s);
  const i = boneIndex(s, name);
  return [w[16 * i + 4], w[16 * i + 5], w[16 * i + 6]];
}

const close = (a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-5) => {
  for (let k = 0; k < 3; k++) expect(a[k]).toBeCloseTo(b[k], -Math.log10(eps));
};

describe('rig commands (Edit mode)', () => {
  it('adds a root at a world point, then extrudes children; a parent points its +Y at its first child', () => {
    let s = editStateOf(unriggedHumanoid());
    s = addBonesIn(s, { parent: null, head: [0.3, 1.42, 0] }, OFF);
    expect(s.rig.skeleton.bones.map((b) => b.name)).toEqual(['Humanoid', 'Bone']);
    expect(s.rig.scenes[0].roots).toContain('Bone');
    close(restHead(s.rig.skeleton, 'Bone'), [0.3, 1.42, 0]);
    s = addBonesIn(s, { parent: 'Bone', head: [0.55, 1.42, 0] }, OFF);
    s = addBonesIn(s, { parent: 'Bone.001', head: [0.8, 1.5, 0] }, OFF);
    close(restHead(s.rig.skeleton, 'Bone.001'), [0.55, 1.42, 0]);
    close(restHead(s.rig.skeleton, 'Bone.002'), [0.8, 1.5, 0]);
    close(yAxis(s.rig.skeleton, 'Bone'), [1, 0, 0]);
    const dir = vec3.normalize(vec3.create(), [0.25, 0.08, 0]);
    close(yAxis(s.rig.skeleton, 'Bone.001'), dir);
    expect(s.rig.skeleton.bones[boneIndex(s.rig.skeleton, 'Bone.002')].parent).toBe(
      boneIndex(s.rig.skeleton, 'Bone.001'),
    );
  });

  it("X-mirror: an off-centre bone gets a .R twin at -x under the parent's twin; a centre bone stays single", () => {
    let s = editStateOf(unriggedHumanoid());
    s = addBonesIn(s, { parent: null, head: [0, 1.1, 0], stem: 'Spine' }, MIRROR);
    expect(s.rig.skeleton.bones.map((b) => b.name)).toEqual(['Humanoid', 'Spine']);
    s = addBonesIn(s, { parent: 'Spine', head: [0.3, 1.42, 0] }, MIRROR);
    expect(s.rig.skeleton.bones.map((b) => b.name)).toEqual(['Humanoid', 'Spine', 'Bone.L', 'Bone.R']);
    close(restHead(s.rig.skeleton, 'Bone.R'), [-0.3, 1.42, 0]);
    s = addBonesIn(s, { parent: 'Bone.L', head: [0.6, 1.4, 0.05] }, MIRROR);
    const sk = s.rig.skeleton;
    expect(sk.bones[boneIndex(sk, 'Bone.001.R')].parent).toBe(boneIndex(sk, 'Bone.R'));
    close(restHead(sk, 'Bone.001.R'), [-0.6, 1.4, 0.05]);
    // Moving one side moves its twin to the mirror image; rotations mirror too.
    s = moveJointIn(s, 'Bone.001.L', [0.7, 1.3, 0.1], MIRROR);
    close(restHead(s.rig.skeleton, 'Bone.001.R'), [-0.7, 1.3, 0.1]);
    const l = yAxis(s.rig.skeleton, 'Bone.L');
    close(yAxis(s.rig.skeleton, 'Bone.R'), [-l[0], l[1], l[2]]);
    // Without mirror the twin stays.
    const t = moveJointIn(s, 'Bone.001.L', [0.75, 1.3, 0.1], OFF);
    close(restHead(t.rig.skeleton, 'Bone.001.R'), [-0.7, 1.3, 0.1]);
    expect(mirrorName('Arm.L')).toBe('Arm.R');
    expect(mirrorName('Arm')).toBeNull();
  });

  it('roll turns a bone about its own axis and keeps its children where they are', () => {
    let s = editStateOf(unriggedHumanoid());
    s = addBonesIn(s, { parent: null, head: [0.2, 1.4, 0] }, OFF);
    s = addBonesIn(s, { parent: 'Bone', head: [0.5, 1.4, 0] }, OFF);
    s = addBonesIn(s, { parent: 'Bone', head: [0.3, 1.6, 0.1] }, OFF); // off the bone's axis
    const before = [restHead(s.rig.skeleton, 'Bone.001'), restHead(s.rig.skeleton, 'Bone.002')];
    expect(boneRoll(s.rig.skeleton, 'Bone')).toBeCloseTo(0, 4);
    s = setRollIn(s, 'Bone', 30, OFF);
    expect(boneRoll(s.rig.skeleton, 'Bone')).toBeCloseTo(30, 3);
    close(yAxis(s.rig.skeleton, 'Bone'), [1, 0, 0]);
    close(restHead(s.rig.skeleton, 'Bone.001'), before[0]);
    close(restHead(s.rig.skeleton, 'Bone.002'), before[1]);
  });

  it('a template fitted to the mesh bounds spans its height, centred over it', () => {
    const rig = unriggedHumanoid();
    const bounds = meshBounds(rig)!;
    expect(bounds.max[1] - bounds.min[1]).toBeCloseTo(1.8, 1);
    let s = addTemplateIn(editStateOf(rig), 'humanoid', bounds);
    const sk = s.rig.skeleton;
    expect(boneIndex(sk, 'UpperArm.L')).toBeGreaterThan(0);
    const head = restHead(sk, 'Head');
    expect(head[1]).toBeGreaterThan(bounds.min[1] + 0.8 * (bounds.max[1] - bounds.min[1]));
    expect(head[1]).toBeLessThan(bounds.max[1]);
    expect(restHead(sk, 'Hips')[0]).toBeCloseTo((bounds.min[0] + bounds.max[0]) / 2, 5);
    expect(s.rig.scenes[0].roots).toContain('Hips');
    // A second one does not clash: its names get numbers.
    s = addTemplateIn(s, 'humanoid', bounds);
    expect(boneIndex(s.rig.skeleton, 'Hips.001')).toBeGreaterThan(0);
    expect(boneIndex(s.rig.skeleton, 'Hand.001.L')).toBeGreaterThan(0);
    expect(new Set(s.rig.skeleton.bones.map((b) => b.name)).size).toBe(s.rig.skeleton.bones.length);
  });

  it('in the store: adding is one undo step; a mirrored Edit drag as a draft is one step or nothing', () => {
    const store = createEditorStore();
    store.getState().load(unriggedHumanoid(), null, null);
    const opened = store.getState().edit;
    const add = addBoneCommand(store.getState().edit, { parent: null, head: [0.3, 1.4, 0] }, MIRROR);
    expect(add.name).toBe('Bone.L');
    store.getState().run(add);
    expect(store.getState().edit.rig.skeleton.bones).toHaveLength(3);
    const base = store.getState().edit;
    const bone = base.rig.skeleton.bones[boneIndex(base.rig.skeleton, 'Bone.L')];
    const moved = { ...bone.rest, translation: [0.4, 1.2, 0] as Vec3 };
    store.getState().setDraft('Move "Bone.L"', setRestMirroredIn(base, 'Bone.L', moved, MIRROR));
    store.getState().cancelDraft();
    expect(store.getState().edit).toBe(base);
    store.getState().setDraft('Move "Bone.L"', setRestMirroredIn(base, 'Bone.L', moved, MIRROR));
    store.getState().commitDraft();
    close(restHead(store.getState().edit.rig.skeleton, 'Bone.R'), [-0.4, 1.2, 0]);
    expect(store.getState().history.past.map((e) => e.label)).toEqual([
      'Add bone "Bone.L" and "Bone.R"',
      'Move "Bone.L"',
    ]);
    store.getState().undo();
    store.getState().undo();
    expect(store.getState().edit).toBe(opened);
  });
});
