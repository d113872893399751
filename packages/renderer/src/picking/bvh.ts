// A bounding volume hierarchy over a triangle soup, for ray casts on the CPU. Pure and allocation-free
// per query: nodes live in flat typed arrays, the traversal stack is preallocated.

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

const LEAF_SIZE = 4;
const EPSILON = 1e-12;

export class TriangleBvh {
  /** 6 floats per node: min xyz, max xyz. */
  private readonly bounds: Float32Array;
  /** Per node: for a leaf the first entry in `order`, else the right child (left child = node + 1). */
  private readonly offset: Int32Array;
  /** Per node: the triangle count of a leaf, 0 for an inner node. */
  private readonly count: Int32Array;
  /** Triangle indices, grouped so that each leaf owns a contiguous run. */
  private readonly order: Uint32Array;
  private readonly stack: Int32Array;
  private nodeCount = 0;

  /**
   * @param positions xyz per vertex (world space)
   * @param indices triangle list; null means vertices 0, 1, 2 form the first triangle
   */
  constructor(
    readonly positions: Float32Array,
    readonly indices: Uint32Array | null,
  ) {
    const triangles = Math.floor((indices ? indices.length : positions.length / 3) / 3);
    const maxNodes = Math.max(1, 2 * Math.ceil(triangles / LEAF_SIZE) + 1) * 2;
    this.bounds = new Float32Array(6 * maxNodes);
    this.offset = new Int32Array(maxNodes);
    this.count = new Int32Array(maxNodes);
    this.order = new Uint32Array(triangles);
    this.stack = new Int32Array(maxNodes + 2);
    for (let i = 0; i < triangles; i++) this.order[i] = i;
    const centroids = new Float32Array(3 * triangles);
    for (let t = 0; t < triangles; t++) {
      for (let k = 0; k < 3; k++) {
        const v = this.vertex(t, k);
        centroids[3 * t] += positions[3 * v] / 3;
        centroids[3 * t + 1] += positions[3 * v + 1] / 3;
        centroids[3 * t + 2] += positions[3 * v + 2] / 3;
      }
    }
    if (triangles) this.build(0, triangles, centroids);
  }

  get triangleCount(): number {
    return this.order.length;
  }

  /** Index of the k-th vertex (0..2) of triangle t. */
  vertex(t: number, k: number): number {
    return this.indices ? this.indices[3 * t + k] : 3 * t + k;
  }

  private build(start: number, end: number, centroids: Float32Array): number {
    const node = this.nodeCount++;
    const b = this.bounds;
    const o = 6 * node;
    b[o] = b[o + 1] = b[o + 2] = Infinity;
    b[o + 3] = b[o + 4] = b[o + 5] = -Infinity;
    let cmin0 = Infinity,
      cmin1 = Infinity,
      cmin2 = Infinity,
      cmax0 = -Infinity,
      cmax1 = -Infinity,
      cmax2 = -Infinity;
    for (let i = start; i < end; i++) {
      const t = this.order[i];
      for (let k = 0; k < 3; k++) {
        const v = 3 * this.vertex(t, k);
        for (let a = 0; a < 3; a++) {
          const x = this.positions[v + a];
          if (x < b[o + a]) b[o + a] = x;
          if (x > b[o + 3 + a]) b[o + 3 + a] = x;
        }
      }
      const cx = centroids[3 * t],
        cy = centroids[3 * t + 1],
        cz = centroids[3 * t + 2];
      if (cx < cmin0) cmin0 = cx;
      if (cx > cmax0) cmax0 = cx;
      if (cy < cmin1) cmin1 = cy;
      if (cy > cmax1) cmax1 = cy;
      if (cz < cmin2) cmin2 = cz;
      if (cz > cmax2) cmax2 = cz;
    }
    const n = end - start;
    if (n <= LEAF_SIZE) {
      this.offset[node] = start;
      this.count[node] = n;
      return node;
    }
    // Split at the middle of the centroid bounds along their longest axis; if that leaves one side
    // empty (coincident centroids), split the run in half instead.
    const ex = cmax0 - cmin0,
      ey = cmax1 - cmin1,
      ez = cmax2 - cmin2;
    const axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
    const middle = axis === 0 ? (cmin0 + cmax0) / 2 : axis === 1 ? (cmin1 + cmax1) / 2 : (cmin2 + cmax2) / 2;
    let i = start,
      j = end - 1;
    while (i <= j) {
      if (centroids[3 * this.order[i] + axis] < middle) i++;
      else {
        const tmp = this.order[i];
        this.order[i] = this.order[j];
        this.order[j--] = tmp;
      }
    }
    let split = i;
    if (split === start || split === end) split = (start + end) >> 1;
    this.count[node] = 0;
    this.build(start, split, centroids);
    this.offset[node] = this.build(split, end, centroids);
    return node;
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
    if (!this.nodeCount) return false;
    const ix = 1 / dx,
      iy = 1 / dy,
      iz = 1 / dz;
    const b = this.bounds,
      p = this.positions;
    const stack = this.stack;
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
      const count = this.count[node];
      if (count === 0) {
        if (top + 2 > stack.length) throw new Error('BVH deeper than its traversal stack');
        stack[top++] = this.offset[node];
        stack[top++] = node + 1;
        continue;
      }
      const first = this.offset[node];
      for (let i = first; i < first + count; i++) {
        const t = this.order[i];
        const a = 3 * this.vertex(t, 0),
          bb = 3 * this.vertex(t, 1),
          c = 3 * this.vertex(t, 2);
        // Möller–Trumbore.
        const e1x = p[bb] - p[a],
          e1y = p[bb + 1] - p[a + 1],
          e1z = p[bb + 2] - p[a + 2];
        const e2x = p[c] - p[a],
          e2y = p[c + 1] - p[a + 1],
          e2z = p[c + 2] - p[a + 2];
        const px = dy * e2z - dz * e2y,
          py = dz * e2x - dx * e2z,
          pz = dx * e2y - dy * e2x;
        const det = e1x * px + e1y * py + e1z * pz;
        // det > 0: the ray meets the counter-clockwise (front) side.
        if (Math.abs(det) < EPSILON || (facing === 'front' && det < 0) || (facing === 'back' && det > 0)) continue;
        const inv = 1 / det;
        const sx = ox - p[a],
          sy = oy - p[a + 1],
          sz = oz - p[a + 2];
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
        hit.triangle = t;
        hit.u = u;
        hit.v = v;
        found = true;
      }
    }
    return found;
  }
}
