// The vertex inspector: one vertex's weights per bone, read and typed in.
import { setJointWeight } from './edit';
import { checkVertex, skinFromPaintable, type JointLocks, type PaintableWeights } from './paintable';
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
  for (let s = 0; s < weights.counts[v]; s++) out.push({ joint: weights.joints[o + s], weight: weights.weights[o + s] });
  return out.sort((x, y) => y.weight - x.weight || x.joint - y.joint);
}

/**
 * Types `weight` for `joint` on vertex v; the other unlocked weights rescale so the vertex sums to 1
 * (see setJointWeight for the limit and lock rules). Returns whether the vertex changed.
 */
export function setVertexWeight(weights: PaintableWeights, v: number, joint: number, weight: number, locks: JointLocks = null, autoNormalize = true): boolean {
  checkVertex(weights, v);
  return setJointWeight(weights, v, joint, weight, locks, autoNormalize);
}

/** Runs an in-place edit of `weights` (a tool, an inspector change) and returns it as one undo step. */
export function recordEdit(weights: PaintableWeights, edit: (weights: PaintableWeights) => void): { before: SkinWeights; after: SkinWeights } {
  const before = skinFromPaintable(weights);
  edit(weights);
  return { before, after: skinFromPaintable(weights) };
}
