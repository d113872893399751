// Sample: the active joint's weight under the cursor.
import type { PaintSurface } from './brush';
import { nearestVertex } from './grid';
import { jointWeight, type PaintableWeights } from './paintable';

export interface WeightSample {
  /** The vertex sampled, or -1 when none lies within the radius. */
  readonly vertex: number;
  readonly weight: number;
}

/** The weight of `joint` at the vertex nearest `point` within `radius`. */
export function sampleWeight(
  weights: PaintableWeights,
  surface: PaintSurface,
  point: ArrayLike<number>,
  joint: number,
  radius: number,
): WeightSample {
  const vertex = nearestVertex(surface.grid, point[0], point[1], point[2], radius);
  return { vertex, weight: vertex < 0 ? 0 : jointWeight(weights, vertex, joint) };
}

/** The weight of `joint` interpolated across a picked triangle (corner vertices a, b, c; barycentric u, v, w). */
export function sampleWeightOnTriangle(
  weights: PaintableWeights,
  a: number,
  b: number,
  c: number,
  barycentric: ArrayLike<number>,
  joint: number,
): number {
  return (
    barycentric[0] * jointWeight(weights, a, joint) +
    barycentric[1] * jointWeight(weights, b, joint) +
    barycentric[2] * jointWeight(weights, c, joint)
  );
}
