// A bounding volume hierarchy over a triangle list, for ray and segment queries on the CPU: the renderer's
// picking (nearest hit, by facing) and the automatic weights' visibility test (does a segment cross the mesh).
// Nodes live in flat typed arrays and each leaf's triangle corners are copied next to each other, so a query
// allocates nothing and walks memory in order. Build once per vertex set: it copies the positions it needs.

/** Which triangles a ray may hit: any, those facing the ray (front), or those facing away (back). */
export type Facing = 'any' | 'front' | 'back';

/** The result of a ray cast; reuse one object across queries. */
export interface TriangleHit {
  /** Ray parameter: point = origin + t · direction. */
  t: number;
  triangle: number;
  /** Barycentric weights of the triangle's 2nd and 3rd vertex (the 1st is 1 − u − v). */
  u: number;
  v: number;
}

export function createHit(): TriangleHit {
  return { t: Infinity, triangle: -1, u: 0, v: 0 };
}

/** The result of a nearest-point query; reuse one object across queries. */
export interface SurfacePoint {
  /** Squared distance from the query point. */
  distanceSquared: number;
  triangle: number;
  /** Barycentric weights of the triangle's 2nd and 3rd vertex (the 1st is 1 − u − v). */
  u: number;
  v: number;
}

export function createSurfacePoint(): SurfacePoint {
  return { distanceSquared: Infinity, triangle: -1, u: 0, v: 0 };
}

const LEAF_SIZE = 4;
const EPSILON = 1e-12;

export class TriangleBvh {
  /** Per node: min xyz, max xyz. */
  private readonly bounds: Float64Array;
  /** Per node: index of the first child (the second is +1), or -1 for a leaf. */
  private readonly child: Int32Array;
  /** Per leaf: first triangle (in leaf order) and how many. */
  private readonly start: Int32Array;
  private readonly count: Int32Array;
  /** Per triangle in leaf order: its index in the input, its 3 vertex indices and its 9 corner coordinates. */
  private readonly order: Uint32Array;
  private readonly vertices: Uint32Array;
  private readonly corners: Float64Array;
  /** Traversal stack, reused by every query. */
  private readonly stack: Int32Array;

