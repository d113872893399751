// Geodesic voxel binding (Dionne & de Lasa, "Geodesic Voxel Binding for Production Character Meshes", SCA
// 2013): the mesh's solid is voxelized, each bone's distance is measured through the solid (so it never crosses
// air: the right thigh is far from the left one around the crotch, a hand far from the hip it rests on, hair
// far from an arm), and weights fall off with that distance. It asks nothing of the mesh's topology, so open,
// intersecting and non-manifold meshes and separate parts (eyes, a jacket) bind like a clean one.
import type { SkinWeights } from '../mesh/mesh.types';
import { boundingDiagonal } from '../mesh/bounds';
import { buildVertexGrid, nearestVertex } from '../mesh/vertexGrid';
import { CancelledError } from './errors';
import { createTopInfluences, finishInfluences, offerInfluence } from './influences';
import { prepareBindInput } from './input';
import { closestOnSegment, packSegments } from './segments';
import { voxelizeSolid, voxelOf, type VoxelSolid } from './voxelSolid';
import { weldByPosition } from './weld';
import type { BindInput, CancelSignal } from './weights.types';

export interface VoxelWeightsOptions {
  /** Voxels along the longest side of the mesh (default 128; the paper's production setting is 256–512). */
  resolution?: number;
  /**
   * The paper's falloff: w = (1 / ((1 − α)·d + α·d²))^λ, d the geodesic distance in voxels. α (default 1)
   * blends a linear and a quadratic falloff, λ (default 2) sharpens it; larger means tighter joints.
   */
  alpha?: number;
  falloff?: number;
  /**
   * Bones farther than (1 + margin)·d_nearest take no weight, fading in from there to d_nearest (default 0.3).
   * This is what keeps a thick torso's surface from taking a hand resting on it: distances alone fall off too
   * slowly where every bone is far (the spine 17 cm in, the hand 20 cm around).
   */
  margin?: number;
  /** Rounds of neighbour averaging over the mesh's edges, which removes the voxels' steps (default 2). */
  smoothing?: number;
  /** Influences below this share of a vertex's total are dropped before renormalizing (default 0.01). */
  minWeight?: number;
  /** Influences kept per vertex: 4 (default) or 8 (the document's limit). */
  influences?: 4 | 8;
  weldEpsilon?: number;
  /** Called after each bone's distances; the last call is (boneCount − 1, boneCount). */
  onProgress?(boneIndex: number, boneCount: number): void;
  signal?: CancelSignal;
}

/** How often the distance search looks at the cancel signal. */
const CANCEL_CHECK = 1 << 16;

/**
 * Geodesic voxel weights, joint index = index in `input.bones`. Per bone j, geodesic distances d_j through the
 * solid's voxels from the voxels its segment crosses (Dijkstra over 26 neighbours); per vertex, d_j is read
 * at its position by trilinear interpolation of the voxel centres around it that the bone reaches. Weights
 * (1 / ((1 − α)d + αd²))^λ are normalized, smoothed over the mesh's edges, limited to the 4 largest and
 * renormalized. A part the solid does not join to any bone (a hat floating over the head) takes the weights of
 * the nearest vertex that is joined: it follows the surface it lies on.
 */
