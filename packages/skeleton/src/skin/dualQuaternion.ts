// Skin matrices to dual quaternions, once per joint per frame: the one preparation the CPU skinning
// (skinDualQuaternion) and the renderer's shader (its joint texture) both use, so the two agree.

import { rotationOfMatrix } from '../math/transform';

const scratchMatrix = new Float64Array(16);
const scratchRotation = new Float64Array(4);

/**
 * Splits the skin matrix M at `matrices[mo..mo+16]` into a rigid part, a unit dual quaternion (real x y z w,
 * then dual ½·(t, 0)·r), and the stretch S = Rᵀ·A left of its linear part A (Kavan et al.: the stretch is
 * blended linearly and applied first, the rigid part is blended as dual quaternions; exact for one influence
 * whatever the scale). Writes 8 floats at `out[o]`, then S's three columns, each `columnStride` floats apart
 * (3: packed; 4: padded with 0, one RGBA texel each). A mirror (negative determinant) stays in the stretch.
 * Returns whether the stretch is not the identity (1e-6), so that rigid skins can skip it. No allocation.
 */
export function writeDualQuaternion(
  matrices: ArrayLike<number>,
  mo: number,
  out: Float32Array | Float64Array,
  o: number,
  columnStride: 3 | 4,
): boolean {
  const m = scratchMatrix;
  for (let k = 0; k < 16; k++) m[k] = matrices[mo + k];
  const q = scratchRotation;
  rotationOfMatrix(q, m);
  const x = q[0],
    y = q[1],
    z = q[2],
    w = q[3];
  const tx = m[12],
    ty = m[13],
    tz = m[14];
  out[o] = x;
  out[o + 1] = y;
  out[o + 2] = z;
  out[o + 3] = w;
  out[o + 4] = 0.5 * (tx * w + ty * z - tz * y);
  out[o + 5] = 0.5 * (-tx * z + ty * w + tz * x);
  out[o + 6] = 0.5 * (tx * y - ty * x + tz * w);
  out[o + 7] = -0.5 * (tx * x + ty * y + tz * z);
  // R from the unit quaternion (rows r0, r1, r2); column c of S = Rᵀ·A is Rᵀ·(column c of A).
  const r00 = 1 - 2 * (y * y + z * z),
    r01 = 2 * (x * y - w * z),
    r02 = 2 * (x * z + w * y);
  const r10 = 2 * (x * y + w * z),
    r11 = 1 - 2 * (x * x + z * z),
    r12 = 2 * (y * z - w * x);
  const r20 = 2 * (x * z - w * y),
    r21 = 2 * (y * z + w * x),
    r22 = 1 - 2 * (x * x + y * y);
  let stretched = false;
  for (let c = 0; c < 3; c++) {
    const ax = m[4 * c],
      ay = m[4 * c + 1],
      az = m[4 * c + 2];
    const s = o + 8 + columnStride * c;
    const s0 = r00 * ax + r10 * ay + r20 * az,
      s1 = r01 * ax + r11 * ay + r21 * az,
      s2 = r02 * ax + r12 * ay + r22 * az;
    out[s] = s0;
    out[s + 1] = s1;
    out[s + 2] = s2;
    if (columnStride === 4) out[s + 3] = 0;
    stretched ||=
      Math.abs(s0 - (c === 0 ? 1 : 0)) > 1e-6 ||
      Math.abs(s1 - (c === 1 ? 1 : 0)) > 1e-6 ||
      Math.abs(s2 - (c === 2 ? 1 : 0)) > 1e-6;
  }
  return stretched;
}
