// The solid a character's skin encloses, on a regular grid: each primitive is filled by ray parity along
// the three axes (a cell is inside when at least two of the three scanlines through its centre say so, which
// forgives a small hole or an open seam), and the primitives are united (eyes, clothes, hair are parts of the
// body). Then the distance of every inside cell to the outside, in cells, for the medial paths and the
// narrowings the fit looks for.

export interface FitSurface {
  /** xyz per vertex. */
  readonly positions: ArrayLike<number>;
  /** Triangle list; null for non-indexed. */
  readonly indices: ArrayLike<number> | null;
}

export interface Voxels {
  readonly nx: number;
  readonly ny: number;
  readonly nz: number;
  /** Corner of cell (0, 0, 0). */
  readonly min: readonly [number, number, number];
  readonly cell: number;
  /** 1 inside, 0 outside; index i + nx (j + ny k). */
  readonly solid: Uint8Array;
}

export function voxelIndex(v: Voxels, i: number, j: number, k: number): number {
  return i + v.nx * (j + v.ny * k);
}

/** The cell holding a point, or -1 outside the grid. */
export function cellAt(v: Voxels, x: number, y: number, z: number): number {
  const i = Math.floor((x - v.min[0]) / v.cell),
    j = Math.floor((y - v.min[1]) / v.cell),
    k = Math.floor((z - v.min[2]) / v.cell);
  if (i < 0 || j < 0 || k < 0 || i >= v.nx || j >= v.ny || k >= v.nz) return -1;
  return voxelIndex(v, i, j, k);
}

/** Centre of cell `c`. */
export function cellCentre(v: Voxels, c: number, out: [number, number, number] = [0, 0, 0]) {
  const i = c % v.nx,
    j = Math.floor(c / v.nx) % v.ny,
    k = Math.floor(c / (v.nx * v.ny));
  out[0] = v.min[0] + (i + 0.5) * v.cell;
  out[1] = v.min[1] + (j + 0.5) * v.cell;
  out[2] = v.min[2] + (k + 0.5) * v.cell;
  return out;
}

/**
 * Voxelizes the surfaces on a grid of cubic cells of edge `cell` over the box `min`..`max` (at least one cell of
 * margin on every side, the grid centred on the box). Positions are read through `map` (e.g. into the fit's canonical frame).
 */
export function voxelize(
  surfaces: readonly FitSurface[],
  min: readonly [number, number, number],
  max: readonly [number, number, number],
  cell: number,
  map: (x: number, y: number, z: number, out: number[]) => void = (x, y, z, out) => {
    out[0] = x;
    out[1] = y;
    out[2] = z;
  },
): Voxels {
  const n = [0, 1, 2].map((a) => Math.max(1, Math.ceil((max[a] - min[a]) / cell) + 2));
  // The grid is centred on the box, so a body symmetric about its box's middle is cut into mirror-image cells
  // (off-centre, its two arms would be cut differently, and the mirror would seem worse than it is).
  const lo = [0, 1, 2].map((a) => (min[a] + max[a]) / 2 - (n[a] * cell) / 2) as [number, number, number];
  const [nx, ny, nz] = n;
  const grid: Voxels = { nx, ny, nz, min: lo, cell, solid: new Uint8Array(nx * ny * nz) };
  const p = [0, 0, 0];
  for (const surface of surfaces) {
    const count = Math.floor(surface.positions.length / 3);
    // Grid coordinates of every vertex (cell units from lo).
    const g = new Float64Array(3 * count);
    for (let v = 0; v < count; v++) {
      map(surface.positions[3 * v], surface.positions[3 * v + 1], surface.positions[3 * v + 2], p);
      for (let a = 0; a < 3; a++) g[3 * v + a] = (p[a] - lo[a]) / cell;
    }
    for (const part of closedParts(surface, count)) fillPart(grid, g, part);
  }
  return grid;
}

/** A part's triangles as corner vertex indices (3 per triangle). */
type Part = Uint32Array;

