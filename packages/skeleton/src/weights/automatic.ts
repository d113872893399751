// Automatic weights by bone heat (Baran & Popović 2007, as Blender's heat_bone_weighting does it), made
// robust: welded seams, degenerate triangles skipped, parts no bone can see still weighted, never a failure.
import { boundingDiagonal } from '../mesh/bounds';
import type { SkinWeights } from '../mesh/mesh.types';
import { buildVertexGrid, nearestVertex } from '../mesh/vertexGrid';
import { TriangleBvh } from '../mesh/triangleBvh';
import type { CsrMatrix } from './csr';
import { CancelledError } from './errors';
import { createTopInfluences, finishInfluences, offerInfluence, type TopInfluences } from './influences';
import { prepareBindInput } from './input';
import { cotangentLaplacian } from './laplacian';
import {
  createPcgWorkspace,
  IncompleteCholesky,
  inverseDiagonal,
  solvePcg,
  type PcgWorkspace,
  type Preconditioner,
} from './pcg';
import { refineForHeat } from './refine';
import { BoneRegion } from './region';
import { closestOnSegment, packSegments } from './segments';
import { weldByPosition } from './weld';
import type { AutomaticWeightsOptions, BindInput, CancelSignal } from './weights.types';

/** Bones within this relative distance of the nearest share a vertex's heat (Blender's DISTANCE_EPSILON). */
const TIE_EPSILON = 1e-4;
/** At most this many bones share one vertex's heat. */
const MAX_TIES = 8;
/**
 * Heat strength c in H = c·k/d². Blender's heat_bone_weighting uses c = 1, but its Laplacian is a quarter of
 * the Laplace–Beltrami operator (each edge's cotangent halved by its face count, rows scaled by 0.5/(2·mixed
 * area)), so against the true operator, which this file uses, its heat is 4/d². With c = 1 the blend at a joint
 * was twice as wide as Blender's: on the Fox the neck took a share of the head all the way to the ears. c = 4
 * measured best or within 5% of best over RiggedFigure, CesiumMan, Fox and BrainStem (c = 1, 2, 3, 4, 6, 8).
 */
const HEAT_WEIGHT = 4;
/** Distances are clamped below to this fraction of the mesh size, so heat stays finite on a bone. */
const MIN_DISTANCE = 1e-4;
/** Solution values below this are not offered as influences (pruning removes far more anyway). */
const OFFER_THRESHOLD = 1e-3;
const MAX_ITERATIONS = 4000;
/** Each bone's system is solved where its weight can exceed about exp(-radius): see {@link BoneRegion}. */
const DEFAULT_REGION_RADIUS = 8;

/**
 * Bone-heat weights. Per welded vertex v, heat H_v = c·k / d² (c = HEAT_WEIGHT) from its k nearest bones
 * (k > 1 only for ties) that it can see; a vertex whose nearest bone is hidden takes no heat, and its weights diffuse in
 * from the surface around it (as in Blender). Then per bone j the symmetric positive definite system
 *   (K + A·H) w_j = A·H·p_j,
 * K the clamped cotangent stiffness matrix, A the vertex areas, p_j(v) = 1/k where j is one of v's heat
 * bones. Each bone's system is restricted to the region its heat reaches (see {@link BoneRegion}) and
 * solved there by conjugate gradients with an incomplete Cholesky preconditioner, starting from the
 * nearest-bone indicator. Buffers are allocated once per bind, none per bone or iteration.
 * A coarse mesh is first subdivided (see {@link refineForHeat}), and the input's vertices read back.
 * Robustness: a connected part in which no vertex sees a bone copies the weights of the nearest point of the
 * rest (or, when no part sees a bone, takes its heat without the visibility test); a vertex left without
 * weight gets its nearest bone; weights are clamped to ≥ 0, pruned below `minWeight`, limited to the 4
 * (or `influences`) largest and renormalized.
 */
export function computeAutomaticWeights(given: BindInput, options: AutomaticWeightsOptions = {}): SkinWeights {
  const { systems, finish } = prepareHeatSystems(given, options);
  const solver = new HeatBoneSolver(systems);
  const signal = options.signal;
  const solutions: BoneSolution[] = [];
  for (let j = 0; j < systems.boneCount; j++) {
    if (signal?.aborted) throw new CancelledError(j);
    solutions.push(solver.solve(j, signal));
    options.onProgress?.(j, systems.boneCount);
  }
  return finish(solutions);
}