export function computeVoxelWeights(given: BindInput, options: VoxelWeightsOptions = {}): SkinWeights {
  const { input, vertexCount } = prepareBindInput(given);
  const boneCount = input.bones.length;
  const scale = boundingDiagonal(input.positions) || 1;
  const mesh = weldByPosition(input.positions, input.indices, options.weldEpsilon ?? 1e-6 * scale);
  const n = mesh.count;
  const P = mesh.positions;
  const segments = packSegments(input.bones);
  const grid = voxelizeSolid(P, n, mesh.triangles, options.resolution ?? 128, segments);
  const alpha = options.alpha ?? 1;
  const falloff = options.falloff ?? 2;

  // The voxel centres each vertex interpolates between, and a slot per such voxel for its distances.
  const corners = new Int32Array(8 * n);
  const cornerWeight = new Float32Array(8 * n);
  const slotOf = new Int32Array(grid.solid.length).fill(-1);
  const slotVoxel: number[] = [];
  for (let v = 0; v < n; v++) interpolationCorners(grid, P, v, corners, cornerWeight, slotOf, slotVoxel);
  const slots = slotVoxel.length;
  const distance = new Float32Array(slots * boneCount).fill(Infinity);

  const search = new GeodesicSearch(grid);
  // How deep in the solid each bone lies (in voxels): distances are measured in units of it, so that a thick
  // torso's surface, 15 cm from the spine, is as near to the spine as a hand's, 3 cm from its bone, is to the
  // hand. Without it a hand resting on the hip was nearer to the hip's skin than the hips' own bone.
  const depth = depthInSolid(grid);
  const thickness = new Float64Array(boneCount);
  for (let j = 0; j < boneCount; j++) {
    if (options.signal?.aborted) throw new CancelledError(j);
    const seeds = seedVoxels(grid, segments, j);
    let depthSum = 0;
    for (const v of seeds) depthSum += depth[v];
    thickness[j] = Math.max(1, seeds.length ? depthSum / seeds.length : 1);
    search.run(seeds, options.signal, j);
    const d = search.distance;
    for (let s = 0; s < slots; s++) distance[s * boneCount + j] = d[slotVoxel[s]];
    options.onProgress?.(j, boneCount);
  }

  // Raw weights per vertex and bone from the interpolated distance, normalized per vertex.
  const weights = new Float32Array(n * boneCount);
  const reached = new Uint8Array(n);
  const h = grid.size;
  const margin = options.margin ?? 0.3;
  const vertexDistance = new Float64Array(boneCount);
  for (let v = 0; v < n; v++) {
    let sum = 0;
    let nearestDistance = Infinity;
    for (let j = 0; j < boneCount; j++) {
      let d = 0,
        wsum = 0;
      for (let c = 0; c < 8; c++) {
        const x = distance[corners[8 * v + c] * boneCount + j];
        if (x === Infinity) continue;
        d += cornerWeight[8 * v + c] * x;
        wsum += cornerWeight[8 * v + c];
      }
      vertexDistance[j] = wsum === 0 ? Infinity : Math.max(0.5, d / wsum / h) / thickness[j];
      nearestDistance = Math.min(nearestDistance, vertexDistance[j]);
    }
    for (let j = 0; j < boneCount; j++) {
      const voxels = vertexDistance[j];
      const excess = voxels / nearestDistance - 1;
      if (!(excess < margin)) continue;
      const t = 1 - excess / margin;
      const w = t * t * (3 - 2 * t) * Math.pow(1 / ((1 - alpha) * voxels + alpha * voxels * voxels), falloff);
      weights[v * boneCount + j] = w;
      sum += w;
    }
    if (sum > 0) {
      reached[v] = 1;
      for (let j = 0; j < boneCount; j++) weights[v * boneCount + j] /= sum;
    }
  }
  followNearestReached(weights, boneCount, P, reached);
  smooth(weights, boneCount, n, mesh.triangles, options.smoothing ?? 2);

  const top = createTopInfluences(n, options.influences ?? 4);
  const nearest = new Uint16Array(n);
  for (let v = 0; v < n; v++) {
    let best = -1;
    for (let j = 0; j < boneCount; j++) {
      const w = weights[v * boneCount + j];
      if (w > 0) offerInfluence(top, v, j, w);
      if (best < 0 || w > weights[v * boneCount + best]) best = j;
    }
    nearest[v] = best;
  }
  return finishInfluences(top, mesh.remap, vertexCount, options.minWeight ?? 0.01, nearest);
}

/**
 * The 8 voxel centres around vertex v and their trilinear weights; corners outside the solid get weight 0
 * (their distances are not through the solid), and the vertex's own voxel always counts.
 */
function interpolationCorners(
  grid: VoxelSolid,
  P: Float64Array,
  v: number,
  corners: Int32Array,
  cornerWeight: Float32Array,
  slotOf: Int32Array,
  slotVoxel: number[],
): void {
  const { nx, ny, nz, origin, size } = grid;
  const slot = (voxel: number) => {
    if (slotOf[voxel] < 0) {
      slotOf[voxel] = slotVoxel.length;
      slotVoxel.push(voxel);
    }
    return slotOf[voxel];
  };
  const fx = (P[3 * v] - origin[0]) / size - 0.5;
  const fy = (P[3 * v + 1] - origin[1]) / size - 0.5;
  const fz = (P[3 * v + 2] - origin[2]) / size - 0.5;
  const i0 = Math.floor(fx),
    j0 = Math.floor(fy),
    k0 = Math.floor(fz);
  const own = voxelOf(grid, P[3 * v], P[3 * v + 1], P[3 * v + 2]);
  let total = 0;
  for (let c = 0; c < 8; c++) {
    const i = Math.min(nx - 1, Math.max(0, i0 + (c & 1)));
    const j = Math.min(ny - 1, Math.max(0, j0 + ((c >> 1) & 1)));
    const k = Math.min(nz - 1, Math.max(0, k0 + ((c >> 2) & 1)));
    const voxel = i + nx * (j + ny * k);
    const w =
      (c & 1 ? fx - i0 : 1 - (fx - i0)) *
      ((c >> 1) & 1 ? fy - j0 : 1 - (fy - j0)) *
      ((c >> 2) & 1 ? fz - k0 : 1 - (fz - k0));
    const inside = grid.solid[voxel] === 1;
    corners[8 * v + c] = slot(inside ? voxel : own);
    cornerWeight[8 * v + c] = inside ? w : 0;
    total += inside ? w : 0;
  }
  if (total === 0) {
    corners[8 * v] = slot(own);
    cornerWeight[8 * v] = 1;
  }
}

