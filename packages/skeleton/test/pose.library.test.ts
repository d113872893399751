// The pose library: saved by name, applied (all, to a selection, flipped onto the twins) and blended,
// held against closed forms (rest · delta, the half-angle turn of a slerp at ½, the X-mirror of a
// quaternion), and read back field by field from stored JSON.
import { describe, expect, it } from 'vitest';
import {
  emptyRigDocument,
  PoseLibraryError,
  SerializeError,
  applyPose,
  boneIndex,
  edits,
  poseLibraryToJson,
  readPoseLibrary,
  readRigDocument,
  removePose,
  savePose,
  type RigDocument,
  type Transform,
} from '../src/index';

const turnZ = (deg: number): [number, number, number, number] => [
  0,
  0,
  Math.sin((deg * Math.PI) / 360),
  Math.cos((deg * Math.PI) / 360),
];
const delta = (deg: number, t: [number, number, number] = [0, 0, 0]): Transform => ({
  translation: t,
  rotation: turnZ(deg),
  scale: [1, 1, 1],
});

function humanoid(): RigDocument {
  const empty: RigDocument = emptyRigDocument('Figure');
  return edits.applyTemplate(empty, 'humanoid', { min: [-1, 0, -1], max: [1, 1.8, 1] });
}

const restOf = (doc: RigDocument, bone: string) => doc.skeleton.bones[boneIndex(doc.skeleton, bone)].rest;