/**
 * Everything the per-bone solves of a bone-heat bind need, as plain data (typed arrays and numbers), so that
 * it can be posted to workers that solve some of the bones each (see heatPool.ts). Bone j's system is
 * `system` restricted to the region its seeds' heat reaches.
 */
export interface HeatSystems {
  readonly boneCount: number;
  /** K + diag(A·H), over the (welded, refined) vertices. */
  readonly system: CsrMatrix;
  readonly positions: Float64Array;
  /** √H per vertex: the screening length's inverse, which bounds each bone's region. */
  readonly inverseLength: Float64Array;
  /** Bones heating each vertex (0: none). */
  readonly heatCount: Uint8Array;
  /** A·H per vertex (1 on rows fixed to their nearest bone): the right-hand side's scale. */
  readonly rhsScale: Float64Array;
  /** Per bone, in CSR form, the vertices its solve starts from and the bone's share there. */
  readonly seedStart: Int32Array;
  readonly seedVertex: Int32Array;
  readonly seedShare: Float64Array;
  readonly regionRadius: number;
  readonly tolerance: number;
}

/** One bone's solved weights: the vertices (of HeatSystems) where they exceed the offer threshold. */
export interface BoneSolution {
  readonly bone: number;
  readonly vertices: Int32Array;
  readonly values: Float64Array;
}

/**
 * The bind up to its per-bone solves: the systems, and `finish`, which turns every bone's solution (all of
 * them, in bone order) into the skin weights. However the bones were solved (here one after another, or
 * in a pool of workers), the same solutions give the same weights.
 */
export function prepareHeatSystems(
  given: BindInput,
  options: AutomaticWeightsOptions = {},
): { systems: HeatSystems; finish(solutions: readonly BoneSolution[]): SkinWeights } {
  const { input, vertexCount } = prepareBindInput(given);
  const boneCount = input.bones.length;
  const scale = boundingDiagonal(input.positions) || 1;
  const mesh = weldByPosition(input.positions, input.indices, options.weldEpsilon ?? 1e-6 * scale);
  const segments = packSegments(input.bones);
  const refined = options.refine === false ? mesh : refineForHeat(mesh.positions, mesh.count, mesh.triangles, segments);
  const n = refined.count;
  const positions = refined.positions;
  const laplacian = cotangentLaplacian(positions, n, refined.triangles);
  const { stiffness, diagonal, areas, triangles } = laplacian;
  const normals = vertexNormals(positions, n, triangles);
  const bvh = new TriangleBvh(positions, triangles);
  const heat = new HeatSources(n, boneCount);
  const scratch = new Float64Array(boneCount);
  const nearest = new Uint16Array(n);
  const minDistance = MIN_DISTANCE * scale;

  for (let v = 0; v < n; v++) {
    nearest[v] = assignHeat(v, positions, normals, segments, bvh, heat, scratch, minDistance, true);
  }

  // A part in which no vertex sees any bone (an eye inside the head, a button under the coat, a head whose
  // every ray to a bone crosses the torso or an arm) is left out of the solves and copies the weights of the
  // nearest point of the body that bones do heat (see copyFromNearestHeated). When nothing is heated at all,
  // every part takes heat by distance alone instead, so that its system is positive definite.
  const component = components(stiffness);
  const componentHeated = new Uint8Array(n);
  for (let v = 0; v < n; v++) if (heat.count[v] > 0) componentHeated[component[v]] = 1;
  const hidden = new Uint8Array(n);
  let hiddenCount = 0;
  for (let v = 0; v < n; v++) {
    if (componentHeated[component[v]]) continue;
    hidden[v] = 1;
    hiddenCount++;
  }
  const copyHidden = hiddenCount > 0 && hiddenCount < n && hasSurface(triangles, hidden);
  if (!copyHidden) {
    for (let v = 0; v < n; v++)
      if (hidden[v]) assignHeat(v, positions, normals, segments, bvh, heat, scratch, minDistance, false);
    hidden.fill(0);
  }

  // System matrix: K + diag(A·H). A vertex with neither edges nor area (only in degenerate triangles)
  // gets the row w = p: its nearest bone.
  const rhsScale = new Float64Array(n);
  const system: CsrMatrix = { ...stiffness, val: stiffness.val.slice() };
  for (let v = 0; v < n; v++) {
    const ah = areas[v] * heat.strength[v];
    const d = diagonal[v];
    if (system.val[d] + ah > 0) {
      system.val[d] += ah;
      rhsScale[v] = ah;
    } else {
      system.val[d] = 1;
      rhsScale[v] = 1;
    }
  }
  const inverseLength = new Float64Array(n);
  for (let v = 0; v < n; v++) inverseLength[v] = Math.sqrt(heat.strength[v]);
  const seeds = heat.seedsByBone(nearest, hidden);
  const systems: HeatSystems = {
    boneCount,
    system,
    positions,
    inverseLength,
    heatCount: heat.count,
    rhsScale,
    seedStart: seeds.start,
    seedVertex: seeds.vertex,
    seedShare: seeds.share,
    regionRadius: options.regionRadius ?? DEFAULT_REGION_RADIUS,
    tolerance: options.tolerance ?? 1e-5,
  };
  const finish = (solutions: readonly BoneSolution[]): SkinWeights => {
    if (solutions.length !== boneCount)
      throw new RangeError(`${solutions.length} bone solutions for ${boneCount} bones`);
    const top = createTopInfluences(n, options.influences ?? 4);
    // In bone order: offerInfluence keeps the first of equal weights, so the order is part of the result.
    solutions.forEach((solution, j) => {
      if (solution.bone !== j) throw new RangeError(`bone solution ${j} is bone ${solution.bone}'s`);
      const { vertices, values } = solution;
      for (let i = 0; i < vertices.length; i++) offerInfluence(top, vertices[i], j, values[i]);
    });
    if (copyHidden) copyFromNearestHeated(top, positions, hidden, triangles);
    return finishInfluences(top, mesh.remap, vertexCount, options.minWeight ?? 0.01, nearest);
  };
  return { systems, finish };
}

