// The vertex inspector: one vertex's weights per bone, read and typed in.
import { setJointWeight } from './edit';
import {
  checkSkin,
  checkVertex,
  clonePaintable,
  copySkin,
  skinFromPaintable,
  writeVertex,
  type JointLocks,
  type PaintableWeights,
} from './paintable';
import type { SkinWeights } from '../mesh/mesh.types';

export interface Influence {
  readonly joint: number;
  readonly weight: number;
}

/** Vertex v's influences, largest first. */
export function vertexInfluences(weights: PaintableWeights, v: number): Influence[] {
  checkVertex(weights, v);
  const o = v * weights.limit;
  const out: Influence[] = [];
  for (let s = 0; s < weights.counts[v]; s++)
    out.push({ joint: weights.joints[o + s], weight: weights.weights[o + s] });
  return out.sort((x, y) => y.weight - x.weight || x.joint - y.joint);
}

/**
 * Types `weight` for `joint` on vertex v; the other unlocked weights rescale so the vertex sums to 1
 * (see setJointWeight for the limit and lock rules). Returns whether the vertex changed.
 */
export function setVertexWeight(
  weights: PaintableWeights,
  v: number,
  joint: number,
  weight: number,
  locks: JointLocks = null,
  autoNormalize = true,
): boolean {
  checkVertex(weights, v);
  return setJointWeight(weights, v, joint, weight, locks, autoNormalize);
}

/**
 * Runs an in-place edit of `weights` (a tool, an inspector change) and returns it as one undo step.
 * With `current` (the document's present SkinWeights), `after` is `current` with only the vertices the
 * edit changed rewritten; without it, both are written from the weights.
 */
export function recordEdit(
  weights: PaintableWeights,
  edit: (weights: PaintableWeights) => void,
  current?: SkinWeights,
): { before: SkinWeights; after: SkinWeights } {
  if (!current) {
    const before = skinFromPaintable(weights);
    edit(weights);
    return { before, after: skinFromPaintable(weights) };
  }
  checkSkin(weights, current);
  const snapshot = clonePaintable(weights);
  edit(weights);
  const after = copySkin(current);
  for (let v = 0; v < weights.vertexCount; v++) if (!sameVertex(snapshot, weights, v)) writeVertex(weights, v, after);
  return { before: copySkin(current), after };
}

/** Whether vertex v has the same influences in a and b (in any slot order). */
function sameVertex(a: PaintableWeights, b: PaintableWeights, v: number): boolean {
  const c = a.counts[v];
  if (c !== b.counts[v]) return false;
  const o = v * a.limit;
  for (let s = 0; s < c; s++) {
    let t = 0;
    while (t < c && b.joints[o + t] !== a.joints[o + s]) t++;
    if (t === c || b.weights[o + t] !== a.weights[o + s]) return false;
  }
  return true;
}