describe('pose library', () => {
  it('saves by name (trimmed), replaces a pose of the same name in place, removes; refuses what is wrong', () => {
    let lib = savePose([], { name: ' Wave ', bones: { Head: delta(10) } });
    lib = savePose(lib, { name: 'Sit', bones: { Head: delta(5) } });
    lib = savePose(lib, { name: 'Wave', bones: { Head: delta(20) } });
    expect(lib.map((p) => p.name)).toEqual(['Wave', 'Sit']);
    expect(lib[0].bones.Head.rotation).toEqual(turnZ(20));
    expect(removePose(lib, 'Wave').map((p) => p.name)).toEqual(['Sit']);
    const code = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        return e instanceof PoseLibraryError ? e.code : 'other';
      }
      return 'none';
    };
    expect(code(() => savePose(lib, { name: '  ', bones: { Head: delta(1) } }))).toBe('empty-name');
    expect(code(() => savePose(lib, { name: 'Empty', bones: {} }))).toBe('no-bones');
    expect(code(() => removePose(lib, 'Run'))).toBe('unknown-pose');
  });

  it('applies rest · delta to every bone it has, or only to the selection; blends by slerp', () => {
    const doc = humanoid();
    const pose = { name: 'Nod', bones: { Head: delta(90, [0.1, 0, 0]), Neck: delta(30) } };
    const shown = (bone: string) => restOf(doc, bone);
    const all = applyPose(doc.skeleton, pose, shown);
    expect([...all.keys()].sort()).toEqual(['Head', 'Neck']);
    // The template's rest rotations are the identity, so rest · delta is the delta on the rest's place.
    const head = restOf(doc, 'Head');
    expect(all.get('Head')!.rotation.map((x) => +x.toFixed(9))).toEqual(turnZ(90).map((x) => +x.toFixed(9)));
    all.get('Head')!.translation.forEach((x, i) => expect(x).toBeCloseTo(head.translation[i] + [0.1, 0, 0][i], 9));

    const only = applyPose(doc.skeleton, pose, shown, { bones: new Set(['Neck']) });
    expect([...only.keys()]).toEqual(['Neck']);
    // Half-way from rest (0°) to 90° about Z is 45° about Z; the location half-way too.
    const half = applyPose(doc.skeleton, pose, shown, { factor: 0.5 }).get('Head')!;
    half.rotation.forEach((x, i) => expect(x).toBeCloseTo(turnZ(45)[i], 9));
    half.translation.forEach((x, i) => expect(x).toBeCloseTo(head.translation[i] + [0.05, 0, 0][i], 9));
    expect(() => applyPose(doc.skeleton, pose, shown, { factor: 1.5 })).toThrow(PoseLibraryError);
    expect(() => applyPose(doc.skeleton, pose, shown, { bones: new Set(['Hips']) })).toThrow(/none of the bones/);
  });

  it('flipped, a left arm pose goes to the right arm as its mirror image (x, −y, −z, w)', () => {
    const doc = humanoid();
    const q: [number, number, number, number] = [0.1, 0.3, -0.2, Math.sqrt(1 - 0.14)];
    const pose = { name: 'Reach', bones: { 'UpperArm.L': { translation: [0, 0, 0], rotation: q, scale: [1, 1, 1] } } };
    const flipped = applyPose(doc.skeleton, pose as never, (b) => restOf(doc, b), { flipped: true });
    expect([...flipped.keys()]).toEqual(['UpperArm.R']);
    const rest = restOf(doc, 'UpperArm.R').rotation;
    expect(rest).toEqual([0, 0, 0, 1]); // the template's mirror-image rest frames: E is the identity
    flipped.get('UpperArm.R')!.rotation.forEach((x, i) => expect(x).toBeCloseTo([q[0], -q[1], -q[2], q[3]][i], 9));
  });

  it('follows a renamed bone: the saved pose still applies to it', () => {
    const doc = { ...humanoid(), poseLibrary: savePose([], { name: 'Wave', bones: { 'Hand.L': delta(30) } }) };
    const renamed = edits.renameBone(doc, 'Hand.L', 'LeftHand');
    expect(Object.keys(renamed.poseLibrary![0].bones)).toEqual(['LeftHand']);
    const posed = applyPose(renamed.skeleton, renamed.poseLibrary![0], (bone) => restOf(renamed, bone));
    expect([...posed.keys()]).toEqual(['LeftHand']);
  });

  it('reads stored libraries back exactly, and names the first wrong field', () => {
    const lib = savePose([], { name: 'Nod', bones: { Head: delta(30, [1, 2, 3]) } });
    expect(readPoseLibrary(JSON.parse(JSON.stringify(poseLibraryToJson(lib))), 'x')).toEqual(lib);
    const bad = (value: unknown) => {
      try {
        readPoseLibrary(value, 'rig.poseLibrary');
      } catch (e) {
        return e instanceof SerializeError ? e.path : 'other';
      }
      return 'none';
    };
    expect(
      bad([{ name: 'A', bones: { Head: { translation: [0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } } }]),
    ).toBe('rig.poseLibrary[0].bones.Head.translation');
    expect(
      bad([{ name: 'A', bones: { Head: { translation: [0, 0, 0], rotation: [0, 0, 0, 0], scale: [1, 1, 1] } } }]),
    ).toBe('rig.poseLibrary[0].bones.Head.rotation');
    expect(
      bad([
        { name: 'A', bones: {} },
        { name: 'A', bones: {} },
      ]),
    ).toBe('rig.poseLibrary[1].name');
    expect(bad('poses')).toBe('rig.poseLibrary');
    const doc = { ...humanoid(), poseLibrary: [{ name: 7, bones: {} }] };
    expect(() => readRigDocument(doc, 'rig')).toThrow(/rig\.poseLibrary\[0\]\.name/);
  });

  it('keeps a pose’s thumbnail through save, stored JSON and a bone rename; refuses one that is no image', () => {
    // A 1×1 PNG, as a canvas's toDataURL gives it.
    const png =
      'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg==';
    const lib = savePose([], { name: 'Nod', bones: { Head: delta(30) }, thumbnail: png });
    expect(lib[0].thumbnail).toBe(png);
    const stored = JSON.parse(JSON.stringify(poseLibraryToJson(lib)));
    expect(readPoseLibrary(stored, 'x')).toEqual(lib);
    const doc = { ...humanoid(), poseLibrary: lib };
    expect(edits.renameBone(doc, 'Head', 'Skull').poseLibrary![0].thumbnail).toBe(png);
    // Saved again without a picture: the old one does not linger beside a pose it no longer shows.
    expect(savePose(lib, { name: 'Nod', bones: { Head: delta(10) } })[0].thumbnail).toBeUndefined();
    const path = (thumbnail: unknown) => {
      try {
        readPoseLibrary([{ name: 'A', bones: {}, thumbnail }], 'rig.poseLibrary');
      } catch (e) {
        return e instanceof SerializeError ? e.path : 'other';
      }
      return 'none';
    };
    expect(path('javascript:alert(1)')).toBe('rig.poseLibrary[0].thumbnail');
    expect(path('data:text/html;base64,PGI+')).toBe('rig.poseLibrary[0].thumbnail');
    expect(path(42)).toBe('rig.poseLibrary[0].thumbnail');
    expect(path('data:image/png;base64,' + 'A'.repeat(300_000))).toBe('rig.poseLibrary[0].thumbnail');
  });
});