/**
 * Solves single bones of one HeatSystems, with buffers allocated once (none per bone or iteration): each
 * system is restricted to the region its heat reaches (see {@link BoneRegion}) and solved there by
 * conjugate gradients with an incomplete Cholesky preconditioner (Jacobi where it breaks down), starting
 * from the nearest-bone indicator. A bone's solution depends on nothing but the systems and the bone.
 */
export class HeatBoneSolver {
  private readonly region: BoneRegion;
  private readonly incomplete: IncompleteCholesky;
  private readonly invDiagonal: Float64Array<ArrayBuffer>;
  private readonly workspace: PcgWorkspace;
  private readonly b: Float64Array;
  private readonly x: Float64Array;
  private readonly picked: Int32Array;
  private regionSize = 0;
  private readonly jacobi: Preconditioner;

  constructor(private readonly systems: HeatSystems) {
    const { system, positions, inverseLength } = systems;
    const n = system.n;
    this.region = new BoneRegion(system, positions, inverseLength);
    this.incomplete = new IncompleteCholesky(n, system.val.length);
    this.invDiagonal = new Float64Array(n);
    this.workspace = createPcgWorkspace(n);
    this.b = new Float64Array(n);
    this.x = new Float64Array(n);
    this.picked = new Int32Array(n);
    const invDiagonal = this.invDiagonal;
    this.jacobi = {
      apply: (r, z) => {
        for (let i = 0; i < this.regionSize; i++) z[i] = r[i] * invDiagonal[i];
      },
    };
  }

  /** Bone j's weights where they exceed OFFER_THRESHOLD; a {@link CancelledError} when `signal` stops it. */
  solve(j: number, signal?: CancelSignal): BoneSolution {
    const { systems, region, b, x, invDiagonal } = this;
    const first = systems.seedStart[j],
      seedCount = systems.seedStart[j + 1] - first;
    region.grow(systems.seedVertex.subarray(first, first + seedCount), seedCount, systems.regionRadius);
    const sub = region.submatrix();
    const regionSize = (this.regionSize = sub.n);
    inverseDiagonal(sub, invDiagonal);
    const preconditioner = this.incomplete.factor(sub) ? this.incomplete : this.jacobi;
    b.fill(0, 0, regionSize);
    x.fill(0, 0, regionSize);
    for (let k = first; k < first + seedCount; k++) {
      const v = systems.seedVertex[k],
        i = region.localIndex(v);
      // Start from the nearest-bone indicator: the bone's share where it heats, 1 where an unheated vertex is nearest to it.
      x[i] = systems.seedShare[k];
      b[i] = systems.heatCount[v] > 0 ? systems.rhsScale[v] * systems.seedShare[k] : 0;
    }
    const result = solvePcg(sub, b, x, preconditioner, invDiagonal, this.workspace, {
      tolerance: systems.tolerance,
      maxIterations: MAX_ITERATIONS,
      shouldStop: signal ? () => signal.aborted : undefined,
    });
    if (result.stopped) throw new CancelledError(j);
    let count = 0;
    for (let i = 0; i < regionSize; i++) if (x[i] > OFFER_THRESHOLD) this.picked[count++] = i;
    const vertices = new Int32Array(count);
    const values = new Float64Array(count);
    for (let k = 0; k < count; k++) {
      vertices[k] = region.vertices[this.picked[k]];
      values[k] = x[this.picked[k]];
    }
    return { bone: j, vertices, values };
  }
}

