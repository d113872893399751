// Pose values relative to rest (local = rest · delta) and mirrored poses, against closed forms built with
// gl-matrix matrices: the rest matrix times the delta matrix, and the reflection S·W·S of posed world frames.
import { mat4, quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  absolutePose,
  createSkeleton,
  matrixToTransform,
  mirrorFrameOffset,
  mirrorQuat,
  mirrorRelativePose,
  mirrorRelativePoses,
  relativePose,
  restWorldMatrices,
  type BoneSpec,
  type Quat,
  type Skeleton,
  type Transform,
  type Vec3,
} from '../src/index';
import { random, randomRotation, randomTransform } from './fixtures';

const DEG = Math.PI / 180;
const rotZ = (deg: number): Quat => {
  const q = quat.setAxisAngle(new Float64Array([0, 0, 0, 1]), [0, 0, 1], deg * DEG);
  return [q[0], q[1], q[2], q[3]];
};
const matrix = (t: Transform) =>
  mat4.fromRotationTranslationScale(new Float64Array(16), t.rotation, t.translation, t.scale);
const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Array.from(a).reduce((m, v, i) => Math.max(m, Math.abs(v - b[i])), 0);
/** q and −q are the same rotation. */
const sameRotation = (a: Quat, b: Quat) => Math.abs(Math.abs(quat.dot(a, b)) - 1) < 1e-9;
/** The inverse of a rigid matrix (never singular here). */
const invert = (m: ArrayLike<number>) => mat4.invert(new Float64Array(16), m as mat4) as mat4;
const S = mat4.fromScaling(new Float64Array(16), [-1, 1, 1]);
const reflect = (w: ArrayLike<number>) => {
  const out = new Float64Array(16);
  mat4.multiply(out, S, w as mat4);
  return mat4.multiply(out, out, S);
};

/** An imported bone's rest: somewhere, turned 70° about a slanted axis. */
const IMPORTED: Transform = {
  translation: [0.1, 0.25, -0.3],
  rotation: (() => {
    const q = quat.setAxisAngle(
      new Float64Array([0, 0, 0, 1]),
      [1 / Math.sqrt(14), 2 / Math.sqrt(14), 3 / Math.sqrt(14)],
      70 * DEG,
    );
    return [q[0], q[1], q[2], q[3]] as Quat;
  })(),
  scale: [1, 1, 1],
};

describe('relative pose (local = rest · delta)', () => {
  it('reads location 0, rotation 0, scale 1 at rest, whatever the rest', () => {
    const rand = random(7);
    for (let k = 0; k < 50; k++) {
      const rest = randomTransform(rand, k % 2 === 0);
      const delta = relativePose(rest, rest);
      expect(maxDiff(delta.translation, [0, 0, 0])).toBeLessThan(1e-12);
      expect(maxDiff(delta.rotation, [0, 0, 0, 1])).toBeLessThan(1e-12);
      expect(maxDiff(delta.scale, [1, 1, 1])).toBeLessThan(1e-12);
    }
  });

  it('an imported bone with a rest rotation: delta Z −45 gives local = rest · rotZ(−45)', () => {
    const local = absolutePose(IMPORTED, { translation: [0, 0, 0], rotation: rotZ(-45), scale: [1, 1, 1] });
    const expected = mat4.multiply(
      new Float64Array(16),
      matrix(IMPORTED),
      matrix({ ...IMPORTED, translation: [0, 0, 0], rotation: rotZ(-45) }),
    );
    expect(maxDiff(matrix(local), expected)).toBeLessThan(1e-12);
    // The joint stays where it is; the bone turns about its own rest Z, not the parent's.
    expect(maxDiff(local.translation, IMPORTED.translation)).toBeLessThan(1e-12);
    expect(sameRotation(local.rotation, rotZ(-45))).toBe(false);
    expect(
      relativePose(IMPORTED, local)
        .rotation.map((v, i) => v - rotZ(-45)[i])
        .every((d) => Math.abs(d) < 1e-12),
    ).toBe(true);
  });

  it('translation, rotation and scale compose as the matrices rest · delta under a uniform rest scale', () => {
    const rand = random(11);
    for (let k = 0; k < 100; k++) {
      const rest = randomTransform(rand, true);
      const delta = randomTransform(rand, k % 3 !== 0);
      const expected = mat4.multiply(new Float64Array(16), matrix(rest), matrix(delta));
      expect(maxDiff(matrix(absolutePose(rest, delta)), expected)).toBeLessThan(1e-9);
    }
  });

  it('is a bijection: absolute → relative → absolute gives the same pose (non-uniform rest scale included)', () => {
    const rand = random(13);
    for (let k = 0; k < 100; k++) {
      const rest = randomTransform(rand, k % 2 === 0);
      const local = randomTransform(rand, k % 3 === 0);
      const back = absolutePose(rest, relativePose(rest, local));
      expect(maxDiff(back.translation, local.translation)).toBeLessThan(1e-9);
      expect(sameRotation(back.rotation, local.rotation)).toBe(true);
      expect(maxDiff(back.scale, local.scale)).toBeLessThan(1e-9);
    }
  });

  it('a rest scale of 0 on an axis gives finite values', () => {
    const rest: Transform = { translation: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [0, 1, 1] };
    const delta = relativePose(rest, { translation: [1, 2, 3], rotation: rotZ(10), scale: [0, 2, 2] });
    expect([...delta.translation, ...delta.rotation, ...delta.scale].every(Number.isFinite)).toBe(true);
  });
});

