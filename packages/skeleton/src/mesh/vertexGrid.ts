// A uniform hash grid over vertex positions (all of a mesh's vertices or a subset), built in O(n) by a
// counting sort of the vertices by cell, then queried by sphere: only the cells the sphere overlaps are read.
// Used by the paint brush (per dab, per pose) and by automatic weights (nearest heated vertex).
import { boundingBox } from './bounds';

/** Float32 for a posed mesh on screen, Float64 inside a bind. */
export type GridPositions = Float32Array | Float64Array;

export interface VertexGrid<P extends GridPositions = Float32Array> {
  readonly positions: P;
  readonly cellSize: number;
  /** Bucket b holds items[bucketStart[b] .. bucketStart[b+1]-1]; a bucket may hold several cells. */
  readonly bucketStart: Int32Array;
  /** The vertices in the grid, by bucket. */
  readonly items: Int32Array;
  readonly mask: number;
}

export interface VertexGridOptions {
  /** Edge of a cell; by default a few dozen vertices per cell on a typical surface mesh. */
  readonly cellSize?: number;
  /** Only these vertices (distinct indices into `positions`, the first `count` of them) go into the grid. */
  readonly points?: ArrayLike<number>;
  readonly count?: number;
}

function hashCell(x: number, y: number, z: number): number {
  return Math.imul(x, 73856093) ^ Math.imul(y, 19349663) ^ Math.imul(z, 83492791);
}

/**
 * A grid over `positions` (xyz per vertex; the grid keeps a reference, rebuild it when they move).
 * Queries are fastest with `cellSize` near the query radius.
 */
export function buildVertexGrid<P extends GridPositions>(positions: P, options: VertexGridOptions = {}): VertexGrid<P> {
  const { points } = options;
  const n = points ? (options.count ?? points.length) : Math.floor(positions.length / 3);
  const size =
    options.cellSize !== undefined && options.cellSize > 0 ? options.cellSize : defaultCellSize(positions, points, n);
  let buckets = 1;
  while (buckets < n) buckets <<= 1;
  const mask = buckets - 1;
  const inv = 1 / size;
  const bucketOf = new Int32Array(n);
  const bucketStart = new Int32Array(buckets + 1);
  for (let i = 0; i < n; i++) {
    const o = 3 * (points ? points[i] : i);
    const b =
      hashCell(Math.floor(positions[o] * inv), Math.floor(positions[o + 1] * inv), Math.floor(positions[o + 2] * inv)) &
      mask;
    bucketOf[i] = b;
    bucketStart[b + 1]++;
  }
  for (let b = 0; b < buckets; b++) bucketStart[b + 1] += bucketStart[b];
  const fill = bucketStart.slice(0, buckets);
  const items = new Int32Array(n);
  for (let i = 0; i < n; i++) items[fill[bucketOf[i]]++] = points ? points[i] : i;
  return { positions, cellSize: size, bucketStart, items, mask };
}

/** About 30 vertices per cell if the vertices spread over the bounding box's largest face. */
function defaultCellSize(positions: GridPositions, points: ArrayLike<number> | undefined, n: number): number {
  if (n === 0) return 1;
  const { min, max } = boundingBox(positions, points, n);
  const e = [max[0] - min[0], max[1] - min[1], max[2] - min[2]].sort((a, b) => b - a);
  const area = e[0] * e[1] || e[0] * e[0] || 1;
  return Math.sqrt((30 * area) / n);
}

/**
 * Writes the grid's vertices within `radius` of (cx, cy, cz) into `out` with their squared distances into
 * `outDistance2`, and returns how many (each vertex once, in no particular order). The outputs need room
 * for every vertex the sphere can hold (the grid's vertex count is always enough). Allocates nothing.
 */
