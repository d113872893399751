// A bounding volume hierarchy over triangles, answering "does this segment cross the mesh?" (two-sided).

const LEAF_SIZE = 4;

export interface TriangleBvh {
  /** Per node: min xyz, max xyz. */
  readonly bounds: Float64Array;
  /** Per node: index of the first child (the second is +1), or -1 for a leaf. */
  readonly child: Int32Array;
  /** Per leaf: first triangle (in `order`) and how many. */
  readonly start: Int32Array;
  readonly count: Int32Array;
  /** Corner coordinates of each triangle, in leaf order (9 per triangle). */
  readonly corners: Float64Array;
  /** Corner vertex indices of each triangle, in leaf order (3 per triangle). */
  readonly vertices: Uint32Array;
  /** Traversal stack, reused by every query. */
  readonly stack: Int32Array;
}

/** Builds the hierarchy by splitting at the middle of the centroids' longest axis (median when that fails). */
export function buildTriangleBvh(positions: Float64Array, triangles: Uint32Array): TriangleBvh {
  const t = triangles.length / 3;
  // Per triangle: its bounds (min xyz, max xyz) and centroid.
  const box = new Float64Array(6 * t);
  const centroid = new Float64Array(3 * t);
  for (let f = 0; f < t; f++) {
    const a = 3 * triangles[3 * f],
      b = 3 * triangles[3 * f + 1],
      c = 3 * triangles[3 * f + 2];
    for (let axis = 0; axis < 3; axis++) {
      const x = positions[a + axis],
        y = positions[b + axis],
        z = positions[c + axis];
      box[6 * f + axis] = Math.min(x, y, z);
      box[6 * f + 3 + axis] = Math.max(x, y, z);
      centroid[3 * f + axis] = (x + y + z) / 3;
    }
  }
  const order = new Int32Array(t);
  for (let f = 0; f < t; f++) order[f] = f;
  const maxNodes = Math.max(1, 2 * t);
  const bounds = new Float64Array(6 * maxNodes);
  const child = new Int32Array(maxNodes).fill(-1);
  const start = new Int32Array(maxNodes);
  const count = new Int32Array(maxNodes);
  let nodes = 1;
  start[0] = 0;
  count[0] = t;
  const work: number[] = [0];
  while (work.length) {
    const node = work.pop()!;
    const s = start[node],
      c = count[node];
    // Node bounds over its triangles' corners; split plane from its centroids.
    let minX = Infinity,
      minY = Infinity,
      minZ = Infinity,
      maxX = -Infinity,
      maxY = -Infinity,
      maxZ = -Infinity;
    let cMinX = Infinity,
      cMinY = Infinity,
      cMinZ = Infinity,
      cMaxX = -Infinity,
      cMaxY = -Infinity,
      cMaxZ = -Infinity;
    for (let i = s; i < s + c; i++) {
      const f = order[i],
        o = 6 * f;
      if (box[o] < minX) minX = box[o];
      if (box[o + 1] < minY) minY = box[o + 1];
      if (box[o + 2] < minZ) minZ = box[o + 2];
      if (box[o + 3] > maxX) maxX = box[o + 3];
      if (box[o + 4] > maxY) maxY = box[o + 4];
      if (box[o + 5] > maxZ) maxZ = box[o + 5];
      const x = centroid[3 * f],
        y = centroid[3 * f + 1],
        z = centroid[3 * f + 2];
      if (x < cMinX) cMinX = x;
      if (x > cMaxX) cMaxX = x;
      if (y < cMinY) cMinY = y;
      if (y > cMaxY) cMaxY = y;
      if (z < cMinZ) cMinZ = z;
      if (z > cMaxZ) cMaxZ = z;
    }
    const b = 6 * node;
    bounds[b] = minX;
    bounds[b + 1] = minY;
    bounds[b + 2] = minZ;
    bounds[b + 3] = maxX;
    bounds[b + 4] = maxY;
    bounds[b + 5] = maxZ;
    if (c <= LEAF_SIZE) continue;
    const ex = cMaxX - cMinX,
      ey = cMaxY - cMinY,
      ez = cMaxZ - cMinZ;
    const axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
    const mid = axis === 0 ? (cMinX + cMaxX) / 2 : axis === 1 ? (cMinY + cMaxY) / 2 : (cMinZ + cMaxZ) / 2;
    let i = s,
      j = s + c - 1;
    while (i <= j) {
      if (centroid[3 * order[i] + axis] < mid) i++;
      else {
        const tmp = order[i];
        order[i] = order[j];
        order[j--] = tmp;
      }
    }
    let leftCount = i - s;
    if (leftCount === 0 || leftCount === c) leftCount = c >> 1; // all centroids coincide: any split will do
    const left = nodes;
    nodes += 2;
    child[node] = left;
    start[left] = s;
    count[left] = leftCount;
    start[left + 1] = s + leftCount;
    count[left + 1] = c - leftCount;
    work.push(left, left + 1);
  }
  const corners = new Float64Array(9 * t);
  const vertices = new Uint32Array(3 * t);
  for (let i = 0; i < t; i++) {
    const f = order[i];
    for (let k = 0; k < 3; k++) {
      const v = triangles[3 * f + k];
      vertices[3 * i + k] = v;
      corners[9 * i + 3 * k] = positions[3 * v];
      corners[9 * i + 3 * k + 1] = positions[3 * v + 1];
      corners[9 * i + 3 * k + 2] = positions[3 * v + 2];
    }
  }
  return {
    bounds: bounds.slice(0, 6 * nodes),
    child: child.slice(0, nodes),
    start: start.slice(0, nodes),
    count: count.slice(0, nodes),
    corners,
    vertices,
    stack: new Int32Array(Math.max(64, 2 * nodes)),
  };
}

