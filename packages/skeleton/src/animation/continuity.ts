// Rotation keys written one by one from sampled poses can jump between q and −q (the same rotation): linear
// interpolation between such neighbours turns the long way round. Baking, retargeting and the clip library pass
// their keys through this once.

/** Each key (4 floats) on the hemisphere of the one before, in place; returns `q`. */
export function continuousRotations(q: Float32Array): Float32Array {
  for (let o = 4; o < q.length; o += 4) {
    if (q[o] * q[o - 4] + q[o + 1] * q[o - 3] + q[o + 2] * q[o - 2] + q[o + 3] * q[o - 1] < 0)
      for (let k = 0; k < 4; k++) q[o + k] = -q[o + k];
  }
  return q;
}