/**
 * The solid voxels bone j's segment crosses, sampled at under half a voxel. A bone wholly outside the solid
 * (a bone drawn beside the mesh) starts from the solid voxel nearest to it instead.
 */
function seedVoxels(grid: VoxelSolid, segments: Float64Array, j: number): Int32Array {
  const o = 6 * j;
  const length = Math.hypot(
    segments[o + 3] - segments[o],
    segments[o + 4] - segments[o + 1],
    segments[o + 5] - segments[o + 2],
  );
  const steps = Math.max(1, Math.ceil(length / (0.45 * grid.size)));
  const seeds = new Set<number>();
  for (let s = 0; s <= steps; s++) {
    const t = s / steps;
    const voxel = voxelOf(
      grid,
      segments[o] + t * (segments[o + 3] - segments[o]),
      segments[o + 1] + t * (segments[o + 4] - segments[o + 1]),
      segments[o + 2] + t * (segments[o + 5] - segments[o + 2]),
    );
    if (grid.solid[voxel]) seeds.add(voxel);
  }
  if (seeds.size > 0) return Int32Array.from(seeds);
  const { nx, ny, origin, size } = grid;
  const closest = new Float64Array(3);
  let best = -1,
    bestDistance = Infinity;
  for (let voxel = 0; voxel < grid.solid.length; voxel++) {
    if (!grid.solid[voxel]) continue;
    const i = voxel % nx,
      jj = Math.floor(voxel / nx) % ny,
      k = Math.floor(voxel / (nx * ny));
    const d = closestOnSegment(
      segments,
      j,
      origin[0] + (i + 0.5) * size,
      origin[1] + (jj + 0.5) * size,
      origin[2] + (k + 0.5) * size,
      closest,
    );
    if (d < bestDistance) {
      bestDistance = d;
      best = voxel;
    }
  }
  return best < 0 ? new Int32Array(0) : Int32Array.of(best);
}

/** Dijkstra through the solid's voxels (26 neighbours, steps of 1, √2 and √3 voxels), buffers kept between bones. */
class GeodesicSearch {
  /** Float64 throughout: with float32 storage, a path a rounding error shorter re-settled whole regions. */
  readonly distance: Float64Array;
  private readonly offsets: Int32Array;
  private readonly steps: Float64Array;
  private heapKey = new Float64Array(1024);
  private heapVoxel = new Int32Array(1024);
  private size = 0;

  constructor(private readonly grid: VoxelSolid) {
    this.distance = new Float64Array(grid.solid.length);
    const offsets: number[] = [];
    const steps: number[] = [];
    for (let dz = -1; dz <= 1; dz++)
      for (let dy = -1; dy <= 1; dy++)
        for (let dx = -1; dx <= 1; dx++) {
          if (!dx && !dy && !dz) continue;
          offsets.push(dx + grid.nx * (dy + grid.ny * dz));
          steps.push(grid.size * Math.hypot(dx, dy, dz));
        }
    this.offsets = Int32Array.from(offsets);
    this.steps = Float64Array.from(steps);
  }

  run(seeds: Int32Array, signal: CancelSignal | undefined, bone: number): void {
    const { distance, offsets, steps, grid } = this;
    const { solid, nx, ny } = grid;
    distance.fill(Infinity);
    this.size = 0;
    for (const s of seeds) {
      distance[s] = 0;
      this.push(0, s);
    }
    let pops = 0;
    while (this.size > 0) {
      const d = this.heapKey[0];
      const v = this.pop();
      if (d > distance[v]) continue;
      if (++pops % CANCEL_CHECK === 0 && signal?.aborted) throw new CancelledError(bone);
      // The grid has two empty voxels round the solid, so a solid voxel's neighbours are all on the grid.
      const i = v % nx,
        j = Math.floor(v / nx) % ny;
      if (i === 0 || i === nx - 1 || j === 0 || j === ny - 1) continue;
      for (let e = 0; e < 26; e++) {
        const u = v + offsets[e];
        if (u < 0 || u >= solid.length || !solid[u]) continue;
        const du = d + steps[e];
        if (du < distance[u]) {
          distance[u] = du;
          this.push(du, u);
        }
      }
    }
  }

