// The solid a mesh encloses, as voxels (Dionne & de Lasa 2013, §3): the voxels its triangles cross, and every
// voxel the outside cannot reach without crossing one. Filling by a flood from the grid's border, not by ray
// parity, is what makes it robust: an open shell (a jacket, a hair cap), intersecting parts (a belt through the
// waist, eyes sunk in the head) and non-manifold or self-overlapping triangles all still give one solid, since
// only the outside is asked to be connected.

export interface VoxelSolid {
  /** Voxels along x, y, z; voxel (i, j, k) is at index i + nx·(j + ny·k). */
  readonly nx: number;
  readonly ny: number;
  readonly nz: number;
  /** The corner of voxel (0, 0, 0) and the edge of a voxel, in mesh units. */
  readonly origin: readonly [number, number, number];
  readonly size: number;
  /** 1 for a voxel of the solid (crossed by the surface, or inside it), else 0. */
  readonly solid: Uint8Array;
  /** 1 for a voxel a triangle crosses. */
  readonly surface: Uint8Array;
}

/**
 * Voxelizes the solid of `triangles` (vertex indices into `positions`, xyz) on a grid of `resolution` voxels
 * along the longest side of the box of `positions` and `extraPoints` (the bones, so a bone outside the mesh is
 * still on the grid), with a border of two empty voxels. Each triangle is sampled at under half a voxel, so
 * every voxel it crosses is marked.
 */
export function voxelizeSolid(
  positions: ArrayLike<number>,
  vertexCount: number,
  triangles: ArrayLike<number>,
  resolution: number,
  extraPoints: ArrayLike<number> = [],
): VoxelSolid {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  const grow = (p: ArrayLike<number>, count: number) => {
    for (let v = 0; v < count; v++)
      for (let a = 0; a < 3; a++) {
        const x = p[3 * v + a];
        if (x < lo[a]) lo[a] = x;
        if (x > hi[a]) hi[a] = x;
      }
  };
  grow(positions, vertexCount);
  grow(extraPoints, extraPoints.length / 3);
  const extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
  const size = extent / Math.max(4, Math.floor(resolution));
  const origin: [number, number, number] = [lo[0] - 2 * size, lo[1] - 2 * size, lo[2] - 2 * size];
  const nx = Math.ceil((hi[0] - lo[0]) / size) + 5;
  const ny = Math.ceil((hi[1] - lo[1]) / size) + 5;
  const nz = Math.ceil((hi[2] - lo[2]) / size) + 5;
  const surface = new Uint8Array(nx * ny * nz);
  const mark = (x: number, y: number, z: number) => {
    const i = Math.floor((x - origin[0]) / size);
    const j = Math.floor((y - origin[1]) / size);
    const k = Math.floor((z - origin[2]) / size);
    surface[i + nx * (j + ny * k)] = 1;
  };
  const P = positions;
  for (let v = 0; v < vertexCount; v++) mark(P[3 * v], P[3 * v + 1], P[3 * v + 2]);
  for (let t = 0; t + 2 < triangles.length; t += 3) {
    const a = 3 * triangles[t],
      b = 3 * triangles[t + 1],
      c = 3 * triangles[t + 2];
    const longest = Math.max(
      Math.hypot(P[a] - P[b], P[a + 1] - P[b + 1], P[a + 2] - P[b + 2]),
      Math.hypot(P[b] - P[c], P[b + 1] - P[c + 1], P[b + 2] - P[c + 2]),
      Math.hypot(P[c] - P[a], P[c + 1] - P[a + 1], P[c + 2] - P[a + 2]),
    );
    const steps = Math.ceil(longest / (0.45 * size));
    if (steps <= 1) continue; // its corners are marked already
    for (let u = 0; u <= steps; u++)
      for (let w = 0; u + w <= steps; w++) {
        const s = u / steps,
          r = w / steps,
          q = 1 - s - r;
        mark(
          q * P[a] + s * P[b] + r * P[c],
          q * P[a + 1] + s * P[b + 1] + r * P[c + 1],
          q * P[a + 2] + s * P[b + 2] + r * P[c + 2],
        );
      }
  }
  return { nx, ny, nz, origin, size, solid: fillInside(surface, nx, ny, nz), surface };
}

/**
 * Everything but the outside: a flood from the grid's border through non-surface voxels, 6-connected so that
 * it cannot slip between two surface voxels that touch only at an edge.
 */
function fillInside(surface: Uint8Array, nx: number, ny: number, nz: number): Uint8Array {
  const outside = new Uint8Array(surface.length);
  const queue = new Int32Array(surface.length);
  let tail = 0;
  const push = (v: number) => {
    if (!outside[v] && !surface[v]) {
      outside[v] = 1;
      queue[tail++] = v;
    }
  };
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++)
        if (i === 0 || j === 0 || k === 0 || i === nx - 1 || j === ny - 1 || k === nz - 1) push(i + nx * (j + ny * k));
  const sy = nx,
    sz = nx * ny;
  for (let head = 0; head < tail; head++) {
    const v = queue[head];
    const i = v % nx,
      j = Math.floor(v / nx) % ny,
      k = Math.floor(v / sz);
    if (i > 0) push(v - 1);
    if (i < nx - 1) push(v + 1);
    if (j > 0) push(v - sy);
    if (j < ny - 1) push(v + sy);
    if (k > 0) push(v - sz);
    if (k < nz - 1) push(v + sz);
  }
  const solid = new Uint8Array(surface.length);
  for (let v = 0; v < solid.length; v++) solid[v] = outside[v] ? 0 : 1;
  return solid;
}

/** The voxel index of a point (clamped onto the grid). */
export function voxelOf(grid: VoxelSolid, x: number, y: number, z: number): number {
  const clamp = (t: number, n: number) => Math.min(n - 1, Math.max(0, Math.floor(t)));
  const i = clamp((x - grid.origin[0]) / grid.size, grid.nx);
  const j = clamp((y - grid.origin[1]) / grid.size, grid.ny);
  const k = clamp((z - grid.origin[2]) / grid.size, grid.nz);
  return i + grid.nx * (j + grid.ny * k);
}
