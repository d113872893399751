// The part of the mesh a bone's heat reaches: each bone's system is solved there only.
import type { CsrMatrix } from './csr';

/**
 * Finds, for one bone at a time, the vertices within `radius` screening lengths of the vertices that
 * take heat from it, and extracts the system restricted to them (zero outside: a Dirichlet boundary).
 *
 * Why this keeps the result: (-Δ + H) w = H p is a screened Poisson equation whose solution falls off
 * like exp(-s/d) with surface distance s from the bone's heated region, d = 1/√H the local distance to
 * the bones. Distances are measured along mesh edges in units of the local d (edges through vertices
 * without heat cost nothing, since heat diffuses through them undamped), so the cut-off lies where the
 * true weight is about exp(-radius), far below the pruning threshold; the boundary error only decays
 * further inwards. Each bone then costs in proportion to its region, not to the mesh.
 * Buffers are allocated once for the whole mesh; nothing is allocated per bone beyond a small header.
 */
export class BoneRegion {
  /** Vertices of the current region, ascending (so that submatrix rows keep sorted columns). */
  readonly vertices: Int32Array;
  count = 0;
  private readonly local: Int32Array;
  private readonly distance: Float64Array;
  private readonly touched: Int32Array;
  private touchedCount = 0;
  private readonly heapVertex: Int32Array;
  private readonly heapKey: Float64Array;
  /** Per matrix entry: the edge's length in screening lengths (averaged over its two ends). */
  private readonly edgeCost: Float64Array;
  private readonly rowPtr: Int32Array;
  private readonly col: Int32Array;
  private readonly val: Float64Array;

  constructor(
    private readonly matrix: CsrMatrix,
    positions: Float64Array,
    /** 1/d per vertex: √H (0 where a vertex takes no heat). */
    inverseLength: Float64Array,
  ) {
    const n = matrix.n,
      nnz = matrix.val.length;
    this.edgeCost = new Float64Array(nnz);
    for (let v = 0; v < n; v++) {
      for (let k = matrix.rowPtr[v]; k < matrix.rowPtr[v + 1]; k++) {
        const u = matrix.col[k];
        const dx = positions[3 * u] - positions[3 * v],
          dy = positions[3 * u + 1] - positions[3 * v + 1],
          dz = positions[3 * u + 2] - positions[3 * v + 2];
        this.edgeCost[k] = 0.5 * Math.sqrt(dx * dx + dy * dy + dz * dz) * (inverseLength[v] + inverseLength[u]);
      }
    }
    this.vertices = new Int32Array(n);
    this.local = new Int32Array(n).fill(-1);
    this.distance = new Float64Array(n).fill(Infinity);
    this.touched = new Int32Array(n);
    this.heapVertex = new Int32Array(nnz + n);
    this.heapKey = new Float64Array(nnz + n);
    this.rowPtr = new Int32Array(n + 1);
    this.col = new Int32Array(nnz);
    this.val = new Float64Array(nnz);
  }

  /** Grows the region from `seeds` (count of them used) out to `radius`; then `vertices[0..count)` holds it. */
  grow(seeds: ArrayLike<number>, seedCount: number, radius: number): void {
    const { distance, touched, heapVertex, heapKey, edgeCost } = this;
    const { rowPtr, col } = this.matrix;
    for (let i = 0; i < this.touchedCount; i++) {
      distance[touched[i]] = Infinity;
      this.local[touched[i]] = -1;
    }
    this.touchedCount = 0;
    let heapSize = 0;
    const push = (v: number, key: number) => {
      let i = heapSize++;
      while (i > 0) {
        const parent = (i - 1) >> 1;
        if (heapKey[parent] <= key) break;
        heapKey[i] = heapKey[parent];
        heapVertex[i] = heapVertex[parent];
        i = parent;
      }
      heapKey[i] = key;
      heapVertex[i] = v;
    };
    for (let s = 0; s < seedCount; s++) {
      const v = seeds[s];
      if (distance[v] === Infinity) touched[this.touchedCount++] = v;
      distance[v] = 0;
      push(v, 0);
    }
    while (heapSize > 0) {
      const v = heapVertex[0],
        key = heapKey[0];
      // Pop: move the last element down from the root.
      const lastKey = heapKey[--heapSize],
        lastVertex = heapVertex[heapSize];
      let i = 0;
      for (;;) {
        let c = 2 * i + 1;
        if (c >= heapSize) break;
        if (c + 1 < heapSize && heapKey[c + 1] < heapKey[c]) c++;
        if (heapKey[c] >= lastKey) break;
        heapKey[i] = heapKey[c];
        heapVertex[i] = heapVertex[c];
        i = c;
      }
      heapKey[i] = lastKey;
      heapVertex[i] = lastVertex;
      if (key > distance[v]) continue; // stale entry
      for (let k = rowPtr[v], end = rowPtr[v + 1]; k < end; k++) {
        const u = col[k];
        const next = key + edgeCost[k];
        if (next <= radius && next < distance[u]) {
          if (distance[u] === Infinity) touched[this.touchedCount++] = u;
          distance[u] = next;
          push(u, next);
        }
      }
    }
    // Ascending vertex order: mark, then gather by one pass over the marked.
    const marked = this.touched.subarray(0, this.touchedCount).sort();
    for (let i = 0; i < marked.length; i++) {
      this.vertices[i] = marked[i];
      this.local[marked[i]] = i;
    }
    this.count = marked.length;
  }

  /** Index of vertex v in the current region, or -1. */
  localIndex(v: number): number {
    return this.local[v];
  }

  /** The matrix restricted to the current region (rows and columns), in buffers reused by every call. */
  submatrix(): CsrMatrix {
    const { rowPtr, col, val, local, vertices } = this;
    const m = this.matrix;
    let p = 0;
    for (let i = 0; i < this.count; i++) {
      rowPtr[i] = p;
      const v = vertices[i];
      for (let k = m.rowPtr[v], end = m.rowPtr[v + 1]; k < end; k++) {
        const c = local[m.col[k]];
        if (c >= 0) {
          col[p] = c;
          val[p++] = m.val[k];
        }
      }
    }
    rowPtr[this.count] = p;
    return { n: this.count, rowPtr, col, val };
  }
}