// ——— mirrored poses ———

/** Where the mirror sends a bone's posed world frame: S·W·S, then the twin's rest offset E (fixed per bone). */
interface MirrorRig {
  readonly skeleton: Skeleton;
  /** Per bone, the bone it mirrors (its .L/.R twin, or itself in the centre). */
  readonly twin: Map<string, string>;
  /** Per bone b, E_b with W_b = S·W_twin·S·E_b at rest. */
  readonly offset: Map<string, mat4>;
}

/**
 * Hips → Spine (centre, turned anyhow) → Arm → Fore → Hand on each side, built from world frames: the left
 * side random, the right side the reflection of the left turned by `offsetOf` (identity: mirrored rest frames).
 */
function mirrorRig(seed: number, offsetOf: (rand: () => number) => Quat): MirrorRig {
  const rand = random(seed);
  const world = new Map<string, mat4>();
  const offset = new Map<string, mat4>();
  const twin = new Map<string, string>();
  const specs: { name: string; parent: string | null }[] = [];
  const add = (name: string, parent: string | null, w: mat4, mirrorOf: string, e: mat4) => {
    world.set(name, w);
    offset.set(name, e);
    twin.set(name, mirrorOf);
    specs.push({ name, parent });
  };
  // Centre bones on x = 0; their own offset is (S·W·S)⁻¹·W.
  for (const [name, parent, at] of [
    ['Hips', null, [0, 1, 0]],
    ['Spine', 'Hips', [0, 1.3, 0.05]],
  ] as const) {
    const w = mat4.fromRotationTranslation(new Float64Array(16), randomRotation(rand), at);
    add(name, parent, w, name, mat4.multiply(new Float64Array(16), invert(reflect(w)), w));
  }
  let parent = 'Spine';
  let at: Vec3 = [0.1, 1.5, 0];
  for (const stem of ['Arm', 'Fore', 'Hand']) {
    at = [at[0] + 0.2 + 0.1 * rand(), at[1] - 0.1 * rand(), at[2] + 0.1 * (rand() - 0.5)];
    const left = mat4.fromRotationTranslation(new Float64Array(16), randomRotation(rand), at);
    const e = mat4.fromQuat(new Float64Array(16), offsetOf(rand));
    const right = mat4.multiply(new Float64Array(16), reflect(left), e);
    // W_L = S·W_R·S·E_L with W_R = S·W_L·S·e gives E_L = S·e⁻¹·S.
    add(`${stem}.L`, parent === 'Spine' ? 'Spine' : `${parent}.L`, left, `${stem}.R`, reflect(invert(e)));
    add(`${stem}.R`, parent === 'Spine' ? 'Spine' : `${parent}.R`, right, `${stem}.L`, e);
    parent = stem;
  }
  const bones: BoneSpec[] = specs.map(({ name, parent: p }) => {
    const local = p ? mat4.multiply(new Float64Array(16), invert(world.get(p)!), world.get(name)!) : world.get(name)!;
    return { name, parent: p, rest: matrixToTransform(local) };
  });
  return { skeleton: createSkeleton(bones), twin, offset };
}

/** World matrices of the skeleton posed by `relative` (bone name → pose relative to rest; others at rest). */
function posedWorld(skeleton: Skeleton, relative: ReadonlyMap<string, Transform>): Map<string, Float32Array> {
  const posed: Skeleton = {
    bones: skeleton.bones.map((b) => {
      const d = relative.get(b.name);
      return d ? { ...b, rest: absolutePose(b.rest, d) } : b;
    }),
  };
  const w = restWorldMatrices(posed);
  return new Map(skeleton.bones.map((b, i) => [b.name, w.subarray(16 * i, 16 * i + 16)]));
}

