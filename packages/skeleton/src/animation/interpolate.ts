// Interpolation between two keys, exactly as glTF 2.0 (Appendix C) defines it. Pure functions over
// typed arrays: they read key values at float offsets and write `out` from `o` on, allocating nothing.

/** STEP, and the clamped ends of every mode: the key value at `from`. */
export function copyValue(values: Float32Array, from: number, components: number, out: Float32Array, o: number): void {
  for (let i = 0; i < components; i++) out[o + i] = values[from + i];
}

/** LINEAR for vectors and weights: (1 − u)·a + u·b. */
export function lerpValues(
  values: Float32Array,
  a: number,
  b: number,
  components: number,
  u: number,
  out: Float32Array,
  o: number,
): void {
  for (let i = 0; i < components; i++) out[o + i] = values[a + i] + (values[b + i] - values[a + i]) * u;
}

/**
 * LINEAR for rotations: spherical interpolation along the shorter arc (b is negated when a·b < 0),
 * glTF's slerp. Written out rather than calling gl-matrix's quat.slerp (the same formula) so that
 * the keys are read in place, without copying them into 4-element arrays first.
 */
export function slerpValues(values: Float32Array, a: number, b: number, u: number, out: Float32Array, o: number): void {
  slerpBetween(values, a, values, b, u, out, o);
}

/** Shortest-arc slerp from the quaternion at x[a..a+3] to the one at y[b..b+3], into out[o..o+3]. */
export function slerpBetween(
  x: Float32Array,
  a: number,
  y: Float32Array,
  b: number,
  u: number,
  out: Float32Array,
  o: number,
): void {
  const ax = x[a],
    ay = x[a + 1],
    az = x[a + 2],
    aw = x[a + 3];
  let bx = y[b],
    by = y[b + 1],
    bz = y[b + 2],
    bw = y[b + 3];
  let cos = ax * bx + ay * by + az * bz + aw * bw;
  if (cos < 0) {
    cos = -cos;
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  let sa = 1 - u;
  let sb = u;
  // Nearly equal keys: the sine weights tend to the linear ones (and 0/0 must be avoided).
  if (cos < 1 - 1e-6) {
    const angle = Math.acos(cos);
    const sin = Math.sqrt(1 - cos * cos);
    sa = Math.sin(sa * angle) / sin;
    sb = Math.sin(sb * angle) / sin;
  }
  out[o] = sa * ax + sb * bx;
  out[o + 1] = sa * ay + sb * by;
  out[o + 2] = sa * az + sb * bz;
  out[o + 3] = sa * aw + sb * bw;
}

/**
 * CUBICSPLINE between keys k and k + 1 of a glTF cubic sampler (per key: in-tangent, value,
 * out-tangent, `components` floats each). Tangents are per second, hence scaled by the key
 * interval `dt`:  p(u) = h00·v_k + h10·dt·b_k + h01·v_{k+1} + h11·dt·a_{k+1}.
 */
export function hermiteValues(
  values: Float32Array,
  k: number,
  components: number,
  u: number,
  dt: number,
  out: Float32Array,
  o: number,
): void {
  const u2 = u * u;
  const u3 = u2 * u;
  const h00 = 2 * u3 - 3 * u2 + 1;
  const h10 = (u3 - 2 * u2 + u) * dt;
  const h01 = -2 * u3 + 3 * u2;
  const h11 = (u3 - u2) * dt;
  const key = 3 * components;
  const v0 = k * key + components; // value of key k
  const b0 = v0 + components; // its out-tangent
  const a1 = (k + 1) * key; // in-tangent of key k + 1
  const v1 = a1 + components; // value of key k + 1
  for (let i = 0; i < components; i++) {
    out[o + i] = h00 * values[v0 + i] + h10 * values[b0 + i] + h01 * values[v1 + i] + h11 * values[a1 + i];
  }
}

/** Scales the quaternion at out[o..o+3] to unit length (glTF: cubic rotations are normalized after). */
export function normalizeQuatAt(out: Float32Array, o: number): void {
  const x = out[o],
    y = out[o + 1],
    z = out[o + 2],
    w = out[o + 3];
  const length = Math.sqrt(x * x + y * y + z * z + w * w);
  if (length === 0) return;
  for (let i = 0; i < 4; i++) out[o + i] /= length;
}
