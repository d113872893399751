// The working form of skin weights while painting: per vertex a small dense list of (joint, weight)
// pairs, never longer than the influence limit, so a brush edits a vertex in a few steps and the
// limit holds at all times. Converted from and to SkinWeights in O(n).
import type { SkinWeights } from '../mesh/mesh.types';
import { PaintError } from './errors';

export interface PaintableWeights {
  readonly vertexCount: number;
  /** Most influences a vertex may have (4 by default); also the slot stride of `joints`/`weights`. */
  readonly limit: number;
  /** Number of used slots per vertex (0..limit); the used slots of a vertex come first, in no order. */
  readonly counts: Uint8Array;
  /** Joint index per slot, vertex v at v*limit .. v*limit+counts[v]-1. */
  readonly joints: Uint16Array;
  /** Weight per slot, > 0 for every used slot. */
  readonly weights: Float32Array;
}

/** Per joint: non-zero = locked (its weights never change while painting). Null = none locked. */
export type JointLocks = Uint8Array | null;

export function createPaintable(vertexCount: number, limit = 4): PaintableWeights {
  if (!(Number.isInteger(limit) && limit >= 1 && limit <= 8))
    throw new PaintError('bad-limit', `influence limit ${limit} is not 1..8`);
  return {
    vertexCount,
    limit,
    counts: new Uint8Array(vertexCount),
    joints: new Uint16Array(vertexCount * limit),
    weights: new Float32Array(vertexCount * limit),
  };
}

/**
 * The paintable form of `skin`. Zero weights are dropped and a joint listed twice is merged; when a
 * vertex has more non-zero influences than `limit`, the largest are kept and renormalized.
 */
export function paintableFromSkin(skin: SkinWeights, limit = 4): PaintableWeights {
  const inf = skin.influences;
  if (skin.joints.length !== skin.weights.length || skin.weights.length % inf !== 0) {
    throw new PaintError(
      'bad-length',
      `joints (${skin.joints.length}) and weights (${skin.weights.length}) must both be vertexCount × ${inf}`,
    );
  }
  const n = skin.weights.length / inf;
  const p = createPaintable(n, limit);
  const { counts, joints, weights } = p;
  for (let v = 0; v < n; v++) {
    const o = v * limit;
    let c = 0;
    let dropped = false;
    for (let k = v * inf, end = k + inf; k < end; k++) {
      const w = skin.weights[k];
      if (!(w > 0)) continue;
      const j = skin.joints[k];
      let s = 0;
      while (s < c && joints[o + s] !== j) s++;
      if (s < c) weights[o + s] += w;
      else if (c < limit) {
        joints[o + c] = j;
        weights[o + c++] = w;
      } else {
        // Full: the new pair replaces the smallest kept one if it is larger.
        let min = 0;
        for (let t = 1; t < c; t++) if (weights[o + t] < weights[o + min]) min = t;
        if (w > weights[o + min]) {
          joints[o + min] = j;
          weights[o + min] = w;
        }
        dropped = true;
      }
    }
    counts[v] = c;
    if (dropped) {
      let sum = 0;
      for (let s = 0; s < c; s++) sum += weights[o + s];
      for (let s = 0; s < c; s++) weights[o + s] /= sum;
    }
  }
  return p;
}

/** New SkinWeights of `p` (4 slots per vertex when the limit is ≤ 4, else 8), largest weight first. */
export function skinFromPaintable(p: PaintableWeights): SkinWeights {
  const influences = p.limit <= 4 ? 4 : 8;
  const skin: SkinWeights = {
    influences,
    joints: new Uint16Array(p.vertexCount * influences),
    weights: new Float32Array(p.vertexCount * influences),
  };
  for (let v = 0; v < p.vertexCount; v++) writeVertex(p, v, skin);
  return skin;
}

/**
 * Writes vertex v of `p` into `skin` (its slots sorted largest first, unused slots zero): how a brush
 * updates the arrays the GPU reads, vertex by vertex.
 */
export function writeVertex(p: PaintableWeights, v: number, skin: SkinWeights): void {
  const inf = skin.influences;
  const o = v * p.limit;
  const c = Math.min(p.counts[v], inf);
  const out = v * inf;
  // Insertion sort of at most 8 slots, straight into the output.
  let written = 0;
  for (let s = 0; s < p.counts[v]; s++) {
    const w = p.weights[o + s];
    const j = p.joints[o + s];
    let k = written;
    while (k > 0 && skin.weights[out + k - 1] < w) {
      if (k < inf) {
        skin.weights[out + k] = skin.weights[out + k - 1];
        skin.joints[out + k] = skin.joints[out + k - 1];
      }
      k--;
    }
    if (k < inf) {
      skin.weights[out + k] = w;
      skin.joints[out + k] = j;
    }
    if (written < inf) written++;
  }
  for (let k = c; k < inf; k++) {
    skin.weights[out + k] = 0;
    skin.joints[out + k] = 0;
  }
}

/** A copy of `p` that shares no arrays with it. */
export function clonePaintable(p: PaintableWeights): PaintableWeights {
  return {
    vertexCount: p.vertexCount,
    limit: p.limit,
    counts: p.counts.slice(),
    joints: p.joints.slice(),
    weights: p.weights.slice(),
  };
}

/** The weight of `joint` on vertex v (0 when it has none). */
export function jointWeight(p: PaintableWeights, v: number, joint: number): number {
  const o = v * p.limit;
  for (let s = 0, c = p.counts[v]; s < c; s++) if (p.joints[o + s] === joint) return p.weights[o + s];
  return 0;
}

/** Sum of vertex v's weights. */
export function vertexWeightSum(p: PaintableWeights, v: number): number {
  const o = v * p.limit;
  let sum = 0;
  for (let s = 0, c = p.counts[v]; s < c; s++) sum += p.weights[o + s];
  return sum;
}

export function checkVertex(p: PaintableWeights, v: number): void {
  if (!(Number.isInteger(v) && v >= 0 && v < p.vertexCount))
    throw new PaintError('bad-vertex', `vertex ${v} is not in 0..${p.vertexCount - 1}`);
}

export function copySkin(skin: SkinWeights): SkinWeights {
  return { influences: skin.influences, joints: skin.joints.slice(), weights: skin.weights.slice() };
}

/** `skin` can take `weights`' vertices: same vertex count, at least `limit` slots per vertex. */
export function checkSkin(weights: PaintableWeights, skin: SkinWeights): void {
  if (skin.weights.length !== weights.vertexCount * skin.influences || skin.joints.length !== skin.weights.length) {
    throw new PaintError(
      'bad-length',
      `skin weights of ${skin.weights.length / skin.influences} vertices for paintable weights of ${weights.vertexCount}`,
    );
  }
  if (skin.influences < weights.limit) {
    throw new PaintError(
      'bad-limit',
      `a skin of ${skin.influences} influences cannot hold the influence limit ${weights.limit}`,
    );
  }
}
