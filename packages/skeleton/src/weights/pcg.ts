// Preconditioned conjugate gradients for symmetric positive definite CSR systems, allocation-free per solve.
import { multiplyCsr, type CsrMatrix } from './csr';

/** z = M⁻¹ r for some approximation M of the system matrix. */
export interface Preconditioner {
  apply(r: Float64Array, z: Float64Array): void;
}

/** Jacobi: M = diag(A). A zero diagonal is treated as 1. */
export function jacobiPreconditioner(a: CsrMatrix): Preconditioner {
  const inverse = inverseDiagonal(a);
  return {
    apply(r, z) {
      for (let i = 0; i < inverse.length; i++) z[i] = r[i] * inverse[i];
    },
  };
}

/**
 * Incomplete Cholesky without fill, IC(0): L on the lower pattern of A with L·Lᵀ ≈ A. It exists for
 * M-matrices (as the clamped cotangent system is); on a breakdown elsewhere this returns null, and the
 * caller falls back to Jacobi.
 */
export function incompleteCholesky(a: CsrMatrix): Preconditioner | null {
  const ic = new IncompleteCholesky(a.n, a.val.length);
  return ic.factor(a) ? ic : null;
}

/**
 * IC(0) with buffers allocated once for matrices of up to `maxN` rows and `maxNonZeros` entries, so that
 * many systems (one per bone) can be factored without allocating. Columns of each row must be sorted.
 */
export class IncompleteCholesky implements Preconditioner {
  private n = 0;
  private readonly lPtr: Int32Array;
  private readonly lCol: Int32Array;
  private readonly lVal: Float64Array;

  constructor(maxN: number, maxNonZeros: number) {
    this.lPtr = new Int32Array(maxN + 1);
    this.lCol = new Int32Array(maxNonZeros);
    this.lVal = new Float64Array(maxNonZeros);
  }

  /** Factors `a`; false on a breakdown (a row without a positive pivot), which leaves this unusable. */
  factor(a: CsrMatrix): boolean {
    const { n, rowPtr, col, val } = a;
    const { lPtr, lCol, lVal } = this;
    this.n = n;
    // Lower triangle of each row, its diagonal last.
    let p = 0;
    for (let r = 0; r < n; r++) {
      lPtr[r] = p;
      let diagonal = NaN;
      for (let k = rowPtr[r], end = rowPtr[r + 1]; k < end; k++) {
        const c = col[k];
        if (c < r) {
          lCol[p] = c;
          lVal[p++] = val[k];
        } else if (c === r) diagonal = val[k];
      }
      if (!(diagonal > 0)) return false;
      lCol[p] = r;
      lVal[p++] = diagonal;
    }
    lPtr[n] = p;
    for (let r = 0; r < n; r++) {
      const rs = lPtr[r],
        re = lPtr[r + 1] - 1; // re: the diagonal
      for (let q = rs; q < re; q++) {
        const k = lCol[q];
        // L_rk = (A_rk - Σ_{m<k} L_rm L_km) / L_kk, over the common pattern of rows r and k.
        let s = lVal[q];
        let i = rs,
          j = lPtr[k];
        const je = lPtr[k + 1] - 1;
        while (i < q && j < je) {
          const ci = lCol[i],
            cj = lCol[j];
          if (ci === cj) s -= lVal[i++] * lVal[j++];
          else if (ci < cj) i++;
          else j++;
        }
        lVal[q] = s / lVal[je];
      }
      let d = lVal[re];
      for (let q = rs; q < re; q++) d -= lVal[q] * lVal[q];
      if (!(d > 0)) return false;
      lVal[re] = Math.sqrt(d);
    }
    return true;
  }

  apply(r: Float64Array, z: Float64Array): void {
    const { n, lPtr, lCol, lVal } = this;
    // Forward: L y = r (y kept in z).
    for (let i = 0; i < n; i++) {
      let s = r[i];
      const end = lPtr[i + 1] - 1;
      for (let p = lPtr[i]; p < end; p++) s -= lVal[p] * z[lCol[p]];
      z[i] = s / lVal[end];
    }
    // Backward: Lᵀ z = y, column by column from the rows of L.
    for (let i = n - 1; i >= 0; i--) {
      const end = lPtr[i + 1] - 1;
      const zi = (z[i] /= lVal[end]);
      for (let p = lPtr[i]; p < end; p++) z[lCol[p]] -= lVal[p] * zi;
    }
  }
}

