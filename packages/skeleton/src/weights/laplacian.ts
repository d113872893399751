// The cotangent Laplacian of a triangle mesh, as a symmetric stiffness matrix plus lumped vertex areas.
import type { CsrMatrix } from './csr';

/** Cotangents are clamped to [0, MAX_COT]: see {@link cotangentLaplacian}. */
const MAX_COT = 1e3;
/** A triangle is degenerate when its area is below this fraction of its longest edge squared. */
const DEGENERATE_RATIO = 1e-8;

export interface MeshLaplacian {
  /**
   * K with K_ij = -½(cot α_ij + cot β_ij) and K_ii = -Σ_j K_ij: positive semidefinite, its null space the
   * constants of each connected part. Every row stores its diagonal, even when zero.
   */
  readonly stiffness: CsrMatrix;
  /** Index of each row's diagonal entry in `stiffness`. */
  readonly diagonal: Int32Array;
  /** Barycentric (one third of each incident triangle) area per vertex; always ≥ 0. */
  readonly areas: Float64Array;
  /** The non-degenerate triangles, which the Laplacian was built from. */
  readonly triangles: Uint32Array;
}

/**
 * Builds the Laplacian of a welded mesh, skipping degenerate (near-zero area) triangles.
 * Clamping every cotangent to [0, MAX_COT] keeps each triangle's contribution positive semidefinite
 * and makes K an M-matrix: the heat solution then obeys a maximum principle (weights stay in [0, 1] up to
 * solver tolerance) and incomplete Cholesky cannot break down. Without the clamp, obtuse triangles give
 * positive off-diagonals and slivers give huge ones.
 * Solving (K + A·H) w = A·H·p is Baran & Popović's (-Δ + H) w = H p multiplied by the areas A: symmetric.
 */
export function cotangentLaplacian(positions: Float64Array, count: number, triangles: Uint32Array): MeshLaplacian {
  const triangleCount = triangles.length / 3;
  const areas = new Float64Array(count);
  const kept = new Uint32Array(triangles.length);
  const cot = new Float64Array(triangles.length); // cotangent at each corner of each kept triangle
  let keptCount = 0;
  for (let f = 0; f < triangleCount; f++) {
    const a = triangles[3 * f],
      b = triangles[3 * f + 1],
      c = triangles[3 * f + 2];
    const abx = positions[3 * b] - positions[3 * a],
      aby = positions[3 * b + 1] - positions[3 * a + 1],
      abz = positions[3 * b + 2] - positions[3 * a + 2];
    const acx = positions[3 * c] - positions[3 * a],
      acy = positions[3 * c + 1] - positions[3 * a + 1],
      acz = positions[3 * c + 2] - positions[3 * a + 2];
    const bcx = acx - abx,
      bcy = acy - aby,
      bcz = acz - abz;
    const nx = aby * acz - abz * acy,
      ny = abz * acx - abx * acz,
      nz = abx * acy - aby * acx;
    const doubleArea = Math.sqrt(nx * nx + ny * ny + nz * nz);
    const ab2 = abx * abx + aby * aby + abz * abz,
      ac2 = acx * acx + acy * acy + acz * acz,
      bc2 = bcx * bcx + bcy * bcy + bcz * bcz;
    const longest2 = Math.max(ab2, ac2, bc2);
    if (!(doubleArea > 2 * DEGENERATE_RATIO * longest2)) continue; // also rejects NaN
    const k = 3 * keptCount++;
    kept[k] = a;
    kept[k + 1] = b;
    kept[k + 2] = c;
    // cot of the angle at a corner = (e1 · e2) / |e1 × e2|, |e1 × e2| = 2·area for every corner.
    cot[k] = clampCot((abx * acx + aby * acy + abz * acz) / doubleArea);
    cot[k + 1] = clampCot((-abx * bcx - aby * bcy - abz * bcz) / doubleArea);
    cot[k + 2] = clampCot((acx * bcx + acy * bcy + acz * bcz) / doubleArea);
    const third = doubleArea / 6;
    areas[a] += third;
    areas[b] += third;
    areas[c] += third;
  }

  // Rows hold the diagonal plus two entries per incident triangle, then get sorted and merged.
  const rowCount = new Int32Array(count + 1);
  for (let v = 0; v < count; v++) rowCount[v + 1] = 1;
  for (let k = 0; k < 3 * keptCount; k++) rowCount[kept[k] + 1] += 2;
  for (let v = 0; v < count; v++) rowCount[v + 1] += rowCount[v];
  const fill = rowCount.slice(0, count);
  const col = new Int32Array(rowCount[count]);
  const val = new Float64Array(rowCount[count]);
  for (let v = 0; v < count; v++) col[fill[v]++] = v;
  const put = (i: number, j: number, w: number) => {
    const p = fill[i]++;
    col[p] = j;
    val[p] = -w;
    const q = fill[j]++;
    col[q] = i;
    val[q] = -w;
  };
  for (let f = 0; f < keptCount; f++) {
    const a = kept[3 * f],
      b = kept[3 * f + 1],
      c = kept[3 * f + 2];
    put(b, c, 0.5 * cot[3 * f]);
    put(a, c, 0.5 * cot[3 * f + 1]);
    put(a, b, 0.5 * cot[3 * f + 2]);
  }

  // Sort each row by column (rows are short), merge duplicates, and set the diagonal to minus the row sum.
  const rowPtr = new Int32Array(count + 1);
  let out = 0;
  for (let v = 0; v < count; v++) {
    const start = rowCount[v],
      end = rowCount[v + 1];
    for (let i = start + 1; i < end; i++) {
      const c = col[i],
        w = val[i];
      let j = i - 1;
      while (j >= start && col[j] > c) {
        col[j + 1] = col[j];
        val[j + 1] = val[j];
        j--;
      }
      col[j + 1] = c;
      val[j + 1] = w;
    }
    const rowStart = out;
    let sum = 0;
    let diag = -1;
    for (let i = start; i < end; i++) {
      if (out > rowStart && col[out - 1] === col[i]) {
        val[out - 1] += val[i];
      } else {
        col[out] = col[i];
        val[out] = val[i];
        out++;
      }
      if (col[i] !== v) sum += val[i];
      else diag = out - 1;
    }
    val[diag] = -sum;
    rowPtr[v + 1] = out;
  }
  const stiffness: CsrMatrix = { n: count, rowPtr, col: col.slice(0, out), val: val.slice(0, out) };
  const diagonal = new Int32Array(count);
  for (let v = 0; v < count; v++) {
    for (let k = rowPtr[v]; k < rowPtr[v + 1]; k++) if (stiffness.col[k] === v) diagonal[v] = k;
  }
  return { stiffness, diagonal, areas, triangles: kept.slice(0, 3 * keptCount) };
}

function clampCot(c: number): number {
  return c > 0 ? (c < MAX_COT ? c : MAX_COT) : 0;
}