function checkMirrored(rig: MirrorRig, seed: number) {
  const rand = random(seed);
  const pose = new Map(rig.skeleton.bones.map((b) => [b.name, randomTransform(rand, true)]));
  for (const [name, t] of pose) pose.set(name, { ...t, scale: [1, 1, 1] }); // rigid, so S·W·S is exact
  const before = posedWorld(rig.skeleton, pose);
  const after = posedWorld(rig.skeleton, mirrorRelativePoses(rig.skeleton, pose));
  let worst = 0;
  for (const b of rig.skeleton.bones) {
    // The twin's new world frame is the mirror image of this bone's, turned by the twin's rest offset.
    const expected = mat4.multiply(
      new Float64Array(16),
      reflect(before.get(rig.twin.get(b.name)!)!),
      rig.offset.get(b.name)!,
    );
    worst = Math.max(worst, maxDiff(after.get(b.name)!, expected));
    // Joint positions: x negated.
    const [x, y, z] = before.get(rig.twin.get(b.name)!)!.subarray(12, 15);
    expect(maxDiff(after.get(b.name)!.subarray(12, 15), [-x, y, z])).toBeLessThan(1e-5);
  }
  expect(worst).toBeLessThan(1e-5);
}

describe('mirrored pose (paste flipped)', () => {
  it('S·R(q)·S is R(x, −y, −z, w): Z −45 on one side is Z +45 on the other', () => {
    const rand = random(3);
    for (let k = 0; k < 20; k++) {
      const q = randomRotation(rand);
      const expected = reflect(mat4.fromQuat(new Float64Array(16), q));
      expect(maxDiff(mat4.fromQuat(new Float64Array(16), mirrorQuat(q)), expected)).toBeLessThan(1e-12);
    }
    const flipped = mirrorRelativePose({ translation: [0.1, 0.2, 0.3], rotation: rotZ(-45), scale: [1, 2, 3] });
    expect(maxDiff(flipped.translation, [-0.1, 0.2, 0.3])).toBeLessThan(1e-12);
    expect(maxDiff(flipped.rotation, rotZ(45))).toBeLessThan(1e-12);
    expect(maxDiff(flipped.scale, [1, 2, 3])).toBeLessThan(1e-12);
  });

  it('a whole body flipped: every bone becomes the mirror image of its twin, where the rest frames are mirrored', () => {
    const rig = mirrorRig(21, () => [0, 0, 0, 1]);
    // Mirrored rest frames: the twins' offset is the identity, so the flip is the plain (−x; x, −y, −z, w).
    const w = restWorldMatrices(rig.skeleton);
    const at = (name: string) => w.subarray(16 * rig.skeleton.bones.findIndex((b) => b.name === name));
    expect(maxDiff(mirrorFrameOffset(at('Fore.L'), at('Fore.R')), [0, 0, 0, 1])).toBeLessThan(1e-6);
    for (let seed = 0; seed < 10; seed++) checkMirrored(rig, 100 + seed);
  });

  it('… and where the .R rest frames are turned another way (axes flipped 180°, or any turn)', () => {
    const flipX: Quat = [1, 0, 0, 0];
    checkMirrored(
      mirrorRig(22, () => flipX),
      7,
    );
    const rig = mirrorRig(23, (rand) => randomRotation(rand));
    for (let seed = 0; seed < 10; seed++) checkMirrored(rig, 200 + seed);
  });

  it('scale goes to the axes the frame offset sends it to', () => {
    const quarterZ = rotZ(90); // x ↔ y
    const flipped = mirrorRelativePose({ translation: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [2, 3, 4] }, quarterZ);
    expect(maxDiff(flipped.scale, [3, 2, 4])).toBeLessThan(1e-12);
  });

  it('pastes onto the .L/.R twin by the painting’s naming rules; an unsided bone onto itself; a missing twin is left out', () => {
    const skeleton = createSkeleton([
      { name: 'Hips', parent: null },
      { name: 'hand_l', parent: 'Hips' },
      { name: 'hand_r', parent: 'Hips' },
      { name: 'mixamorig:LeftFoot', parent: 'Hips' },
      { name: 'Tail.L', parent: 'Hips' },
    ]);
    const d: Transform = { translation: [0, 0, 0], rotation: rotZ(-45), scale: [1, 1, 1] };
    const out = mirrorRelativePoses(
      skeleton,
      new Map([
        ['hand_l', d],
        ['Hips', d],
        ['mixamorig:LeftFoot', d],
      ]),
    );
    expect([...out.keys()].sort()).toEqual(['Hips', 'hand_r']);
    expect(maxDiff(out.get('hand_r')!.rotation, rotZ(45))).toBeLessThan(1e-12);
  });
});
