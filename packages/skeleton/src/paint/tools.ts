// Whole-mesh weight tools on the paintable form, in place (wrap them in recordEdit for undo).
// All keep locked weights exactly and return the number of vertices they changed.
import type { VertexAdjacency } from './adjacency';
import { PaintError } from './errors';
import type { PaintMirror } from './mirror';
import { clonePaintable, type JointLocks, type PaintableWeights } from './paintable';
import { createSmoothScratch, smoothedVertex, storeVertex } from './smooth';

const isLocked = (locks: JointLocks, joint: number): boolean => locks !== null && locks[joint] !== 0;

/** Scales v's unlocked weights so the vertex sums to 1 (when it has any). Returns whether it changed. */
function renormalize(p: PaintableWeights, v: number, locks: JointLocks): boolean {
  const o = v * p.limit;
  let lockedSum = 0;
  let freeSum = 0;
  for (let s = 0; s < p.counts[v]; s++) {
    if (isLocked(locks, p.joints[o + s])) lockedSum += p.weights[o + s];
    else freeSum += p.weights[o + s];
  }
  if (!(freeSum > 0)) return false;
  const scale = Math.max(0, 1 - lockedSum) / freeSum;
  let changed = false;
  for (let s = 0; s < p.counts[v]; s++) {
    if (isLocked(locks, p.joints[o + s])) continue;
    const w = Math.fround(p.weights[o + s] * scale);
    if (w !== p.weights[o + s]) changed = true;
    p.weights[o + s] = w;
  }
  if (scale === 0) compact(p, v);
  return changed;
}

/** Removes v's zero-weight slots, keeping the used ones first. */
function compact(p: PaintableWeights, v: number): void {
  const o = v * p.limit;
  let kept = 0;
  for (let s = 0; s < p.counts[v]; s++) {
    if (p.weights[o + s] > 0) {
      p.joints[o + kept] = p.joints[o + s];
      p.weights[o + kept++] = p.weights[o + s];
    }
  }
  for (let s = kept; s < p.counts[v]; s++) p.weights[o + s] = 0;
  p.counts[v] = kept;
}

/** The unlocked slot of v with the smallest weight, or -1. */
function smallestUnlocked(p: PaintableWeights, v: number, locks: JointLocks): number {
  const o = v * p.limit;
  let min = -1;
  for (let s = 0; s < p.counts[v]; s++) {
    if (!isLocked(locks, p.joints[o + s]) && (min < 0 || p.weights[o + s] < p.weights[o + min])) min = s;
  }
  return min;
}

/** Normalize all: every vertex's unlocked weights rescale so it sums to 1. */
export function normalizeAll(p: PaintableWeights, locks: JointLocks = null): number {
  let changed = 0;
  for (let v = 0; v < p.vertexCount; v++) if (renormalize(p, v, locks)) changed++;
  return changed;
}

/** Limit total: at most `count` influences per vertex (the smallest unlocked ones go), renormalized. */
export function limitTotal(p: PaintableWeights, count: number, locks: JointLocks = null): number {
  let changed = 0;
  for (let v = 0; v < p.vertexCount; v++) {
    if (p.counts[v] <= count) continue;
    let dropped = false;
    while (p.counts[v] > count) {
      const s = smallestUnlocked(p, v, locks);
      if (s < 0) break;
      p.weights[v * p.limit + s] = 0;
      compact(p, v);
      dropped = true;
    }
    if (dropped) {
      renormalize(p, v, locks);
      changed++;
    }
  }
  return changed;
}

/**
 * Clean: removes unlocked influences below `threshold` and renormalizes; a vertex keeps its largest
 * influence even when it is below, so that no vertex loses its binding.
 */
export function cleanWeights(p: PaintableWeights, threshold: number, locks: JointLocks = null): number {
  let changed = 0;
  for (let v = 0; v < p.vertexCount; v++) {
    const o = v * p.limit;
    let largest = 0;
    for (let s = 1; s < p.counts[v]; s++) if (p.weights[o + s] > p.weights[o + largest]) largest = s;
    let removed = false;
    for (let s = 0; s < p.counts[v]; s++) {
      if (s !== largest && p.weights[o + s] < threshold && !isLocked(locks, p.joints[o + s])) {
        p.weights[o + s] = 0;
        removed = true;
      }
    }
    if (removed) {
      compact(p, v);
      renormalize(p, v, locks);
      changed++;
    }
  }
  return changed;
}

/**
 * Smooth all: `iterations` Jacobi steps of w ← (1 − factor)·w + factor·(mean of the neighbours' w) on
 * every vertex's whole weight vector (see smooth.ts), keeping the limit, the sum of 1 and locked weights.
 */
export function smoothAll(
  p: PaintableWeights,
  adjacency: VertexAdjacency,
  iterations = 1,
  factor = 0.5,
  locks: JointLocks = null,
): number {
  if (adjacency.vertexCount !== p.vertexCount) {
    throw new PaintError(
      'bad-length',
      `adjacency of ${adjacency.vertexCount} vertices for weights of ${p.vertexCount}`,
    );
  }
  const scratch = createSmoothScratch();
  const joints = new Uint16Array(p.limit);
  const weights = new Float32Array(p.limit);
  const changed = new Uint8Array(p.vertexCount);
  let source = clonePaintable(p);
  for (let it = 0; it < iterations; it++) {
    for (let v = 0; v < p.vertexCount; v++) {
      const count = smoothedVertex(source, v, adjacency, factor, locks, scratch, joints, weights, 0);
      if (storeVertex(p, v, joints, weights, 0, count)) changed[v] = 1;
    }
    if (it + 1 < iterations) source = clonePaintable(p);
  }
  return changed.reduce((sum, c) => sum + c, 0);
}

/**
 * Mirror weights: each vertex on the receiving side takes its twin's weights with every joint replaced by
 * its twin ('left-to-right' copies +x onto −x: a glTF character faces +z, so its left is +x).
 * Vertices without a twin, and those on the plane, keep theirs. Locks do not apply: this replaces a side.
 */
export function mirrorWeights(
  p: PaintableWeights,
  positions: Float32Array,
  mirror: PaintMirror,
  direction: 'left-to-right' | 'right-to-left' = 'left-to-right',
): number {
  if (positions.length !== 3 * p.vertexCount || mirror.vertices.length !== p.vertexCount) {
    throw new PaintError('bad-length', `positions/mirror table do not match ${p.vertexCount} vertices`);
  }
  const sign = direction === 'left-to-right' ? 1 : -1;
  const { limit } = p;
  let changed = 0;
  for (let v = 0; v < p.vertexCount; v++) {
    const t = mirror.vertices[v];
    if (t < 0 || t === v || !(sign * positions[3 * v] < 0 && sign * positions[3 * t] > 0)) continue;
    const o = v * limit,
      ot = t * limit;
    let c = 0;
    for (let s = 0; s < p.counts[t]; s++) {
      const source = p.joints[ot + s];
      const j = source < mirror.joints.length ? mirror.joints[source] : source;
      let k = 0;
      while (k < c && p.joints[o + k] !== j) k++;
      if (k < c) p.weights[o + k] += p.weights[ot + s];
      else {
        p.joints[o + c] = j;
        p.weights[o + c++] = p.weights[ot + s];
      }
    }
    for (let s = c; s < limit; s++) p.weights[o + s] = 0;
    p.counts[v] = c;
    changed++;
  }
  return changed;
}
