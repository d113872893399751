// Shortest paths through the inside cells of a voxel grid (Dijkstra over the 26 neighbours): the geodesic
// distance that finds a character's extremities, and the medial path (steps cost more near the skin) that
// runs down the middle of a limb from its tip to the body.
import { distanceToOutside, type Voxels } from './voxels';

export interface PathTree {
  /** Cost from the source per cell (Infinity where unreached). */
  readonly cost: Float64Array;
  /** The previous cell on the best path, -1 at the source and where unreached. */
  readonly previous: Int32Array;
}

/** A min-heap of cells keyed by cost (lazy deletion: a cell may be pushed again with a lower cost). */
class CellHeap {
  private cells = new Int32Array(1024);
  private keys = new Float64Array(1024);
  size = 0;
  push(cell: number, key: number): void {
    if (this.size === this.cells.length) {
      const cells = new Int32Array(2 * this.size),
        keys = new Float64Array(2 * this.size);
      cells.set(this.cells);
      keys.set(this.keys);
      this.cells = cells;
      this.keys = keys;
    }
    let i = this.size++;
    while (i > 0) {
      const parent = (i - 1) >> 1;
      if (this.keys[parent] <= key) break;
      this.cells[i] = this.cells[parent];
      this.keys[i] = this.keys[parent];
      i = parent;
    }
    this.cells[i] = cell;
    this.keys[i] = key;
  }
  /** Removes the smallest; returns its cell (its key is in `lastKey`). */
  pop(): number {
    const top = this.cells[0];
    this.lastKey = this.keys[0];
    const cell = this.cells[--this.size],
      key = this.keys[this.size];
    let i = 0;
    for (;;) {
      let child = 2 * i + 1;
      if (child >= this.size) break;
      if (child + 1 < this.size && this.keys[child + 1] < this.keys[child]) child++;
      if (this.keys[child] >= key) break;
      this.cells[i] = this.cells[child];
      this.keys[i] = this.keys[child];
      i = child;
    }
    this.cells[i] = cell;
    this.keys[i] = key;
    return top;
  }
  lastKey = 0;
}

/**
 * Dijkstra from `source` over the inside cells. A step's cost is its length in cells, divided by
 * `weight(cell)` of the cell it enters when given (higher weight, cheaper: the medial path).
 */
export function shortestPaths(v: Voxels, source: number, weight?: Float32Array): PathTree {
  const { nx, ny, nz, solid } = v;
  const cost = new Float64Array(nx * ny * nz).fill(Infinity);
  const previous = new Int32Array(nx * ny * nz).fill(-1);
  const steps: number[] = [],
    lengths: number[] = [];
  for (let dk = -1; dk <= 1; dk++)
    for (let dj = -1; dj <= 1; dj++)
      for (let di = -1; di <= 1; di++) {
        if (!di && !dj && !dk) continue;
        steps.push(di + nx * (dj + ny * dk));
        lengths.push(Math.sqrt(di * di + dj * dj + dk * dk));
      }
  const heap = new CellHeap();
  cost[source] = 0;
  heap.push(source, 0);
  while (heap.size > 0) {
    const q = heap.pop();
    if (heap.lastKey > cost[q]) continue;
    const i = q % nx,
      j = Math.floor(q / nx) % ny,
      k = Math.floor(q / (nx * ny));
    // Cells on the grid's border have no neighbour beyond it (the grid has a margin of outside cells).
    if (i === 0 || j === 0 || k === 0 || i === nx - 1 || j === ny - 1 || k === nz - 1) continue;
    for (let s = 0; s < steps.length; s++) {
      const n = q + steps[s];
      if (!solid[n]) continue;
      const c = cost[q] + (weight ? lengths[s] / weight[n] : lengths[s]);
      if (c < cost[n]) {
        cost[n] = c;
        previous[n] = q;
        heap.push(n, c);
      }
    }
  }
  return { cost, previous };
}

/** The cells from `cell` back to the source of the tree. */
export function pathTo(tree: PathTree, cell: number): number[] {
  const path: number[] = [];
  for (let c = cell; c >= 0; c = tree.previous[c]) path.push(c);
  return path;
}

/** The medial weight of each cell: its distance to the outside squared, so paths keep to the middle. */
export function medialWeight(distance: Float32Array): Float32Array {
  const w = new Float32Array(distance.length);
  for (let q = 0; q < w.length; q++) w[q] = Math.max(0.25, distance[q] * distance[q]);
  return w;
}

export { distanceToOutside };