/** Per vertex, the bones it takes heat from (up to MAX_TIES), and its heat strength H = c·k/d² (c = HEAT_WEIGHT included). */
class HeatSources {
  readonly count: Uint8Array;
  readonly bones: Uint16Array;
  readonly strength: Float64Array;
  constructor(
    readonly n: number,
    readonly boneCount: number,
  ) {
    this.count = new Uint8Array(n);
    this.bones = new Uint16Array(MAX_TIES * n);
    this.strength = new Float64Array(n);
  }

  /**
   * Per bone, in CSR form, the vertices its solve starts from: those taking heat from it (share 1/k),
   * and vertices without heat whose nearest bone it is (share 1), except those in `skip` (parts left out).
   */
  seedsByBone(nearest: Uint16Array, skip: Uint8Array): { start: Int32Array; vertex: Int32Array; share: Float64Array } {
    const { n, boneCount, count, bones } = this;
    const start = new Int32Array(boneCount + 1);
    for (let v = 0; v < n; v++) {
      if (count[v] === 0 && !skip[v]) start[nearest[v] + 1]++;
      for (let k = 0; k < count[v]; k++) start[bones[MAX_TIES * v + k] + 1]++;
    }
    for (let j = 0; j < boneCount; j++) start[j + 1] += start[j];
    const fill = start.slice(0, boneCount);
    const vertex = new Int32Array(start[boneCount]);
    const share = new Float64Array(start[boneCount]);
    for (let v = 0; v < n; v++) {
      if (count[v] === 0 && !skip[v]) {
        const p = fill[nearest[v]]++;
        vertex[p] = v;
        share[p] = 1;
      }
      for (let k = 0; k < count[v]; k++) {
        const p = fill[bones[MAX_TIES * v + k]]++;
        vertex[p] = v;
        share[p] = 1 / count[v];
      }
    }
    return { start, vertex, share };
  }
}

const closest = new Float64Array(3);

/**
 * Blender's heat_source_distance: the distance to the bone, lengthened when the vertex normal points
 * towards the bone rather than away from it (so the inner side of an arm does not take the chest bone).
 */
function effectiveDistance(
  v: number,
  j: number,
  positions: Float64Array,
  normals: Float64Array,
  segments: Float64Array,
): number {
  const px = positions[3 * v],
    py = positions[3 * v + 1],
    pz = positions[3 * v + 2];
  const d = closestOnSegment(segments, j, px, py, pz, closest);
  if (d === 0) return 0;
  const cosine =
    ((px - closest[0]) * normals[3 * v] +
      (py - closest[1]) * normals[3 * v + 1] +
      (pz - closest[2]) * normals[3 * v + 2]) /
    d;
  return d / Math.max(0.05, 0.5 * (cosine + 1.001));
}

function visible(v: number, j: number, positions: Float64Array, segments: Float64Array, bvh: TriangleBvh): boolean {
  const px = positions[3 * v],
    py = positions[3 * v + 1],
    pz = positions[3 * v + 2];
  if (closestOnSegment(segments, j, px, py, pz, closest) === 0) return true;
  return !bvh.segmentCrosses(px, py, pz, closest[0] - px, closest[1] - py, closest[2] - pz, v);
}

/**
 * Sets vertex v's heat, as Blender's heat_set_H does: the bones nearest to it (by effective distance, ties
 * within TIE_EPSILON) that it can see. When the nearest bone is hidden the vertex takes no heat at all rather
 * than heat from a farther bone it happens to see: a leg vertex that sees the forearm across the air beside
 * the body would otherwise give the leg to the forearm, and its weights come from the surface around it.
 * Without `useVisibility` the nearest bones count whether seen or not.
 * Returns the nearest bone regardless of visibility (the last-resort fallback).
 */
