// A reference rasterizer for silhouettes: CPU-posed triangles projected with the renderer's camera and
// filled at pixel centres, in the same pixel grid as gl.readPixels (origin bottom-left).

/** Sets mask[x + y·width] = 1 for every pixel centre inside a projected triangle. */
export function rasterizeSilhouette(
  positions: Float32Array,
  indices: Uint32Array | null,
  viewProjection: ArrayLike<number>,
  width: number,
  height: number,
  mask: Uint8Array,
): void {
  const m = viewProjection;
  const count = positions.length / 3;
  const sx = new Float64Array(count),
    sy = new Float64Array(count);
  const front = new Uint8Array(count);
  for (let v = 0; v < count; v++) {
    const x = positions[3 * v],
      y = positions[3 * v + 1],
      z = positions[3 * v + 2];
    const w = m[3] * x + m[7] * y + m[11] * z + m[15];
    front[v] = w > 0 ? 1 : 0;
    sx[v] = ((m[0] * x + m[4] * y + m[8] * z + m[12]) / w + 1) * 0.5 * width;
    sy[v] = ((m[1] * x + m[5] * y + m[9] * z + m[13]) / w + 1) * 0.5 * height;
  }
  const triangles = (indices ? indices.length : count) / 3;
  for (let t = 0; t < triangles; t++) {
    const a = indices ? indices[3 * t] : 3 * t,
      b = indices ? indices[3 * t + 1] : 3 * t + 1,
      c = indices ? indices[3 * t + 2] : 3 * t + 2;
    if (!front[a] || !front[b] || !front[c]) continue;
    const area = (sx[b] - sx[a]) * (sy[c] - sy[a]) - (sy[b] - sy[a]) * (sx[c] - sx[a]);
    if (area === 0) continue;
    const x0 = Math.max(0, Math.floor(Math.min(sx[a], sx[b], sx[c]))),
      x1 = Math.min(width - 1, Math.ceil(Math.max(sx[a], sx[b], sx[c])));
    const y0 = Math.max(0, Math.floor(Math.min(sy[a], sy[b], sy[c]))),
      y1 = Math.min(height - 1, Math.ceil(Math.max(sy[a], sy[b], sy[c])));
    const sign = area > 0 ? 1 : -1;
    for (let py = y0; py <= y1; py++) {
      const cy = py + 0.5;
      for (let px = x0; px <= x1; px++) {
        const cx = px + 0.5;
        const e0 = sign * ((sx[b] - sx[a]) * (cy - sy[a]) - (sy[b] - sy[a]) * (cx - sx[a]));
        const e1 = sign * ((sx[c] - sx[b]) * (cy - sy[b]) - (sy[c] - sy[b]) * (cx - sx[b]));
        const e2 = sign * ((sx[a] - sx[c]) * (cy - sy[c]) - (sy[a] - sy[c]) * (cx - sx[c]));
        if (e0 >= 0 && e1 >= 0 && e2 >= 0) mask[px + py * width] = 1;
      }
    }
  }
}

/** Intersection over union of two 0/1 masks. */
export function iou(a: Uint8Array, b: Uint8Array): { iou: number; a: number; b: number } {
  let both = 0,
    either = 0,
    na = 0,
    nb = 0;
  for (let i = 0; i < a.length; i++) {
    if (a[i]) na++;
    if (b[i]) nb++;
    if (a[i] && b[i]) both++;
    if (a[i] || b[i]) either++;
  }
  return { iou: either ? both / either : 1, a: na, b: nb };
}
