// The axis-aligned bounding box of xyz positions, or of some of them.

export interface BoundingBox {
  readonly min: [number, number, number];
  readonly max: [number, number, number];
}

/**
 * The box around the points `points[0 .. count-1]` (vertex indices) of `positions`, or around every vertex
 * when `points` is left out. Empty (min +∞, max −∞) for no points.
 */
export function boundingBox(positions: ArrayLike<number>, points?: ArrayLike<number>, count?: number): BoundingBox {
  let minX = Infinity,
    minY = Infinity,
    minZ = Infinity,
    maxX = -Infinity,
    maxY = -Infinity,
    maxZ = -Infinity;
  const n = points ? (count ?? points.length) : Math.floor(positions.length / 3);
  for (let i = 0; i < n; i++) {
    const o = 3 * (points ? points[i] : i);
    const x = positions[o],
      y = positions[o + 1],
      z = positions[o + 2];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  return { min: [minX, minY, minZ], max: [maxX, maxY, maxZ] };
}

/** Length of the bounding-box diagonal of xyz positions (0 for none or one point). */
export function boundingDiagonal(positions: ArrayLike<number>): number {
  if (positions.length < 3) return 0;
  const { min, max } = boundingBox(positions);
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}
