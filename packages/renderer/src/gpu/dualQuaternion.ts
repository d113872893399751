// Skin matrices to dual quaternions, on the CPU once per joint per frame.
// Why on the CPU: there are far fewer joints than vertices, so converting J matrices here is cheaper than
// converting 4–8 matrices per vertex in the shader, and the shader stays a plain blend.

/** Floats per joint: real part, dual part, then the 3 columns of the stretch, each padded to a texel. */
export const DUAL_QUATERNION_FLOATS = 20;

/**
 * Writes DUAL_QUATERNION_FLOATS per joint into `out`: the rotation quaternion r (x, y, z, w), the dual part
 * ½·(t, 0)·r, and the stretch S = Rᵀ·A (A the matrix's linear part) as three xyz0 columns. As in
 * @bonework/skeleton's skinDualQuaternion (Kavan et al.), the shader blends S linearly and applies it
 * first, then the blended rigid part, so GPU and CPU dual-quaternion skinning agree, scale included.
 */
export function matricesToDualQuaternions(matrices: Float32Array, count: number, out: Float32Array): void {
  for (let j = 0; j < count; j++) {
    const m = 16 * j;
    const sx = Math.hypot(matrices[m], matrices[m + 1], matrices[m + 2]) || 1;
    const sy = Math.hypot(matrices[m + 4], matrices[m + 5], matrices[m + 6]) || 1;
    const sz = Math.hypot(matrices[m + 8], matrices[m + 9], matrices[m + 10]) || 1;
    const m00 = matrices[m] / sx,
      m10 = matrices[m + 1] / sx,
      m20 = matrices[m + 2] / sx;
    const m01 = matrices[m + 4] / sy,
      m11 = matrices[m + 5] / sy,
      m21 = matrices[m + 6] / sy;
    const m02 = matrices[m + 8] / sz,
      m12 = matrices[m + 9] / sz,
      m22 = matrices[m + 10] / sz;
    // Shepperd's method: pick the largest diagonal term for a stable square root.
    let x: number, y: number, z: number, w: number;
    const trace = m00 + m11 + m22;
    if (trace > 0) {
      const s = 0.5 / Math.sqrt(trace + 1);
      w = 0.25 / s;
      x = (m21 - m12) * s;
      y = (m02 - m20) * s;
      z = (m10 - m01) * s;
    } else if (m00 > m11 && m00 > m22) {
      const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
      w = (m21 - m12) / s;
      x = 0.25 * s;
      y = (m01 + m10) / s;
      z = (m02 + m20) / s;
    } else if (m11 > m22) {
      const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
      w = (m02 - m20) / s;
      x = (m01 + m10) / s;
      y = 0.25 * s;
      z = (m12 + m21) / s;
    } else {
      const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
      w = (m10 - m01) / s;
      x = (m02 + m20) / s;
      y = (m12 + m21) / s;
      z = 0.25 * s;
    }
    const len = Math.hypot(x, y, z, w) || 1;
    x /= len;
    y /= len;
    z /= len;
    w /= len;
    const tx = matrices[m + 12],
      ty = matrices[m + 13],
      tz = matrices[m + 14];
    const o = DUAL_QUATERNION_FLOATS * j;
    out[o] = x;
    out[o + 1] = y;
    out[o + 2] = z;
    out[o + 3] = w;
    // dual = ½ · (t, 0) ⊗ r
    out[o + 4] = 0.5 * (tx * w + ty * z - tz * y);
    out[o + 5] = 0.5 * (-tx * z + ty * w + tz * x);
    out[o + 6] = 0.5 * (tx * y - ty * x + tz * w);
    out[o + 7] = -0.5 * (tx * x + ty * y + tz * z);
    // R from the unit quaternion (rows r0, r1, r2), then column c of S = Rᵀ·A is Rᵀ·(column c of A).
    const r00 = 1 - 2 * (y * y + z * z),
      r01 = 2 * (x * y - w * z),
      r02 = 2 * (x * z + w * y);
    const r10 = 2 * (x * y + w * z),
      r11 = 1 - 2 * (x * x + z * z),
      r12 = 2 * (y * z - w * x);
    const r20 = 2 * (x * z - w * y),
      r21 = 2 * (y * z + w * x),
      r22 = 1 - 2 * (x * x + y * y);
    for (let c = 0; c < 3; c++) {
      const ax = matrices[m + 4 * c],
        ay = matrices[m + 4 * c + 1],
        az = matrices[m + 4 * c + 2];
      const s = o + 8 + 4 * c;
      out[s] = r00 * ax + r10 * ay + r20 * az;
      out[s + 1] = r01 * ax + r11 * ay + r21 * az;
      out[s + 2] = r02 * ax + r12 * ay + r22 * az;
      out[s + 3] = 0;
    }
  }
}
