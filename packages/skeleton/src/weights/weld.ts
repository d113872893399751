// Welding by position: vertices split at UV or normal seams become one, so the mesh is connected across seams.

export interface WeldedMesh {
  /** Number of welded vertices. */
  readonly count: number;
  /** Welded index of each original vertex. */
  readonly remap: Uint32Array;
  /** xyz per welded vertex (that of the first original vertex welded into it). */
  readonly positions: Float64Array;
  /** Triangles over welded vertices; triangles that collapse (two corners welded together) are dropped. */
  readonly triangles: Uint32Array;
}

/**
 * Welds vertices within `epsilon` of each other (first come, first kept) with a hash grid of cell size
 * epsilon: each vertex looks only in the 27 cells around it, so the whole pass is O(n).
 * `indices` null means non-indexed triangles. Scatter per-welded-vertex results back with `remap`.
 */
export function weldByPosition(positions: Float32Array, indices: Uint32Array | null, epsilon: number): WeldedMesh {
  const n = (positions.length / 3) | 0;
  const cell = epsilon > 0 ? epsilon : Number.MIN_VALUE;
  const eps2 = epsilon * epsilon;
  let tableSize = 1;
  while (tableSize < 2 * n) tableSize <<= 1;
  const mask = tableSize - 1;
  const heads = new Int32Array(tableSize).fill(-1);
  const next = new Int32Array(n);
  const welded = new Float64Array(3 * n);
  const remap = new Uint32Array(n);
  let count = 0;

  for (let v = 0; v < n; v++) {
    const x = positions[3 * v],
      y = positions[3 * v + 1],
      z = positions[3 * v + 2];
    const cx = Math.floor(x / cell),
      cy = Math.floor(y / cell),
      cz = Math.floor(z / cell);
    let found = -1;
    search: for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (let dz = -1; dz <= 1; dz++) {
          for (let w = heads[hashCell(cx + dx, cy + dy, cz + dz) & mask]; w >= 0; w = next[w]) {
            const ex = welded[3 * w] - x,
              ey = welded[3 * w + 1] - y,
              ez = welded[3 * w + 2] - z;
            if (ex * ex + ey * ey + ez * ez <= eps2) {
              found = w;
              break search;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = count++;
      welded[3 * found] = x;
      welded[3 * found + 1] = y;
      welded[3 * found + 2] = z;
      const h = hashCell(cx, cy, cz) & mask;
      next[found] = heads[h];
      heads[h] = found;
    }
    remap[v] = found;
  }

  const triangleCount = indices ? (indices.length / 3) | 0 : (n / 3) | 0;
  const triangles = new Uint32Array(3 * triangleCount);
  let t = 0;
  for (let f = 0; f < triangleCount; f++) {
    const a = remap[indices ? indices[3 * f] : 3 * f];
    const b = remap[indices ? indices[3 * f + 1] : 3 * f + 1];
    const c = remap[indices ? indices[3 * f + 2] : 3 * f + 2];
    if (a === b || b === c || c === a) continue;
    triangles[t++] = a;
    triangles[t++] = b;
    triangles[t++] = c;
  }
  return { count, remap, positions: welded.slice(0, 3 * count), triangles: triangles.slice(0, t) };
}

function hashCell(x: number, y: number, z: number): number {
  return Math.imul(x | 0, 73856093) ^ Math.imul(y | 0, 19349663) ^ Math.imul(z | 0, 83492791);
}