/**
 * True when the open segment from a to b = a + d crosses a triangle, from either side. Triangles with
 * corner `ignoreVertex` are skipped: the segment starts on them. The segment's two ends are pulled in
 * by a relative 1e-5 so that touching at an end does not count.
 */
export function segmentCrossesMesh(
  bvh: TriangleBvh,
  ax: number,
  ay: number,
  az: number,
  dx: number,
  dy: number,
  dz: number,
  ignoreVertex: number,
): boolean {
  if (bvh.count.length === 0 || bvh.corners.length === 0) return false;
  const tMin = 1e-5,
    tMax = 1 - 1e-5;
  const ix = 1 / dx,
    iy = 1 / dy,
    iz = 1 / dz;
  const { bounds, child, start, count, corners, vertices, stack } = bvh;
  let top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const node = stack[--top];
    const b = 6 * node;
    // Slab test of the segment's parameter range against the box.
    let t0 = tMin,
      t1 = tMax;
    let lo = (bounds[b] - ax) * ix,
      hi = (bounds[b + 3] - ax) * ix;
    if (lo > hi) {
      const s = lo;
      lo = hi;
      hi = s;
    }
    if (lo > t0) t0 = lo;
    if (hi < t1) t1 = hi;
    lo = (bounds[b + 1] - ay) * iy;
    hi = (bounds[b + 4] - ay) * iy;
    if (lo > hi) {
      const s = lo;
      lo = hi;
      hi = s;
    }
    if (lo > t0) t0 = lo;
    if (hi < t1) t1 = hi;
    lo = (bounds[b + 2] - az) * iz;
    hi = (bounds[b + 5] - az) * iz;
    if (lo > hi) {
      const s = lo;
      lo = hi;
      hi = s;
    }
    if (lo > t0) t0 = lo;
    if (hi < t1) t1 = hi;
    if (!(t0 <= t1)) continue; // NaN (axis-parallel through a face plane) counts as a possible hit below
    const first = child[node];
    if (first >= 0) {
      stack[top++] = first;
      stack[top++] = first + 1;
      continue;
    }
    for (let i = start[node], end = start[node] + count[node]; i < end; i++) {
      if (
        vertices[3 * i] === ignoreVertex ||
        vertices[3 * i + 1] === ignoreVertex ||
        vertices[3 * i + 2] === ignoreVertex
      )
        continue;
      // Möller–Trumbore, two-sided.
      const c = 9 * i;
      const e1x = corners[c + 3] - corners[c],
        e1y = corners[c + 4] - corners[c + 1],
        e1z = corners[c + 5] - corners[c + 2];
      const e2x = corners[c + 6] - corners[c],
        e2y = corners[c + 7] - corners[c + 1],
        e2z = corners[c + 8] - corners[c + 2];
      const px = dy * e2z - dz * e2y,
        py = dz * e2x - dx * e2z,
        pz = dx * e2y - dy * e2x;
      const det = e1x * px + e1y * py + e1z * pz;
      if (det === 0) continue;
      const inv = 1 / det;
      const sx = ax - corners[c],
        sy = ay - corners[c + 1],
        sz = az - corners[c + 2];
      const u = (sx * px + sy * py + sz * pz) * inv;
      if (u < 0 || u > 1) continue;
      const qx = sy * e1z - sz * e1y,
        qy = sz * e1x - sx * e1z,
        qz = sx * e1y - sy * e1x;
      const v = (dx * qx + dy * qy + dz * qz) * inv;
      if (v < 0 || u + v > 1) continue;
      const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
      if (t > tMin && t < tMax) return true;
    }
  }
  return false;
}
