// Compressed sparse row matrices: the storage of the heat system and its preconditioner.

/** A square sparse matrix; columns within a row are sorted ascending. */
export interface CsrMatrix {
  readonly n: number;
  /** Row r spans entries rowPtr[r] .. rowPtr[r+1]-1. */
  readonly rowPtr: Int32Array;
  readonly col: Int32Array;
  readonly val: Float64Array;
}

/** y = A x. */
export function multiplyCsr(a: CsrMatrix, x: Float64Array, y: Float64Array): void {
  const { n, rowPtr, col, val } = a;
  for (let r = 0; r < n; r++) {
    let s = 0;
    for (let k = rowPtr[r], end = rowPtr[r + 1]; k < end; k++) s += val[k] * x[col[k]];
    y[r] = s;
  }
}

/** A CSR matrix from a dense row-major one (tests and small systems). */
export function csrFromDense(dense: ArrayLike<number>, n: number): CsrMatrix {
  const rowPtr = new Int32Array(n + 1);
  const col: number[] = [];
  const val: number[] = [];
  for (let r = 0; r < n; r++) {
    for (let c = 0; c < n; c++) {
      const v = dense[r * n + c];
      if (v !== 0) {
        col.push(c);
        val.push(v);
      }
    }
    rowPtr[r + 1] = col.length;
  }
  return { n, rowPtr, col: Int32Array.from(col), val: Float64Array.from(val) };
}
