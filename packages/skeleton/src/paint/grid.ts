// A uniform hash grid over vertex positions, built once per pose (O(n), a counting sort of the
// vertices by cell), then queried per brush dab: only the cells the brush sphere overlaps are read.
import { PaintError } from './errors';

export interface VertexGrid {
  readonly positions: Float32Array;
  readonly cellSize: number;
  /** Bucket b holds items[bucketStart[b] .. bucketStart[b+1]-1]; a bucket may hold several cells. */
  readonly bucketStart: Int32Array;
  readonly items: Int32Array;
  readonly mask: number;
}

export function hashCell(x: number, y: number, z: number): number {
  return Math.imul(x, 73856093) ^ Math.imul(y, 19349663) ^ Math.imul(z, 83492791);
}

/**
 * A grid over `positions` (xyz per vertex; the grid keeps a reference, rebuild it when they move).
 * Queries are fastest with `cellSize` near the brush radius; the default gives a few dozen vertices
 * per cell on a typical surface mesh.
 */
export function buildVertexGrid(positions: Float32Array, cellSize?: number): VertexGrid {
  if (positions.length % 3 !== 0) throw new PaintError('bad-length', `positions length ${positions.length} is not a multiple of 3`);
  const n = positions.length / 3;
  const size = cellSize !== undefined && cellSize > 0 ? cellSize : defaultCellSize(positions);
  let buckets = 1;
  while (buckets < n) buckets <<= 1;
  const mask = buckets - 1;
  const inv = 1 / size;
  const bucketOf = new Int32Array(n);
  const bucketStart = new Int32Array(buckets + 1);
  for (let v = 0; v < n; v++) {
    const b =
      hashCell(Math.floor(positions[3 * v] * inv), Math.floor(positions[3 * v + 1] * inv), Math.floor(positions[3 * v + 2] * inv)) & mask;
    bucketOf[v] = b;
    bucketStart[b + 1]++;
  }
  for (let b = 0; b < buckets; b++) bucketStart[b + 1] += bucketStart[b];
  const fill = bucketStart.slice(0, buckets);
  const items = new Int32Array(n);
  for (let v = 0; v < n; v++) items[fill[bucketOf[v]]++] = v;
  return { positions, cellSize: size, bucketStart, items, mask };
}

/** About 30 vertices per cell if the vertices spread over the bounding box's largest face. */
function defaultCellSize(positions: Float32Array): number {
  const n = positions.length / 3;
  let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let i = 0; i < positions.length; i += 3) {
    const x = positions[i], y = positions[i + 1], z = positions[i + 2];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  if (n === 0) return 1;
  const e = [maxX - minX, maxY - minY, maxZ - minZ].sort((a, b) => b - a);
  const area = e[0] * e[1] || e[0] * e[0] || 1;
  return Math.sqrt((30 * area) / n);
}

/**
 * Writes the vertices within `radius` of (cx, cy, cz) into `out` with their squared distances into
 * `outDistance2`, and returns how many (each vertex once, in no particular order). The outputs need room
 * for every vertex the sphere can hold (vertexCount is always enough). Allocates nothing.
 */
export function queryVertexGrid(
  grid: VertexGrid,
  cx: number,
  cy: number,
  cz: number,
  radius: number,
  out: Int32Array,
  outDistance2: Float32Array,
): number {
  const { positions, bucketStart, items, mask } = grid;
  const inv = 1 / grid.cellSize;
  const r2 = radius * radius;
  const x0 = Math.floor((cx - radius) * inv), x1 = Math.floor((cx + radius) * inv);
  const y0 = Math.floor((cy - radius) * inv), y1 = Math.floor((cy + radius) * inv);
  const z0 = Math.floor((cz - radius) * inv), z1 = Math.floor((cz + radius) * inv);
  let count = 0;
  const cells = (x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1);
  if (!(cells <= items.length)) {
    // A brush larger than the mesh's grid: a plain scan is cheaper than visiting the empty cells.
    for (let v = 0, n = items.length; v < n; v++) {
      const dx = positions[3 * v] - cx, dy = positions[3 * v + 1] - cy, dz = positions[3 * v + 2] - cz;
      const d2 = dx * dx + dy * dy + dz * dz;
      if (d2 <= r2) {
        out[count] = v;
        outDistance2[count++] = d2;
      }
    }
    return count;
  }
  for (let ix = x0; ix <= x1; ix++) {
    for (let iy = y0; iy <= y1; iy++) {
      for (let iz = z0; iz <= z1; iz++) {
        const b = hashCell(ix, iy, iz) & mask;
        for (let k = bucketStart[b], end = bucketStart[b + 1]; k < end; k++) {
          const v = items[k];
          const px = positions[3 * v], py = positions[3 * v + 1], pz = positions[3 * v + 2];
          const dx = px - cx, dy = py - cy, dz = pz - cz;
          const d2 = dx * dx + dy * dy + dz * dz;
          // Two cells of the range may share a bucket: a vertex counts only from its own cell.
          if (d2 <= r2 && Math.floor(px * inv) === ix && Math.floor(py * inv) === iy && Math.floor(pz * inv) === iz) {
            out[count] = v;
            outDistance2[count++] = d2;
          }
        }
      }
    }
  }
  return count;
}

/** The vertex nearest to (cx, cy, cz) within `radius` (the lower index on a tie), or -1. Allocates nothing. */
export function nearestVertex(grid: VertexGrid, cx: number, cy: number, cz: number, radius: number): number {
  const { positions, bucketStart, items, mask } = grid;
  const inv = 1 / grid.cellSize;
  let best = -1;
  let bestD2 = radius * radius;
  const x1 = Math.floor((cx + radius) * inv), y1 = Math.floor((cy + radius) * inv), z1 = Math.floor((cz + radius) * inv);
  for (let ix = Math.floor((cx - radius) * inv); ix <= x1; ix++) {
    for (let iy = Math.floor((cy - radius) * inv); iy <= y1; iy++) {
      for (let iz = Math.floor((cz - radius) * inv); iz <= z1; iz++) {
        const b = hashCell(ix, iy, iz) & mask;
        for (let k = bucketStart[b], end = bucketStart[b + 1]; k < end; k++) {
          const v = items[k];
          const dx = positions[3 * v] - cx, dy = positions[3 * v + 1] - cy, dz = positions[3 * v + 2] - cz;
          const d2 = dx * dx + dy * dy + dz * dz;
          if (d2 < bestD2 || (d2 === bestD2 && (best < 0 || v < best))) {
            best = v;
            bestD2 = d2;
          }
        }
      }
    }
  }
  return best;
}