  private push(key: number, voxel: number): void {
    if (this.size === this.heapKey.length) {
      const keys = new Float64Array(2 * this.size);
      keys.set(this.heapKey);
      const voxels = new Int32Array(2 * this.size);
      voxels.set(this.heapVoxel);
      this.heapKey = keys;
      this.heapVoxel = voxels;
    }
    const K = this.heapKey,
      V = this.heapVoxel;
    let i = this.size++;
    while (i > 0) {
      const p = (i - 1) >> 1;
      if (K[p] <= key) break;
      K[i] = K[p];
      V[i] = V[p];
      i = p;
    }
    K[i] = key;
    V[i] = voxel;
  }

  private pop(): number {
    const K = this.heapKey,
      V = this.heapVoxel;
    const top = V[0];
    const last = --this.size;
    const key = K[last],
      voxel = V[last];
    let i = 0;
    for (;;) {
      let c = 2 * i + 1;
      if (c >= last) break;
      if (c + 1 < last && K[c + 1] < K[c]) c++;
      if (K[c] >= key) break;
      K[i] = K[c];
      V[i] = V[c];
      i = c;
    }
    K[i] = key;
    V[i] = voxel;
    return top;
  }
}

/** Per solid voxel, its distance in voxels (6-connected steps) to the nearest voxel outside the solid. */
function depthInSolid(grid: VoxelSolid): Uint16Array {
  const { solid, nx, ny } = grid;
  const depth = new Uint16Array(solid.length);
  const queue = new Int32Array(solid.length);
  let tail = 0;
  for (let v = 0; v < solid.length; v++) if (!solid[v]) queue[tail++] = v;
  const sz = nx * ny;
  for (let head = 0; head < tail; head++) {
    const v = queue[head];
    for (const u of [v - 1, v + 1, v - nx, v + nx, v - sz, v + sz]) {
      if (u < 0 || u >= solid.length || !solid[u] || depth[u]) continue;
      depth[u] = depth[v] + 1;
      queue[tail++] = u;
    }
  }
  return depth;
}

/** Vertices no bone reaches through the solid take the weights of the nearest vertex one does. */
function followNearestReached(weights: Float32Array, boneCount: number, P: Float64Array, reached: Uint8Array): void {
  const n = reached.length;
  const body = new Int32Array(n);
  let count = 0;
  for (let v = 0; v < n; v++) if (reached[v]) body[count++] = v;
  if (count === n || count === 0) return;
  const grid = buildVertexGrid(P, { points: body, count });
  for (let v = 0; v < n; v++) {
    if (reached[v]) continue;
    const from = nearestVertex(grid, P[3 * v], P[3 * v + 1], P[3 * v + 2]);
    weights.copyWithin(v * boneCount, from * boneCount, (from + 1) * boneCount);
  }
}

/** `rounds` of w ← ½·w + ½·(mean of the edge neighbours' w), per bone the vertex has, renormalized. */
function smooth(weights: Float32Array, boneCount: number, n: number, triangles: Uint32Array, rounds: number): void {
  if (rounds <= 0) return;
  const start = new Int32Array(n + 1);
  for (let t = 0; t < triangles.length; t++) start[triangles[t] + 1] += 2;
  for (let v = 0; v < n; v++) start[v + 1] += start[v];
  const fill = start.slice(0, n);
  const neighbours = new Int32Array(start[n]);
  for (let t = 0; t < triangles.length; t += 3)
    for (let c = 0; c < 3; c++) {
      const a = triangles[t + c];
      neighbours[fill[a]++] = triangles[t + ((c + 1) % 3)];
      neighbours[fill[a]++] = triangles[t + ((c + 2) % 3)];
    }
  const next = new Float32Array(weights.length);
  for (let r = 0; r < rounds; r++) {
    for (let v = 0; v < n; v++) {
      const count = start[v + 1] - start[v];
      const o = v * boneCount;
      if (count === 0) {
        next.set(weights.subarray(o, o + boneCount), o);
        continue;
      }
      let total = 0;
      for (let j = 0; j < boneCount; j++) {
        // Only bones the vertex already has: averaging across a place where two parts touch (a hand on the
        // hip, the thighs) would otherwise carry each part's bones onto the other.
        if (weights[o + j] === 0) {
          next[o + j] = 0;
          continue;
        }
        let s = 0;
        for (let e = start[v]; e < start[v + 1]; e++) s += weights[neighbours[e] * boneCount + j];
        next[o + j] = 0.5 * weights[o + j] + (0.5 * s) / count;
        total += next[o + j];
      }
      if (total > 0) for (let j = 0; j < boneCount; j++) next[o + j] /= total;
    }
    weights.set(next);
  }
}
