// Skins from the rest pose, and the weight tools: normalize, limit, prune, validate.
// Weight tools are pure: they return new SkinWeights and never modify their input.
import { mat4 } from 'gl-matrix';
import { SkeletonError, SkinWeightsError } from '../errors';
import type { SkinWeights } from '../mesh/mesh.types';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import type { Skin } from './skin.types';

/** A skin over `joints` whose inverse bind matrices are the inverse rest world matrices (bind = rest). */
export function skinFromRest(skeleton: Skeleton, name: string, joints: readonly string[]): Skin {
  const world = restWorldMatrices(skeleton);
  const inverseBindMatrices = new Float32Array(16 * joints.length);
  joints.forEach((joint, j) => {
    const bone = boneIndex(skeleton, joint);
    if (bone < 0) throw new SkeletonError('unknown-bone', `skin "${name}": no bone named "${joint}"`, joint);
    const out = inverseBindMatrices.subarray(16 * j, 16 * j + 16);
    if (!mat4.invert(out, world.subarray(16 * bone, 16 * bone + 16))) {
      throw new SkeletonError('singular-rest', `skin "${name}": joint "${joint}" has a zero-scale rest`, joint);
    }
  });
  return { name, joints: [...joints], inverseBindMatrices, skeletonRoot: null };
}

function vertexCount(w: SkinWeights): number {
  return w.weights.length / w.influences;
}

/** Scales each vertex's weights to sum to 1 (vertices whose weights are all zero stay zero). */
export function normalizeWeights(w: SkinWeights): SkinWeights {
  const weights = w.weights.slice();
  normalizeInPlace(weights, w.influences);
  return { influences: w.influences, joints: w.joints.slice(), weights };
}

function normalizeInPlace(weights: Float32Array, influences: number): void {
  for (let o = 0; o < weights.length; o += influences) {
    let sum = 0;
    for (let k = 0; k < influences; k++) sum += weights[o + k];
    if (sum > 0) for (let k = 0; k < influences; k++) weights[o + k] /= sum;
  }
}

/**
 * Keeps the `count` largest influences of every vertex (sorted largest first), zeroes the rest and
 * renormalizes. The result has 4 slots per vertex when `count` ≤ 4 (so 8 → 4 drops the second set).
 */
export function limitInfluences(w: SkinWeights, count: number): SkinWeights {
  if (!(count >= 1 && count <= w.influences)) throw new RangeError(`limitInfluences: count must be 1..${w.influences}`);
  const influences = count <= 4 ? 4 : 8;
  const n = vertexCount(w);
  const joints = new Uint16Array(n * influences);
  const weights = new Float32Array(n * influences);
  const slots = Array.from({ length: w.influences }, (_, k) => k);
  for (let v = 0; v < n; v++) {
    const o = v * w.influences;
    slots.forEach((_, k) => (slots[k] = k));
    slots.sort((a, b) => w.weights[o + b] - w.weights[o + a] || a - b);
    for (let k = 0; k < count; k++) {
      joints[v * influences + k] = w.joints[o + slots[k]];
      weights[v * influences + k] = w.weights[o + slots[k]];
    }
  }
  normalizeInPlace(weights, influences);
  return { influences, joints, weights };
}

/**
 * Zeroes influences below `threshold` and renormalizes; a vertex whose weights all fall below it
 * keeps its largest one, so that no vertex loses its binding.
 */
export function pruneWeights(w: SkinWeights, threshold: number): SkinWeights {
  const joints = w.joints.slice();
  const weights = w.weights.slice();
  const inf = w.influences;
  for (let o = 0; o < weights.length; o += inf) {
    let largest = o;
    for (let k = 1; k < inf; k++) if (weights[o + k] > weights[largest]) largest = o + k;
    for (let k = o; k < o + inf; k++) {
      if (k !== largest && weights[k] < threshold) {
        weights[k] = 0;
        joints[k] = 0;
      }
    }
  }
  normalizeInPlace(weights, inf);
  return { influences: inf, joints, weights };
}

export interface ValidateOptions {
  /**
   * Repair instead of throwing: NaN and negative weights and out-of-range joints become zero
   * influences, an all-zero vertex binds fully to joint 0, and every vertex is renormalized.
   */
  readonly fix?: boolean;
}

/**
 * Checks skin weights against a skin of `jointCount` joints. Without `fix`, throws a SkinWeightsError
 * naming the first bad vertex and returns `w` itself when it is valid; with `fix`, returns repaired weights.
 */
export function validateWeights(w: SkinWeights, jointCount: number, options: ValidateOptions = {}): SkinWeights {
  const inf = w.influences;
  if (w.joints.length !== w.weights.length || w.weights.length % inf !== 0) {
    throw new SkinWeightsError(
      'bad-length',
      `joints (${w.joints.length}) and weights (${w.weights.length}) must both be vertexCount × ${inf}`,
      -1,
    );
  }
  const fix = options.fix ?? false;
  const joints = fix ? w.joints.slice() : w.joints;
  const weights = fix ? w.weights.slice() : w.weights;
  const fail = (code: SkinWeightsError['code'], v: number, what: string): void => {
    if (!fix) throw new SkinWeightsError(code, `vertex ${v}: ${what}`, v);
  };
  for (let v = 0, o = 0; o < weights.length; v++, o += inf) {
    let sum = 0;
    for (let k = o; k < o + inf; k++) {
      const weight = weights[k];
      if (!Number.isFinite(weight)) {
        fail('nan', v, `weight ${k - o} is ${weight}`);
        weights[k] = 0;
      } else if (weight < 0) {
        fail('negative', v, `weight ${k - o} is negative (${weight})`);
        weights[k] = 0;
      }
      if (joints[k] >= jointCount) {
        fail(
          'index-out-of-range',
          v,
          `joint index ${joints[k]} (influence ${k - o}) is not below the joint count ${jointCount}`,
        );
        joints[k] = 0;
        weights[k] = 0;
      }
      sum += weights[k];
    }
    if (sum === 0) {
      fail('all-zero', v, 'all weights are zero');
      joints[o] = 0;
      weights[o] = 1;
    }
  }
  if (!fix) return w;
  normalizeInPlace(weights, inf);
  return { influences: inf, joints, weights };
}
