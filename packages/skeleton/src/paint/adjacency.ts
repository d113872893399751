// Vertex neighbours for Smooth, welded by position so that a UV or normal seam smooths as one surface.
import { weldByPosition } from '../weights/weld';
import { PaintError } from './errors';

export interface VertexAdjacency {
  readonly vertexCount: number;
  /** The vertex standing for v's weld group (the first vertex at its position); Smooth reads weights there. */
  readonly representative: Int32Array;
  /**
   * CSR rows by representative vertex: neighbours of v's weld group are
   * neighbours[offsets[r] .. offsets[r+1]-1] with r = representative[v]; each is a representative.
   */
  readonly offsets: Int32Array;
  readonly neighbours: Int32Array;
}

/**
 * Adjacency of the triangle mesh (`indices` null = non-indexed), with vertices within `weldEpsilon`
 * of each other treated as one (default: 1e-6 of the bounding box diagonal).
 */
export function buildAdjacency(
  positions: Float32Array,
  indices: Uint32Array | null,
  weldEpsilon?: number,
): VertexAdjacency {
  if (positions.length % 3 !== 0)
    throw new PaintError('bad-length', `positions length ${positions.length} is not a multiple of 3`);
  const n = positions.length / 3;
  const epsilon = weldEpsilon ?? 1e-6 * diagonal(positions);
  const welded = weldByPosition(positions, indices, epsilon);
  const firstOf = new Int32Array(welded.count).fill(-1);
  const representative = new Int32Array(n);
  for (let v = 0; v < n; v++) {
    const w = welded.remap[v];
    if (firstOf[w] < 0) firstOf[w] = v;
    representative[v] = firstOf[w];
  }
  // Directed edges, counted then filled per welded row, then deduplicated row by row.
  const tris = welded.triangles;
  const rowCount = new Int32Array(welded.count + 1);
  for (let t = 0; t < tris.length; t += 3) {
    rowCount[tris[t] + 1] += 2;
    rowCount[tris[t + 1] + 1] += 2;
    rowCount[tris[t + 2] + 1] += 2;
  }
  for (let w = 0; w < welded.count; w++) rowCount[w + 1] += rowCount[w];
  const fill = rowCount.slice(0, welded.count);
  const raw = new Int32Array(rowCount[welded.count]);
  for (let t = 0; t < tris.length; t += 3) {
    const a = tris[t],
      b = tris[t + 1],
      c = tris[t + 2];
    raw[fill[a]++] = b;
    raw[fill[a]++] = c;
    raw[fill[b]++] = a;
    raw[fill[b]++] = c;
    raw[fill[c]++] = a;
    raw[fill[c]++] = b;
  }
  const offsets = new Int32Array(n + 1);
  const neighbours = new Int32Array(raw.length);
  let end = 0;
  for (let v = 0; v < n; v++) {
    offsets[v] = end;
    if (representative[v] === v) {
      const w = welded.remap[v];
      const row = raw.subarray(rowCount[w], rowCount[w + 1]).sort();
      for (let k = 0; k < row.length; k++) if (k === 0 || row[k] !== row[k - 1]) neighbours[end++] = firstOf[row[k]];
    }
  }
  offsets[n] = end;
  return { vertexCount: n, representative, offsets, neighbours: neighbours.slice(0, end) };
}

function diagonal(positions: Float32Array): number {
  const min = [Infinity, Infinity, Infinity],
    max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    const a = i % 3;
    if (positions[i] < min[a]) min[a] = positions[i];
    if (positions[i] > max[a]) max[a] = positions[i];
  }
  if (positions.length === 0) return 1;
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) || 1;
}

export { diagonal as boundingDiagonal };
