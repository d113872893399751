// Shared test fixtures: a seeded random source, random rest transforms, and a straightforward
// gl-matrix reference for world matrices (a recursive walk, independent of Pose.computeWorld).
import { mat4, quat } from 'gl-matrix';
import type { Skeleton, Transform, Quat, Vec3 } from '../src/index';

/** Deterministic pseudo-random numbers in [0, 1) (mulberry32). */
export function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function randomRotation(rand: () => number, maxAngle = Math.PI): Quat {
  const axis = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
  const len = Math.hypot(...axis) || 1;
  const q = quat.setAxisAngle(
    new Float64Array(4),
    [axis[0] / len, axis[1] / len, axis[2] / len],
    (rand() * 2 - 1) * maxAngle,
  );
  return [q[0], q[1], q[2], q[3]];
}

/** A non-trivial rest: translation, rotation and a uniform scale (uniform keeps TRS exact under edits). */
export function randomTransform(rand: () => number, uniformScale = true): Transform {
  const s = 0.5 + rand();
  const scale: Vec3 = uniformScale ? [s, s, s] : [0.5 + rand(), 0.5 + rand(), 0.5 + rand()];
  return {
    translation: [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1],
    rotation: randomRotation(rand),
    scale,
  };
}

/** A double-precision identity matrix (gl-matrix's create() gives float32). */
export function identity64(): Float64Array {
  return mat4.identity(new Float64Array(16)) as Float64Array;
}

export function localMatrix(t: Transform): Float64Array {
  return mat4.fromRotationTranslationScale(identity64(), t.rotation, t.translation, t.scale) as Float64Array;
}

/** World rest matrix of a bone by walking up the parents: the obvious definition. */
export function referenceWorld(s: Skeleton, i: number, root: mat4 = identity64()): Float64Array {
  const m = identity64();
  for (let j = i; j !== -1; j = s.bones[j].parent) mat4.multiply(m, localMatrix(s.bones[j].rest), m);
  return mat4.multiply(m, root, m) as Float64Array;
}

export function maxAbsDiff(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  offsetA = 0,
  offsetB = 0,
  length = b.length,
): number {
  let d = 0;
  for (let i = 0; i < length; i++) d = Math.max(d, Math.abs(a[offsetA + i] - b[offsetB + i]));
  return d;
}

export function worldOfName(s: Skeleton, name: string): Float64Array {
  return referenceWorld(
    s,
    s.bones.findIndex((b) => b.name === name),
  );
}

/** Inverse in doubles; throws for a singular matrix (gl-matrix returns null). */
export function inverse64(m: ArrayLike<number>): Float64Array {
  const out = identity64();
  if (!mat4.invert(out, m as Float64Array)) throw new Error('singular matrix');
  return out;
}
