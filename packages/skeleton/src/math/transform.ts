// Conversions between plain-data transforms and gl-matrix matrices, for edit-time code (not per frame).
// Edit-time math runs in Float64Array so that repeated edits do not pile up float32 rounding.
import { mat4, quat } from 'gl-matrix';
import type { Transform, Quat, Vec3 } from '../rig/transform';

/** A column-major 4x4 matrix in doubles. */
export function createMat4(): Float64Array {
  const m = new Float64Array(16);
  mat4.identity(m);
  return m;
}

/** Matrix of a local TRS transform: T · R · S (glTF order). */
export function transformToMatrix<M extends Float64Array | Float32Array>(t: Transform, out: M): M {
  mat4.fromRotationTranslationScale(out, t.rotation, t.translation, t.scale);
  return out;
}

const scratchRotation = new Float64Array(9);

function determinant3(m: ArrayLike<number>): number {
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
}
const scratchQuat = new Float64Array(4);

/**
 * TRS of a matrix. Exact for matrices without shear; with shear (a non-uniform scale above a rotated
 * child) the rotation is that of the normalized columns. A negative determinant (a mirror) becomes a
 * negative x scale, so that the rotation stays a proper rotation.
 */
export function matrixToTransform(m: ArrayLike<number>): Transform {
  const sx = rotationOfMatrix(scratchQuat, m);
  const q = scratchQuat;
  return {
    translation: [m[12], m[13], m[14]] as Vec3,
    rotation: [q[0], q[1], q[2], q[3]] as Quat,
    scale: [sx, Math.hypot(m[4], m[5], m[6]), Math.hypot(m[8], m[9], m[10])] as Vec3,
  };
}

/**
 * The rotation of a matrix's upper 3x3 (its normalized columns) as a unit quaternion, written to `out`;
 * returns the x scale (negative for a mirror, which is put on x so the rotation stays proper).
 * gl-matrix 3.4's `mat4.getRotation` divides rows instead of columns by the scale, which is wrong
 * under non-uniform scale, and allocates; this does neither. Safe per frame.
 */
export function rotationOfMatrix(out: Float64Array | Float32Array, m: ArrayLike<number>): number {
  let sx = Math.hypot(m[0], m[1], m[2]);
  const sy = Math.hypot(m[4], m[5], m[6]);
  const sz = Math.hypot(m[8], m[9], m[10]);
  if (determinant3(m) < 0) sx = -sx;
  // A zero-scale axis (a part scaled away by an animation) is divided by 1, so the rotation stays finite.
  const dx = sx || 1,
    dy = sy || 1,
    dz = sz || 1;
  const r = scratchRotation;
  r[0] = m[0] / dx;
  r[1] = m[1] / dx;
  r[2] = m[2] / dx;
  r[3] = m[4] / dy;
  r[4] = m[5] / dy;
  r[5] = m[6] / dy;
  r[6] = m[8] / dz;
  r[7] = m[9] / dz;
  r[8] = m[10] / dz;
  quat.fromMat3(out, r);
  quat.normalize(out, out);
  return sx;
}