function assignHeat(
  v: number,
  positions: Float64Array,
  normals: Float64Array,
  segments: Float64Array,
  bvh: TriangleBvh,
  heat: HeatSources,
  distances: Float64Array,
  minDistance: number,
  useVisibility: boolean,
): number {
  const boneCount = distances.length;
  let nearest = 0;
  for (let j = 0; j < boneCount; j++) {
    // Without visibility (a hidden part) the normal says little about which bone carries the part.
    distances[j] = useVisibility
      ? effectiveDistance(v, j, positions, normals, segments)
      : closestOnSegment(segments, j, positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], closest);
    if (distances[j] < distances[nearest]) nearest = j;
  }
  const limit = distances[nearest] * (1 + TIE_EPSILON);
  const o = MAX_TIES * v;
  let count = 0;
  for (let j = 0; j < boneCount && count < MAX_TIES; j++) {
    if (distances[j] > limit) continue;
    if (!useVisibility || visible(v, j, positions, segments, bvh)) heat.bones[o + count++] = j;
  }
  const d = Math.max(distances[nearest], minDistance);
  heat.count[v] = count;
  heat.strength[v] = (HEAT_WEIGHT * count) / (d * d);
  return nearest;
}

/**
 * Gives each vertex of a hidden part the influences of the nearest vertex of the parts that bones heat.
 * Why: by distance alone a hidden part goes to whichever bone is nearest, and near a joint that splits it
 * (a head whose bottom is as near the shoulder's upper-arm bone as the chest bone would follow the arm);
 * the body around it has the blend that the heat found, and an eye, a tooth or a button should move with
 * the surface it sits in. Only vertices of triangles count as body (a loose vertex has no surface).
 */
function copyFromNearestHeated(
  top: TopInfluences,
  positions: Float64Array,
  hidden: Uint8Array,
  triangles: Uint32Array,
): void {
  const n = hidden.length;
  const onSurface = surfaceVertices(triangles, n);
  const body = new Int32Array(n);
  let count = 0;
  for (let v = 0; v < n; v++) if (!hidden[v] && onSurface[v]) body[count++] = v;
  const grid = buildVertexGrid(positions, { points: body, count });
  for (let v = 0; v < n; v++) {
    if (!hidden[v]) continue;
    const from = nearestVertex(grid, positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    const k = top.slots;
    top.joints.copyWithin(k * v, k * from, k * from + k);
    top.weights.copyWithin(k * v, k * from, k * from + k);
  }
}

/** 1 for each vertex of some triangle. */
function surfaceVertices(triangles: Uint32Array, n: number): Uint8Array {
  const onSurface = new Uint8Array(n);
  for (let k = 0; k < triangles.length; k++) onSurface[triangles[k]] = 1;
  return onSurface;
}

/** Whether some vertex of a triangle is not hidden: a body that hidden parts can copy from. */
function hasSurface(triangles: Uint32Array, hidden: Uint8Array): boolean {
  for (let k = 0; k < triangles.length; k++) if (!hidden[triangles[k]]) return true;
  return false;
}

/** Area-weighted vertex normals (zero for a vertex without triangles). */
export function vertexNormals(positions: Float64Array, n: number, triangles: Uint32Array): Float64Array {
  const normals = new Float64Array(3 * n);
  for (let f = 0; f < triangles.length; f += 3) {
    const a = 3 * triangles[f],
      b = 3 * triangles[f + 1],
      c = 3 * triangles[f + 2];
    const ux = positions[b] - positions[a],
      uy = positions[b + 1] - positions[a + 1],
      uz = positions[b + 2] - positions[a + 2];
    const wx = positions[c] - positions[a],
      wy = positions[c + 1] - positions[a + 1],
      wz = positions[c + 2] - positions[a + 2];
    const nx = uy * wz - uz * wy,
      ny = uz * wx - ux * wz,
      nz = ux * wy - uy * wx;
    for (const i of [a, b, c]) {
      normals[i] += nx;
      normals[i + 1] += ny;
      normals[i + 2] += nz;
    }
  }
  for (let v = 0; v < n; v++) {
    const len = Math.hypot(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
    if (len > 0) for (let k = 0; k < 3; k++) normals[3 * v + k] /= len;
  }
  return normals;
}

/** Connected parts of the matrix graph (off-diagonals < 0, i.e. edges of positive weight), by union-find. */
function components(matrix: CsrMatrix): Int32Array {
  const parent = new Int32Array(matrix.n);
  for (let v = 0; v < matrix.n; v++) parent[v] = v;
  const find = (v: number): number => {
    while (parent[v] !== v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  for (let r = 0; r < matrix.n; r++) {
    for (let k = matrix.rowPtr[r]; k < matrix.rowPtr[r + 1]; k++) {
      const c = matrix.col[k];
      if (c > r && matrix.val[k] < 0) {
        const a = find(r),
          b = find(c);
        if (a !== b) parent[a < b ? b : a] = a < b ? a : b;
      }
    }
  }
  for (let v = 0; v < matrix.n; v++) parent[v] = find(v);
  return parent;
}