/**
 * The surface's connected parts, each filled on its own so that overlapping parts (a capsule through a
 * capsule, an eye in a head) add up instead of cancelling by parity. Vertices at the same position are one
 * (UV and normal seams split them; they would cut a closed body into open pieces).
 */
function closedParts(surface: FitSurface, count: number): Part[] {
  const idx = surface.indices;
  const triangles = Math.floor((idx ? idx.length : count) / 3);
  const corner = (k: number) => (idx ? idx[k] : k);
  // Weld: sort the vertices by position, and each takes the first of its run of equal positions.
  const pos = surface.positions;
  const order = Array.from({ length: count }, (_, v) => v);
  order.sort((a, b) => pos[3 * a] - pos[3 * b] || pos[3 * a + 1] - pos[3 * b + 1] || pos[3 * a + 2] - pos[3 * b + 2]);
  const weld = new Int32Array(count);
  for (let r = 0; r < count; r++) {
    const v = order[r],
      u = order[r - 1];
    const same =
      r > 0 && pos[3 * v] === pos[3 * u] && pos[3 * v + 1] === pos[3 * u + 1] && pos[3 * v + 2] === pos[3 * u + 2];
    weld[v] = same ? weld[u] : v;
  }
  const parent = new Int32Array(count);
  for (let v = 0; v < count; v++) parent[v] = v;
  const find = (v: number): number => {
    while (parent[v] !== v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (let f = 0; f < triangles; f++) {
    const a = find(weld[corner(3 * f)]);
    for (let k = 1; k < 3; k++) {
      const b = find(weld[corner(3 * f + k)]);
      if (a !== b) parent[b] = a;
    }
  }
  const byRoot = new Map<number, number[]>();
  for (let f = 0; f < triangles; f++) {
    const root = find(weld[corner(3 * f)]);
    let list = byRoot.get(root);
    if (!list) byRoot.set(root, (list = []));
    list.push(corner(3 * f), corner(3 * f + 1), corner(3 * f + 2));
  }
  return [...byRoot.values()].filter((list) => list.length >= 12).map((list) => Uint32Array.from(list));
}

/** Ray parity along the three axes over the part's own box; a cell is inside when two of three agree. */
function fillPart(grid: Voxels, g: Float64Array, part: Part): void {
  const n = [grid.nx, grid.ny, grid.nz];
  const from = [Infinity, Infinity, Infinity],
    to = [-Infinity, -Infinity, -Infinity];
  for (const v of part)
    for (let a = 0; a < 3; a++) {
      from[a] = Math.min(from[a], g[3 * v + a]);
      to[a] = Math.max(to[a], g[3 * v + a]);
    }
  const o = [0, 1, 2].map((a) => Math.max(0, Math.floor(from[a])));
  const m = [0, 1, 2].map((a) => Math.min(n[a], Math.ceil(to[a]) + 1) - o[a]);
  if (m.some((x) => x <= 0)) return;
  const votes = new Uint8Array(m[0] * m[1] * m[2]);
  const stride = [1, m[0], m[0] * m[1]];
  for (let axis = 0; axis < 3; axis++) {
    const b = (axis + 1) % 3,
      c = (axis + 2) % 3;
    // Per scanline (a row of cells along `axis`, at cell centre (jb, jc)): the crossings along it.
    const rows: number[][] = Array.from({ length: m[b] * m[c] }, () => []);
    for (let t = 0; t < part.length; t += 3) {
      const v0 = 3 * part[t],
        v1 = 3 * part[t + 1],
        v2 = 3 * part[t + 2];
      const b0 = g[v0 + b] - o[b],
        c0 = g[v0 + c] - o[c],
        b1 = g[v1 + b] - o[b],
        c1 = g[v1 + c] - o[c],
        b2 = g[v2 + b] - o[b],
        c2 = g[v2 + c] - o[c];
      const area = (b1 - b0) * (c2 - c0) - (c1 - c0) * (b2 - b0);
      if (area === 0) continue;
      // Scanline centres are offset by a tiny odd amount so that none passes exactly through an edge.
      const jb0 = Math.max(0, Math.ceil(Math.min(b0, b1, b2) - 0.5000123)),
        jb1 = Math.min(m[b] - 1, Math.floor(Math.max(b0, b1, b2) - 0.5000123));
      const jc0 = Math.max(0, Math.ceil(Math.min(c0, c1, c2) - 0.5000071)),
        jc1 = Math.min(m[c] - 1, Math.floor(Math.max(c0, c1, c2) - 0.5000071));
      for (let jc = jc0; jc <= jc1; jc++) {
        const sc = jc + 0.5000071;
        for (let jb = jb0; jb <= jb1; jb++) {
          const sb = jb + 0.5000123;
          const w0 = ((b1 - sb) * (c2 - sc) - (c1 - sc) * (b2 - sb)) / area;
          const w1 = ((b2 - sb) * (c0 - sc) - (c2 - sc) * (b0 - sb)) / area;
          const w2 = 1 - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          rows[jb + m[b] * jc].push(w0 * g[v0 + axis] + w1 * g[v1 + axis] + w2 * g[v2 + axis] - o[axis]);
        }
      }
    }
    for (let jc = 0; jc < m[c]; jc++)
      for (let jb = 0; jb < m[b]; jb++) {
        const hits = rows[jb + m[b] * jc];
        if (hits.length < 2) continue;
        hits.sort((x, y) => x - y);
        const base = jb * stride[b] + jc * stride[c];
        for (let h = 0; h + 1 < hits.length; h += 2) {
          const first = Math.max(0, Math.ceil(hits[h] - 0.5)),
            last = Math.min(m[axis] - 1, Math.floor(hits[h + 1] - 0.5));
          for (let i = first; i <= last; i++) votes[base + i * stride[axis]]++;
        }
      }
  }
  for (let k = 0; k < m[2]; k++)
    for (let j = 0; j < m[1]; j++)
      for (let i = 0; i < m[0]; i++)
        if (votes[i + m[0] * (j + m[1] * k)] >= 2)
          grid.solid[i + o[0] + grid.nx * (j + o[1] + grid.ny * (k + o[2]))] = 1;
}

/**
 * Distance from each inside cell's centre to the nearest outside cell, in cells (a two-pass chamfer with the
 * 26 neighbours weighted 1, √2, √3: within a few per cent of the Euclidean distance). 0 outside.
 */
export function distanceToOutside(v: Voxels): Float32Array {
  const { nx, ny, nz, solid } = v;
  const d = new Float32Array(nx * ny * nz);
  for (let q = 0; q < d.length; q++) d[q] = solid[q] ? 1e9 : 0;
  const offsets: [number, number, number, number][] = [];
  for (let dk = -1; dk <= 1; dk++)
    for (let dj = -1; dj <= 1; dj++)
      for (let di = -1; di <= 1; di++) {
        const order = di + 3 * (dj + 3 * dk);
        if (order < 0) offsets.push([di, dj, dk, Math.sqrt(di * di + dj * dj + dk * dk)]);
      }
  const pass = (sign: number) => {
    const ks = sign > 0 ? 0 : nz - 1,
      js = sign > 0 ? 0 : ny - 1,
      is = sign > 0 ? 0 : nx - 1;
    for (let k = ks; k >= 0 && k < nz; k += sign)
      for (let j = js; j >= 0 && j < ny; j += sign)
        for (let i = is; i >= 0 && i < nx; i += sign) {
          const q = i + nx * (j + ny * k);
          if (d[q] === 0) continue;
          let best = d[q];
          for (const [di, dj, dk, w] of offsets) {
            const a = i + sign * di,
              b = j + sign * dj,
              c = k + sign * dk;
            // Beyond the grid is outside.
            const n = a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz ? 0 : d[a + nx * (b + ny * c)];
            if (n + w < best) best = n + w;
          }
          d[q] = best;
        }
  };
  pass(1);
  pass(-1);
  // The distance is to an outside cell's centre; half a cell less reaches its face.
  for (let q = 0; q < d.length; q++) if (d[q] > 0) d[q] -= 0.5;
  return d;
}