export function queryVertexGrid(
  grid: VertexGrid<GridPositions>,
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
  const x0 = Math.floor((cx - radius) * inv),
    x1 = Math.floor((cx + radius) * inv);
  const y0 = Math.floor((cy - radius) * inv),
    y1 = Math.floor((cy + radius) * inv);
  const z0 = Math.floor((cz - radius) * inv),
    z1 = Math.floor((cz + radius) * inv);
  let count = 0;
  const cells = (x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1);
  if (!(cells <= items.length)) {
    // A sphere larger than the mesh's grid: a plain scan is cheaper than visiting the empty cells
    // (in vertex order when the grid holds every vertex: a brush dab applies its hits in that order).
    const all = 3 * items.length === positions.length;
    for (let k = 0, n = items.length; k < n; k++) {
      const v = all ? k : items[k];
      const dx = positions[3 * v] - cx,
        dy = positions[3 * v + 1] - cy,
        dz = positions[3 * v + 2] - cz;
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
          const px = positions[3 * v],
            py = positions[3 * v + 1],
            pz = positions[3 * v + 2];
          const dx = px - cx,
            dy = py - cy,
            dz = pz - cz;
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

/**
 * The grid's vertex nearest to (cx, cy, cz) within `radius` (the lower index on a tie), or -1. Without a
 * radius, the nearest at any distance: the search sphere starts at one cell and doubles until it holds a
 * vertex (a vertex found within r is the nearest of all, as every vertex within r was looked at).
 * Allocates nothing.
 */
export function nearestVertex(
  grid: VertexGrid<GridPositions>,
  cx: number,
  cy: number,
  cz: number,
  radius = Infinity,
): number {
  if (Number.isFinite(radius)) return nearestWithin(grid, cx, cy, cz, radius);
  for (let r = grid.cellSize; ; r *= 2) {
    // Once the sphere's cells outnumber the vertices, one scan of them all is the cheaper last step.
    if (!(boxCells(grid, cx, cy, cz, r) <= grid.items.length)) return nearestWithin(grid, cx, cy, cz, Infinity);
    const best = nearestWithin(grid, cx, cy, cz, r);
    if (best >= 0) return best;
  }
}

/** How many cells the box around the sphere of `radius` at (cx, cy, cz) spans (NaN for an infinite one). */
function boxCells(grid: VertexGrid<GridPositions>, cx: number, cy: number, cz: number, radius: number): number {
  const inv = 1 / grid.cellSize;
  return (
    (Math.floor((cx + radius) * inv) - Math.floor((cx - radius) * inv) + 1) *
    (Math.floor((cy + radius) * inv) - Math.floor((cy - radius) * inv) + 1) *
    (Math.floor((cz + radius) * inv) - Math.floor((cz - radius) * inv) + 1)
  );
}

function nearestWithin(grid: VertexGrid<GridPositions>, cx: number, cy: number, cz: number, radius: number): number {
  const { positions, bucketStart, items, mask } = grid;
  const inv = 1 / grid.cellSize;
  let best = -1;
  let bestD2 = radius * radius;
  if (!(boxCells(grid, cx, cy, cz, radius) <= items.length)) {
    // More cells than vertices (or a sphere without bound): scanning the vertices is cheaper.
    for (let k = 0, n = items.length; k < n; k++) {
      const v = items[k];
      const dx = positions[3 * v] - cx,
        dy = positions[3 * v + 1] - cy,
        dz = positions[3 * v + 2] - cz;
      const d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < bestD2 || (d2 === bestD2 && (best < 0 || v < best))) {
        best = v;
        bestD2 = d2;
      }
    }
    return best;
  }
  const x1 = Math.floor((cx + radius) * inv),
    y1 = Math.floor((cy + radius) * inv),
    z1 = Math.floor((cz + radius) * inv);
  for (let ix = Math.floor((cx - radius) * inv); ix <= x1; ix++) {
    for (let iy = Math.floor((cy - radius) * inv); iy <= y1; iy++) {
      for (let iz = Math.floor((cz - radius) * inv); iz <= z1; iz++) {
        const b = hashCell(ix, iy, iz) & mask;
        for (let k = bucketStart[b], end = bucketStart[b + 1]; k < end; k++) {
          const v = items[k];
          const dx = positions[3 * v] - cx,
            dy = positions[3 * v + 1] - cy,
            dz = positions[3 * v + 2] - cz;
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
