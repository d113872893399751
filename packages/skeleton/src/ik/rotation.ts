// The rotation algebra the IK solvers share, on caller-owned Float64Array scratch (no allocation).
// Matrices are column-major mat4s; only their upper 3x3 (the linear part) is read.
import { quat, vec3 } from 'gl-matrix';

type V = Float64Array;

/** out = M · v (linear part of a mat4, no translation), v read at offset `o`. */
export function applyLinear(out: V, m: ArrayLike<number>, v: ArrayLike<number>, o = 0): V {
  const x = v[o],
    y = v[o + 1],
    z = v[o + 2];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return out;
}

/** out = M⁻¹ · v for the linear part of a mat4 (Cramer's rule). False, out untouched, if M is singular. */
export function solveLinear(out: V, m: ArrayLike<number>, v: ArrayLike<number>): boolean {
  const a = m[0],
    b = m[4],
    c = m[8];
  const d = m[1],
    e = m[5],
    f = m[9];
  const g = m[2],
    h = m[6],
    i = m[10];
  const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  const scale = Math.abs(a) + Math.abs(b) + Math.abs(c) + Math.abs(d) + Math.abs(e) + Math.abs(f) + Math.abs(g);
  if (!(Math.abs(det) > 1e-12 * (scale + Math.abs(h) + Math.abs(i)) ** 3)) return false;
  const x = v[0],
    y = v[1],
    z = v[2];
  out[0] = ((e * i - f * h) * x - (b * i - c * h) * y + (b * f - c * e) * z) / det;
  out[1] = (-(d * i - f * g) * x + (a * i - c * g) * y - (a * f - c * d) * z) / det;
  out[2] = ((d * h - e * g) * x - (a * h - b * g) * y + (a * e - b * d) * z) / det;
  return true;
}

/** Normalizes v in place; false (v untouched) if it has no usable length. */
export function normalizeSafe(v: V): boolean {
  const n = Math.hypot(v[0], v[1], v[2]);
  if (!(n > 1e-12) || !Number.isFinite(n)) return false;
  v[0] /= n;
  v[1] /= n;
  v[2] /= n;
  return true;
}

/**
 * v minus its component along the unit vector `axis`, normalized; false if v is (nearly) along the axis or
 * what is left is shorter than `minLength`.
 */
export function perpendicularSafe(v: V, axis: ArrayLike<number>, minLength = 0): boolean {
  const n0 = Math.hypot(v[0], v[1], v[2]);
  const k = v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2];
  v[0] -= k * axis[0];
  v[1] -= k * axis[1];
  v[2] -= k * axis[2];
  const n = Math.hypot(v[0], v[1], v[2]);
  if (!(n > 1e-6 * n0 && n > minLength) || !Number.isFinite(n)) return false;
  v[0] /= n;
  v[1] /= n;
  v[2] /= n;
  return true;
}

/** Some unit vector perpendicular to the unit vector `v` (the world axis least along it, made perpendicular). */
export function anyPerpendicular(out: V, v: ArrayLike<number>): V {
  const ax = Math.abs(v[0]),
    ay = Math.abs(v[1]),
    az = Math.abs(v[2]);
  out[0] = ax <= ay && ax <= az ? 1 : 0;
  out[1] = out[0] === 0 && ay <= az ? 1 : 0;
  out[2] = out[0] === 0 && out[1] === 0 ? 1 : 0;
  perpendicularSafe(out, v);
  return out;
}

const m3 = new Float64Array(9);
const cAxis = new Float64Array(3);
const cTarget = new Float64Array(3);

/**
 * The rotation that turns the orthonormal frame (a, h, a×h) onto (A, B, A×B), written to `out`.
 * a and A must be unit; h and B are made perpendicular to them here. False if a frame is degenerate.
 */
export function quatFromFrames(out: V, a: V, h: V, A: V, B: V): boolean {
  if (!perpendicularSafe(h, a) || !perpendicularSafe(B, A)) return false;
  vec3.cross(cAxis, a, h);
  vec3.cross(cTarget, A, B);
  // R = [A B A×B] · [a h a×h]ᵀ, column-major.
  for (let col = 0; col < 3; col++) {
    for (let row = 0; row < 3; row++) {
      m3[3 * col + row] = A[row] * a[col] + B[row] * h[col] + cTarget[row] * cAxis[col];
    }
  }
  quat.fromMat3(out, m3);
  quat.normalize(out, out);
  return true;
}

/** The smallest rotation that turns unit `from` onto unit `to`; for opposite vectors, a half turn about `fallback`. */
export function quatFromTo(out: V, from: ArrayLike<number>, to: ArrayLike<number>, fallback: V): V {
  const d = from[0] * to[0] + from[1] * to[1] + from[2] * to[2];
  if (d < -1 + 1e-12) {
    anyPerpendicular(fallback, from);
    quat.set(out, fallback[0], fallback[1], fallback[2], 0);
    return out;
  }
  // q = (from × to, 1 + from·to), normalized: the half-angle form, exact and stable away from -1.
  out[0] = from[1] * to[2] - from[2] * to[1];
  out[1] = from[2] * to[0] - from[0] * to[2];
  out[2] = from[0] * to[1] - from[1] * to[0];
  out[3] = 1 + d;
  quat.normalize(out, out);
  return out;
}