  /**
   * @param positions xyz per vertex
   * @param indices triangle list; null means vertices 0, 1, 2 form the first triangle
   */
  constructor(
    readonly positions: ArrayLike<number>,
    readonly indices: ArrayLike<number> | null,
  ) {
    const t = Math.floor((indices ? indices.length : Math.floor(positions.length / 3)) / 3);
    const corner = (f: number, k: number) => (indices ? indices[3 * f + k] : 3 * f + k);
    // Per triangle: its bounds (min xyz, max xyz) and centroid.
    const box = new Float64Array(6 * t);
    const centroid = new Float64Array(3 * t);
    for (let f = 0; f < t; f++) {
      const a = 3 * corner(f, 0),
        b = 3 * corner(f, 1),
        c = 3 * corner(f, 2);
      for (let axis = 0; axis < 3; axis++) {
        const x = positions[a + axis],
          y = positions[b + axis],
          z = positions[c + axis];
        box[6 * f + axis] = Math.min(x, y, z);
        box[6 * f + 3 + axis] = Math.max(x, y, z);
        centroid[3 * f + axis] = (x + y + z) / 3;
      }
    }
    const order = new Uint32Array(t);
    for (let f = 0; f < t; f++) order[f] = f;
    const maxNodes = Math.max(1, 2 * t);
    const bounds = new Float64Array(6 * maxNodes);
    const child = new Int32Array(maxNodes).fill(-1);
    const start = new Int32Array(maxNodes);
    const count = new Int32Array(maxNodes);
    let nodes = 1;
    count[0] = t;
    const work: number[] = [0];
    while (work.length) {
      const node = work.pop()!;
      const s = start[node],
        c = count[node];
      const o = 6 * node;
      bounds[o] = bounds[o + 1] = bounds[o + 2] = Infinity;
      bounds[o + 3] = bounds[o + 4] = bounds[o + 5] = -Infinity;
      let cMinX = Infinity,
        cMinY = Infinity,
        cMinZ = Infinity,
        cMaxX = -Infinity,
        cMaxY = -Infinity,
        cMaxZ = -Infinity;
      for (let i = s; i < s + c; i++) {
        const f = order[i],
          q = 6 * f;
        if (box[q] < bounds[o]) bounds[o] = box[q];
        if (box[q + 1] < bounds[o + 1]) bounds[o + 1] = box[q + 1];
        if (box[q + 2] < bounds[o + 2]) bounds[o + 2] = box[q + 2];
        if (box[q + 3] > bounds[o + 3]) bounds[o + 3] = box[q + 3];
        if (box[q + 4] > bounds[o + 4]) bounds[o + 4] = box[q + 4];
        if (box[q + 5] > bounds[o + 5]) bounds[o + 5] = box[q + 5];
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
      if (c <= LEAF_SIZE) continue;
      // Split at the middle of the centroids' longest axis; if that leaves one side empty (coincident
      // centroids), split the run in half instead.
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
      if (leftCount === 0 || leftCount === c) leftCount = c >> 1;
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
      for (let k = 0; k < 3; k++) {
        const v = corner(order[i], k);
        vertices[3 * i + k] = v;
        corners[9 * i + 3 * k] = positions[3 * v];
        corners[9 * i + 3 * k + 1] = positions[3 * v + 1];
        corners[9 * i + 3 * k + 2] = positions[3 * v + 2];
      }
    }
    this.bounds = t ? bounds.slice(0, 6 * nodes) : new Float64Array(0);
    this.child = child.slice(0, nodes);
    this.start = start.slice(0, nodes);
    this.count = count.slice(0, nodes);
    this.order = order;
    this.vertices = vertices;
    this.corners = corners;
    this.stack = new Int32Array(Math.max(64, 2 * nodes + 2));
  }

  get triangleCount(): number {
    return this.order.length;
  }

  /** Index of the k-th vertex (0..2) of triangle t (as numbered in the input). */
  vertex(t: number, k: number): number {
    return this.indices ? this.indices[3 * t + k] : 3 * t + k;
  }

  /**
   * Nearest triangle hit with t in (tMin, hit.t) and the given facing (triangles wind counter-clockwise
   * seen from the front). Returns whether it found one; `hit` is updated only then.
   */
  raycast(
    ox: number,
    oy: number,
    oz: number,
    dx: number,
    dy: number,
    dz: number,
    tMin: number,
    facing: Facing,
    hit: TriangleHit,
  ): boolean {
    if (this.order.length === 0) return false;
    const ix = 1 / dx,
      iy = 1 / dy,
      iz = 1 / dz;
    const { bounds: b, child, start, count, corners: p, stack } = this;
    let top = 0;
    stack[top++] = 0;
    let found = false;
    while (top > 0) {
      const node = stack[--top];
      const o = 6 * node;
      // Slab test against the node box, clipped to the current best t.
      let t0 = (b[o] - ox) * ix,
        t1 = (b[o + 3] - ox) * ix;
      let near = Math.min(t0, t1),
        far = Math.max(t0, t1);
      t0 = (b[o + 1] - oy) * iy;
      t1 = (b[o + 4] - oy) * iy;
      near = Math.max(near, Math.min(t0, t1));
      far = Math.min(far, Math.max(t0, t1));
      t0 = (b[o + 2] - oz) * iz;
      t1 = (b[o + 5] - oz) * iz;
      near = Math.max(near, Math.min(t0, t1));
      far = Math.min(far, Math.max(t0, t1));
      // NaN (a zero direction component on a box face) must not cull the node: compare negatively.
      if (near > far || far < tMin || near > hit.t) continue;
      const first = child[node];
      if (first >= 0) {
        stack[top++] = first + 1;
        stack[top++] = first;
        continue;
      }
      for (let i = start[node], end = start[node] + count[node]; i < end; i++) {
        const c = 9 * i;
        // Möller–Trumbore.
        const e1x = p[c + 3] - p[c],
          e1y = p[c + 4] - p[c + 1],
          e1z = p[c + 5] - p[c + 2];
        const e2x = p[c + 6] - p[c],
          e2y = p[c + 7] - p[c + 1],
          e2z = p[c + 8] - p[c + 2];
        const px = dy * e2z - dz * e2y,
          py = dz * e2x - dx * e2z,
          pz = dx * e2y - dy * e2x;
        const det = e1x * px + e1y * py + e1z * pz;
        // det > 0: the ray meets the counter-clockwise (front) side.
        if (Math.abs(det) < EPSILON || (facing === 'front' && det < 0) || (facing === 'back' && det > 0)) continue;
        const inv = 1 / det;
        const sx = ox - p[c],
          sy = oy - p[c + 1],
          sz = oz - p[c + 2];
        const u = (sx * px + sy * py + sz * pz) * inv;
        if (u < 0 || u > 1) continue;
        const qx = sy * e1z - sz * e1y,
          qy = sz * e1x - sx * e1z,
          qz = sx * e1y - sy * e1x;
        const v = (dx * qx + dy * qy + dz * qz) * inv;
        if (v < 0 || u + v > 1) continue;
        const tt = (e2x * qx + e2y * qy + e2z * qz) * inv;
        if (tt <= tMin || tt >= hit.t) continue;
        hit.t = tt;
        hit.triangle = this.order[i];
        hit.u = u;
        hit.v = v;
        found = true;
      }
    }
    return found;
  }

  /**
   * True when the open segment from a to a + d crosses a triangle, from either side. Triangles with corner
   * `ignoreVertex` are skipped: the segment starts on them. The segment's two ends are pulled in by a
   * relative 1e-5 so that touching at an end does not count.
   */
  segmentCrosses(
    ax: number,
    ay: number,
    az: number,
    dx: number,
    dy: number,
    dz: number,
    ignoreVertex: number,
  ): boolean {
    if (this.order.length === 0) return false;
    const tMin = 1e-5,
      tMax = 1 - 1e-5;
    const ix = 1 / dx,
      iy = 1 / dy,
      iz = 1 / dz;
    const { bounds, child, start, count, corners, vertices, stack } = this;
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

  /**
   * The point of the triangles nearest to (x, y, z), closer than √`point.distanceSquared` (pass Infinity for
   * no limit). Returns whether it found one; `point` is updated only then. Nodes are visited nearest box
   * first and skipped once their box is farther than the best point so far.
   */
  closestPoint(x: number, y: number, z: number, point: SurfacePoint): boolean {
    if (this.order.length === 0) return false;
    const { bounds: b, child, start, count, corners: p, stack } = this;
    const boxDistance = (node: number): number => {
      const o = 6 * node;
      const dx = Math.max(b[o] - x, 0, x - b[o + 3]),
        dy = Math.max(b[o + 1] - y, 0, y - b[o + 4]),
        dz = Math.max(b[o + 2] - z, 0, z - b[o + 5]);
      return dx * dx + dy * dy + dz * dz;
    };
    let top = 0;
    stack[top++] = 0;
    let found = false;
    while (top > 0) {
      const node = stack[--top];
      if (!(boxDistance(node) < point.distanceSquared)) continue;
      const first = child[node];
      if (first >= 0) {
        // The nearer child last, so that it is searched first and prunes the other.
        const near = boxDistance(first) <= boxDistance(first + 1) ? first : first + 1;
        stack[top++] = near === first ? first + 1 : first;
        stack[top++] = near;
        continue;
      }
      for (let i = start[node], end = start[node] + count[node]; i < end; i++) {
        closestOnTriangle(p, 9 * i, x, y, z, scratch);
        const dx = scratch[0] - x,
          dy = scratch[1] - y,
          dz = scratch[2] - z;
        const d = dx * dx + dy * dy + dz * dz;
        if (!(d < point.distanceSquared)) continue;
        point.distanceSquared = d;
        point.triangle = this.order[i];
        point.u = scratch[3];
        point.v = scratch[4];
        found = true;
      }
    }
    return found;
  }
}

/** Closest point x, y, z and barycentric u, v (of the 2nd and 3rd corner) of one query. */
const scratch = new Float64Array(5);

/**
 * The point of triangle `c[o..o+9]` nearest to p, by the Voronoi regions of its corners and edges (Ericson,
 * Real-Time Collision Detection, 5.1.5), into out = [x, y, z, u, v].
 */
function closestOnTriangle(c: Float64Array, o: number, px: number, py: number, pz: number, out: Float64Array): void {
  const ax = c[o],
    ay = c[o + 1],
    az = c[o + 2];
  const abx = c[o + 3] - ax,
    aby = c[o + 4] - ay,
    abz = c[o + 5] - az;
  const acx = c[o + 6] - ax,
    acy = c[o + 7] - ay,
    acz = c[o + 8] - az;
  const apx = px - ax,
    apy = py - ay,
    apz = pz - az;
  const set = (u: number, v: number) => {
    out[0] = ax + u * abx + v * acx;
    out[1] = ay + u * aby + v * acy;
    out[2] = az + u * abz + v * acz;
    out[3] = u;
    out[4] = v;
  };
  const d1 = abx * apx + aby * apy + abz * apz,
    d2 = acx * apx + acy * apy + acz * apz;
  if (d1 <= 0 && d2 <= 0) return set(0, 0);
  const bpx = px - c[o + 3],
    bpy = py - c[o + 4],
    bpz = pz - c[o + 5];
  const d3 = abx * bpx + aby * bpy + abz * bpz,
    d4 = acx * bpx + acy * bpy + acz * bpz;
  if (d3 >= 0 && d4 <= d3) return set(1, 0);
  const vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return set(d1 / (d1 - d3 || 1), 0);
  const cpx = px - c[o + 6],
    cpy = py - c[o + 7],
    cpz = pz - c[o + 8];
  const d5 = abx * cpx + aby * cpy + abz * cpz,
    d6 = acx * cpx + acy * cpy + acz * cpz;
  if (d6 >= 0 && d5 <= d6) return set(0, 1);
  const vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return set(0, d2 / (d2 - d6 || 1));
  const va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const w = (d4 - d3) / (d4 - d3 + (d5 - d6) || 1);
    return set(1 - w, w);
  }
  const sum = va + vb + vc;
  // A degenerate (zero-area) triangle that reached here: its first corner stands for it.
  if (!(sum > 0)) return set(0, 0);
  return set(vb / sum, vc / sum);
}
