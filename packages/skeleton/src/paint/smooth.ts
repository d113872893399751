// The Smooth kernel shared by the brush and the Smooth all tool: a vertex's whole weight vector moves
// towards the mean of its neighbours' (w ← (1 − f)·w + f·mean), so the vertex keeps summing to 1 and a
// lone influence can be smoothed away too (which smoothing the active bone alone could not do under
// auto-normalize). Locked weights stay; the influence limit drops the smallest unlocked.
import type { VertexAdjacency } from './adjacency';
import type { JointLocks, PaintableWeights } from './paintable';

/** Merge space for one vertex's neighbourhood; grows when a vertex has very many distinct joints. */
export interface SmoothScratch {
  joints: Uint16Array;
  weights: Float64Array;
}

export function createSmoothScratch(): SmoothScratch {
  return { joints: new Uint16Array(64), weights: new Float64Array(64) };
}

/**
 * Writes v's smoothed influences (at most p.limit, largest first after the locked ones) to
 * outJoints/outWeights from `offset`, reading only `p`, and returns how many. A vertex without
 * neighbours keeps its own weights.
 */
export function smoothedVertex(
  p: PaintableWeights,
  v: number,
  adjacency: VertexAdjacency,
  f: number,
  locks: JointLocks,
  scratch: SmoothScratch,
  outJoints: Uint16Array,
  outWeights: Float32Array,
  offset: number,
): number {
  const { limit, counts, joints, weights } = p;
  const r = adjacency.representative[v];
  const start = adjacency.offsets[r],
    stop = adjacency.offsets[r + 1];
  const share = stop > start ? f / (stop - start) : 0;
  let t = accumulate(p, v, stop > start ? 1 - f : 1, scratch, 0);
  for (let k = start; k < stop; k++) t = accumulate(p, adjacency.neighbours[k], share, scratch, t);

  // Locked joints keep v's own weight, and cannot appear where v had none.
  let lockedSum = 0;
  if (locks !== null) {
    for (let k = 0; k < t; k++) {
      const j = scratch.joints[k];
      if (!locks[j]) continue;
      let own = 0;
      for (let s = 0, o = v * limit; s < counts[v]; s++) if (joints[o + s] === j) own = weights[o + s];
      scratch.weights[k] = own;
      lockedSum += own;
    }
  }
  // Pick the locked ones, then the largest unlocked, up to the limit (selection over a short list).
  let n = 0;
  let freeSum = 0;
  for (let pass = 0; pass < 2; pass++) {
    for (;;) {
      if (n === limit) break;
      let best = -1;
      for (let k = 0; k < t; k++) {
        const w = scratch.weights[k];
        if (!(w > 0) || (locks !== null && (locks[scratch.joints[k]] !== 0) !== (pass === 0))) continue;
        if (best < 0 || w > scratch.weights[best]) best = k;
      }
      if (best < 0) break;
      outJoints[offset + n] = scratch.joints[best];
      outWeights[offset + n++] = scratch.weights[best];
      if (pass === 1 || locks === null) freeSum += scratch.weights[best];
      scratch.weights[best] = 0;
    }
    if (locks === null) break;
  }
  const firstFree = locks === null ? 0 : countLocked(outJoints, offset, n, locks);
  if (freeSum > 0) {
    const scale = Math.max(0, 1 - lockedSum) / freeSum;
    for (let k = firstFree; k < n; k++) outWeights[offset + k] *= scale;
  }
  // Drop what scaled to 0 (an unlocked weight beside locked ones that sum to 1).
  let kept = 0;
  for (let k = 0; k < n; k++) {
    if (outWeights[offset + k] > 0) {
      outJoints[offset + kept] = outJoints[offset + k];
      outWeights[offset + kept++] = outWeights[offset + k];
    }
  }
  return kept;
}

/** Adds u's weights × scale into the first t merged entries; returns the new entry count. */
function accumulate(p: PaintableWeights, u: number, scale: number, scratch: SmoothScratch, t: number): number {
  const { limit, counts, joints, weights } = p;
  for (let s = 0, o = u * limit, c = counts[u]; s < c; s++) {
    const j = joints[o + s];
    let k = 0;
    while (k < t && scratch.joints[k] !== j) k++;
    if (k === t) {
      if (t === scratch.joints.length) grow(scratch);
      scratch.joints[t] = j;
      scratch.weights[t++] = 0;
    }
    scratch.weights[k] += weights[o + s] * scale;
  }
  return t;
}

function countLocked(outJoints: Uint16Array, offset: number, n: number, locks: Uint8Array): number {
  let c = 0;
  while (c < n && locks[outJoints[offset + c]]) c++;
  return c;
}

function grow(scratch: SmoothScratch): void {
  const joints = new Uint16Array(scratch.joints.length * 2);
  const weights = new Float64Array(scratch.weights.length * 2);
  joints.set(scratch.joints);
  weights.set(scratch.weights);
  scratch.joints = joints;
  scratch.weights = weights;
}

/** Replaces v's influences by `count` pairs (weights > 0) and returns whether they differ from before. */
export function storeVertex(
  p: PaintableWeights,
  v: number,
  joints: Uint16Array,
  weights: Float32Array,
  offset: number,
  count: number,
): boolean {
  const o = v * p.limit;
  let same = count === p.counts[v];
  for (let k = 0; same && k < count; k++) {
    let s = 0;
    while (s < count && p.joints[o + s] !== joints[offset + k]) s++;
    same = s < count && p.weights[o + s] === weights[offset + k];
  }
  if (same) return false;
  for (let k = 0; k < count; k++) {
    p.joints[o + k] = joints[offset + k];
    p.weights[o + k] = weights[offset + k];
  }
  for (let k = count; k < p.counts[v]; k++) p.weights[o + k] = 0;
  p.counts[v] = count;
  return true;
}