/** Scratch vectors of one size, reused by every solve. */
export interface PcgWorkspace {
  readonly r: Float64Array;
  readonly z: Float64Array;
  readonly p: Float64Array;
  readonly q: Float64Array;
}

export function createPcgWorkspace(n: number): PcgWorkspace {
  return { r: new Float64Array(n), z: new Float64Array(n), p: new Float64Array(n), q: new Float64Array(n) };
}

export interface PcgOptions {
  /**
   * Stop when every |r_i| / A_ii ≤ tolerance, r = b − A x: no vertex would move by more than this in a
   * Jacobi step. Unlike ‖r‖/‖b‖ it is not fooled by a few rows with huge diagonals (vertices on a bone).
   */
  tolerance: number;
  maxIterations: number;
  /** Polled every 16 iterations; returning true ends the solve early (its result is then partial). */
  shouldStop?: () => boolean;
}

export interface PcgResult {
  readonly iterations: number;
  /** max_i |r_i| / A_ii at the end. */
  readonly residual: number;
  readonly converged: boolean;
  readonly stopped: boolean;
}

/** 1 / A_ii per row (1 where the diagonal is not positive): the scale of {@link PcgOptions.tolerance}. */
export function inverseDiagonal(a: CsrMatrix, out = new Float64Array(a.n)): Float64Array {
  for (let r = 0; r < a.n; r++) {
    let d = 0;
    for (let k = a.rowPtr[r]; k < a.rowPtr[r + 1]; k++) if (a.col[k] === r) d = a.val[k];
    out[r] = d > 0 ? 1 / d : 1;
  }
  return out;
}

/**
 * Solves A x = b in place, starting from the given x. `invDiagonal` is {@link inverseDiagonal}(A),
 * passed in so that many solves with one matrix compute it once.
 */
export function solvePcg(
  a: CsrMatrix,
  b: Float64Array,
  x: Float64Array,
  preconditioner: Preconditioner,
  invDiagonal: Float64Array,
  ws: PcgWorkspace,
  options: PcgOptions,
): PcgResult {
  const { n, rowPtr, col, val } = a;
  const { r, z, p, q } = ws;
  const tolerance = options.tolerance;
  multiplyCsr(a, x, q);
  let residual = 0;
  for (let i = 0; i < n; i++) {
    r[i] = b[i] - q[i];
    const s = Math.abs(r[i]) * invDiagonal[i];
    if (s > residual) residual = s;
  }
  if (residual <= tolerance) return { iterations: 0, residual, converged: true, stopped: false };
  preconditioner.apply(r, z);
  let rz = 0;
  for (let i = 0; i < n; i++) {
    p[i] = z[i];
    rz += r[i] * z[i];
  }
  let iteration = 0;
  while (iteration < options.maxIterations) {
    iteration++;
    // q = A p and p·q in one pass.
    let pq = 0;
    for (let row = 0; row < n; row++) {
      let sum = 0;
      for (let k = rowPtr[row], end = rowPtr[row + 1]; k < end; k++) sum += val[k] * p[col[k]];
      q[row] = sum;
      pq += p[row] * sum;
    }
    if (!(pq > 0)) break; // not positive definite along p, or exact convergence
    const alpha = rz / pq;
    residual = 0;
    for (let i = 0; i < n; i++) {
      x[i] += alpha * p[i];
      const ri = (r[i] -= alpha * q[i]);
      const s = (ri < 0 ? -ri : ri) * invDiagonal[i];
      if (s > residual) residual = s;
    }
    if (residual <= tolerance) return { iterations: iteration, residual, converged: true, stopped: false };
    if ((iteration & 15) === 0 && options.shouldStop?.()) {
      return { iterations: iteration, residual, converged: false, stopped: true };
    }
    preconditioner.apply(r, z);
    let rzNext = 0;
    for (let i = 0; i < n; i++) rzNext += r[i] * z[i];
    const beta = rzNext / rz;
    rz = rzNext;
    for (let i = 0; i < n; i++) p[i] = z[i] + beta * p[i];
  }
  return { iterations: iteration, residual, converged: residual <= tolerance, stopped: false };
}
