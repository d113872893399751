// Weight transfer: a mesh takes its skin weights from another, already weighted, mesh that it lies on (a new
// jacket over a body, a higher-resolution body, a helmet). After Abdrashitov et al., "Robust Skin Weights
// Transfer via Weight Inpainting" (SIGGRAPH Asia 2023): each vertex takes the weights of the nearest point
// of the source surface (barycentric across its triangle) when that point is near and faces the same way;
// the vertices that fail get weights inpainted from the ones that passed (harmonic, so the weights flow
// across a gap smoothly instead of jumping to whatever surface happens to be nearest: an arm's weights onto
// a skirt), then the seam is smoothed and every vertex normalized to its strongest influences (4, or the document's 8).
import { boundingDiagonal } from '../mesh/bounds';
import type { SkinWeights } from '../mesh/mesh.types';
import { createSurfacePoint, TriangleBvh } from '../mesh/triangleBvh';
import { vertexNormals } from './automatic';
import type { CsrMatrix } from './csr';
import { CancelledError, WeightsInputError } from './errors';
import { createTopInfluences, finishInfluences, offerInfluence } from './influences';
import { cotangentLaplacian } from './laplacian';
import { createPcgWorkspace, IncompleteCholesky, inverseDiagonal, jacobiPreconditioner, solvePcg } from './pcg';
import { weldByPosition } from './weld';
import type { CancelSignal } from './weights.types';

/** A triangle mesh in the space both meshes share (the editor: world space at the rest pose). */
export interface TransferSurface {
  /** xyz per vertex. */
  readonly positions: Float32Array;
  /** Triangle list; null means non-indexed (vertices 0,1,2 form the first triangle). */
  readonly indices: Uint32Array | null;
}

export interface TransferSource extends TransferSurface {
  /** One set per source vertex; joint indices are the result's. */
  readonly weights: SkinWeights;
}

export interface TransferOptions {
  /** A point farther than this from the source takes no weights from it (default 5 % of the source's box diagonal). */
  maxDistance?: number;
  /**
   * The share of `maxDistance` up to which a match counts fully (default 0.5). Beyond it the match's
   * weights blend into the inpainted ones (smoothstep), reaching none at `maxDistance`.
   */
  falloff?: number;
  /** A vertex whose normal is more than this many degrees from the source's at its point takes no weights from it (default 30). */
  maxAngle?: number;
  /** Smoothing passes over the inpainted vertices and the ring around them (default 2). */
  smoothIterations?: number;
  /** Influences below this share of a vertex's total are dropped before normalizing (default 0). */
  minWeight?: number;
  /** Influences kept per target vertex: 4 (default) or 8 (the document's limit). */
  influences?: 4 | 8;
  /** Called after each joint's inpainting: (joint done, 0-based; joints to inpaint). */
  onProgress?(done: number, total: number): void;
  /** Checked before each joint's inpainting; when set, the transfer stops with a {@link CancelledError}. */
  signal?: CancelSignal;
}

export interface TransferResult {
  /** The chosen number of influences per target vertex, joint indices as in the source, each summing to 1. */
  readonly weights: SkinWeights;
  /** Target vertices that took the source's weights fully (near, same facing). */
  readonly matched: number;
  /** Target vertices whose weights were inpainted in part or whole. */
  readonly inpainted: number;
}

const DEFAULT_DISTANCE = 0.05;
/** Closer than this share of the source's diagonal, a vertex lies on the source (float rounding apart). */
const ON_SURFACE = 1e-5;
const SMOOTH_FACTOR = 0.5;
const OFFER_THRESHOLD = 1e-4;

/** Copies skin weights from `source` onto every vertex of `target` (see the file's head). */
export function transferWeights(
  source: TransferSource,
  target: TransferSurface,
  options: TransferOptions = {},
): TransferResult {
  const sourceCount = checkSurface('source', source);
  const targetCount = checkSurface('target', target);
  const inf = source.weights.influences;
  if (source.weights.weights.length !== inf * sourceCount || source.weights.joints.length !== inf * sourceCount)
    throw new WeightsInputError(
      'bad-weights',
      `source weights hold ${source.weights.weights.length / inf} vertices, the source has ${sourceCount}`,
    );

  // The source: its finite triangles in a BVH, and normals welded across its seams.
  const sourceTriangles = finiteTriangles(source.positions, source.indices, sourceCount);
  if (sourceTriangles.length === 0)
    throw new WeightsInputError('no-surface', 'the source has no triangle to take weights from');
  const bvh = new TriangleBvh(source.positions, sourceTriangles);
  const diagonal = boundingDiagonal(finitePositions(source.positions, sourceCount)) || 1;
  const sourceWeld = weldByPosition(source.positions, sourceTriangles, 1e-6 * diagonal);
  const sourceNormals = vertexNormals(sourceWeld.positions, sourceWeld.count, sourceWeld.triangles);

  // The target, welded so that the inpainting crosses its UV seams; a vertex that is not finite sits at the
  // centre, without triangles, and takes its weights from the nearest point of the source.
  const targetPositions = finitePositions(target.positions, targetCount);
  const targetTriangles = finiteTriangles(target.positions, target.indices, targetCount);
  const weld = weldByPosition(targetPositions, targetTriangles, 1e-6 * (boundingDiagonal(targetPositions) || 1));
  const n = weld.count;
  const laplacian = cotangentLaplacian(weld.positions, n, weld.triangles);
  const normals = vertexNormals(weld.positions, n, laplacian.triangles);

  // Per welded target vertex: the weights at its nearest source point (t) and how far to trust them (c).
  const maxDistance = options.maxDistance ?? DEFAULT_DISTANCE * diagonal;
  const inner = maxDistance * Math.min(Math.max(options.falloff ?? 0.5, 0), 1);
  const minCos = Math.cos(((options.maxAngle ?? 30) * Math.PI) / 180);
  const onSurface = ON_SURFACE * diagonal;
  const slots = 3 * inf;
  const tJoints = new Uint16Array(slots * n);
  const tWeights = new Float32Array(slots * n);
  const tCount = new Uint8Array(n);
  const confidence = new Float64Array(n);
  const point = createSurfacePoint();
  const p = weld.positions;
  for (let v = 0; v < n; v++) {
    point.distanceSquared = Infinity;
    bvh.closestPoint(p[3 * v], p[3 * v + 1], p[3 * v + 2], point);
    const corners = [bvh.vertex(point.triangle, 0), bvh.vertex(point.triangle, 1), bvh.vertex(point.triangle, 2)];
    const bary = [1 - point.u - point.v, point.u, point.v];
    tCount[v] = interpolate(source.weights, corners, bary, v * slots, tJoints, tWeights);

    const d = Math.sqrt(point.distanceSquared);
    let c = d <= inner ? 1 : d >= maxDistance ? 0 : smoothstep(1 - (d - inner) / (maxDistance - inner));
    const nx = normals[3 * v],
      ny = normals[3 * v + 1],
      nz = normals[3 * v + 2];
    // The normal test guards a match across a gap (the inside of a skirt against the other leg); a vertex on
    // the source surface itself has no gap to guard, and its normal may differ from the source's smoothed
    // one at every crease of a coarse mesh.
    if (c > 0 && d > onSurface && nx * nx + ny * ny + nz * nz > 0) {
      let sx = 0,
        sy = 0,
        sz = 0;
      for (let k = 0; k < 3; k++) {
        const w = 3 * sourceWeld.remap[corners[k]];
        sx += bary[k] * sourceNormals[w];
        sy += bary[k] * sourceNormals[w + 1];
        sz += bary[k] * sourceNormals[w + 2];
      }
      const length = Math.hypot(sx, sy, sz);
      // A source point without a normal (a degenerate spot) cannot refuse.
      if (length > 0 && (nx * sx + ny * sy + nz * sz) / length < minCos) c = 0;
    }
    confidence[v] = c;
  }

  const top = createTopInfluences(n, options.influences ?? 4);
  const unknown = new Uint8Array(n);
  let anyUnknown = false;
  for (let v = 0; v < n; v++) {
    if (confidence[v] < 1) unknown[v] = 1;
    if (confidence[v] < 1) anyUnknown = true;
  }
  const smoothed = anyUnknown ? inpaint(laplacian.stiffness, unknown, confidence, tJoints, tWeights, tCount) : null;
  const run = smoothed?.run(top, options.smoothIterations ?? 2, options);
  for (let v = 0; v < n; v++) {
    if (run?.inRegion[v]) continue;
    for (let k = 0; k < tCount[v]; k++) offerInfluence(top, v, tJoints[slots * v + k], tWeights[slots * v + k]);
  }
  const fallback = new Uint16Array(n);
  for (let v = 0; v < n; v++) fallback[v] = tJoints[slots * v];
  const weights = finishInfluences(top, weld.remap, targetCount, options.minWeight ?? 0, fallback);

  let matched = 0;
  for (let v = 0; v < targetCount; v++) if (!unknown[weld.remap[v]]) matched++;
  return { weights, matched, inpainted: targetCount - matched };
}

/** 1 − 3x² + 2x³ of the distance share left, as the paint brush's smooth falloff: 0 → 0, 1 → 1. */
function smoothstep(x: number): number {
  return x * x * (3 - 2 * x);
}

/**
 * The weights of the point with barycentric `bary` on the source triangle `corners`, merged by joint
 * (at most 3·influences pairs), written from `offset`; returns how many.
 */
function interpolate(
  w: SkinWeights,
  corners: readonly number[],
  bary: readonly number[],
  offset: number,
  joints: Uint16Array,
  weights: Float32Array,
): number {
  const inf = w.influences;
  let count = 0;
  for (let k = 0; k < 3; k++) {
    const b = bary[k];
    if (!(b > 0)) continue;
    for (let s = corners[k] * inf, end = s + inf; s < end; s++) {
      const x = w.weights[s];
      if (!(x > 0)) continue;
      const j = w.joints[s];
      let i = 0;
      while (i < count && joints[offset + i] !== j) i++;
      if (i === count) {
        joints[offset + count] = j;
        weights[offset + count++] = 0;
      }
      weights[offset + i] += b * x;
    }
  }
  return count;
}

/**
 * The inpainting of the vertices marked `unknown`: per joint, the harmonic function (cotangent Laplacian,
 * so a linear field on a flat mesh is reproduced exactly) equal to the matched weights on the vertices
 * around them, blended by confidence with what the match itself said, then smoothed over the unknown
 * vertices and the ring of matched ones around them. A connected part with no matched vertex beside it
 * keeps the nearest point's weights, smoothed.
 */
function inpaint(
  stiffness: CsrMatrix,
  unknown: Uint8Array,
  confidence: Float64Array,
  tJoints: Uint16Array,
  tWeights: Float32Array,
  tCount: Uint8Array,
) {
  const n = stiffness.n;
  const slots = tJoints.length / n;
  const { rowPtr, col, val } = stiffness;
  const isEdge = (k: number, r: number) => col[k] !== r && val[k] < 0;

  // Rings: the unknown vertices (1), the ring of matched ones they touch (2), and the ring beyond (3),
  // which smoothing reads but does not change.
  const ring = new Uint8Array(n);
  for (let v = 0; v < n; v++) if (unknown[v]) ring[v] = 1;
  for (let level = 2; level <= 3; level++) {
    for (let v = 0; v < n; v++) {
      if (ring[v] !== level - 1) continue;
      for (let k = rowPtr[v]; k < rowPtr[v + 1]; k++) if (isEdge(k, v) && !ring[col[k]]) ring[col[k]] = level;
    }
  }
  const inRegion = new Uint8Array(n);
  const read: number[] = [];
  for (let v = 0; v < n; v++) {
    if (ring[v]) read.push(v);
    if (ring[v] === 1 || ring[v] === 2) inRegion[v] = 1;
  }

  // Unknown vertices in connected parts, each anchored or not by a matched neighbour.
  const local = new Int32Array(n).fill(-1);
  const unknowns: number[] = [];
  for (let v = 0; v < n; v++) if (unknown[v]) local[v] = unknowns.push(v) - 1;
  const part = new Int32Array(unknowns.length).fill(-1);
  const anchored: boolean[] = [];
  for (let start = 0; start < unknowns.length; start++) {
    if (part[start] >= 0) continue;
    const id = anchored.push(false) - 1;
    const queue = [start];
    part[start] = id;
    while (queue.length) {
      const i = queue.pop()!,
        v = unknowns[i];
      for (let k = rowPtr[v]; k < rowPtr[v + 1]; k++) {
        if (!isEdge(k, v)) continue;
        const u = local[col[k]];
        if (u < 0) anchored[id] = true;
        else if (part[u] < 0) {
          part[u] = id;
          queue.push(u);
        }
      }
    }
  }

  // The system over the unknowns: the Laplacian's rows with the matched columns moved to the right-hand side;
  // an unanchored part's rows are the identity (it keeps t).
  const m = unknowns.length;
  const sysPtr = new Int32Array(m + 1);
  const sysCol: number[] = [];
  const sysVal: number[] = [];
  for (let i = 0; i < m; i++) {
    const v = unknowns[i];
    if (!anchored[part[i]]) {
      sysCol.push(i);
      sysVal.push(1);
    } else {
      for (let k = rowPtr[v]; k < rowPtr[v + 1]; k++) {
        const u = local[col[k]];
        if (u >= 0) {
          sysCol.push(u);
          sysVal.push(val[k]);
        }
      }
    }
    sysPtr[i + 1] = sysCol.length;
  }
  const system: CsrMatrix = { n: m, rowPtr: sysPtr, col: Int32Array.from(sysCol), val: Float64Array.from(sysVal) };
  const incomplete = new IncompleteCholesky(m, system.val.length);
  const preconditioner = incomplete.factor(system) ? incomplete : jacobiPreconditioner(system);
  const invDiagonal = inverseDiagonal(system);

  // The joints that any vertex the region reads carries.
  const jointSet = new Set<number>();
  for (const v of read) for (let k = 0; k < tCount[v]; k++) jointSet.add(tJoints[slots * v + k]);
  const joints = [...jointSet].sort((a, b) => a - b);

  const weightOf = (v: number, j: number): number => {
    for (let k = 0, o = slots * v; k < tCount[v]; k++) if (tJoints[o + k] === j) return tWeights[o + k];
    return 0;
  };

  return {
    run(top: ReturnType<typeof createTopInfluences>, iterations: number, options: TransferOptions) {
      const field = new Float64Array(n);
      const next = new Float64Array(n);
      const b = new Float64Array(m);
      const x = new Float64Array(m);
      const workspace = createPcgWorkspace(m);
      const signal = options.signal;
      const pcg = { tolerance: 1e-7, maxIterations: 4000, shouldStop: signal ? () => signal.aborted : undefined };
      joints.forEach((j, done) => {
        if (signal?.aborted) throw new CancelledError(done);
        for (const v of read) field[v] = weightOf(v, j);
        for (let i = 0; i < m; i++) {
          const v = unknowns[i];
          x[i] = field[v];
          if (!anchored[part[i]]) {
            b[i] = field[v];
            continue;
          }
          let s = 0;
          for (let k = rowPtr[v]; k < rowPtr[v + 1]; k++) if (local[col[k]] < 0) s -= val[k] * field[col[k]];
          b[i] = s;
        }
        if (solvePcg(system, b, x, preconditioner, invDiagonal, workspace, pcg).stopped) throw new CancelledError(done);
        for (let i = 0; i < m; i++) {
          const v = unknowns[i],
            c = confidence[v];
          field[v] = c * field[v] + (1 - c) * Math.min(Math.max(x[i], 0), 1);
        }
        // Smoothing: each vertex towards the cotangent-weighted mean of its neighbours.
        for (let it = 0; it < iterations; it++) {
          for (const v of read) {
            next[v] = field[v];
            const d = val[diagonalOf(stiffness, v)];
            if (!inRegion[v] || !(d > 0)) continue;
            let mean = 0;
            for (let k = rowPtr[v]; k < rowPtr[v + 1]; k++) if (isEdge(k, v)) mean -= (val[k] / d) * field[col[k]];
            next[v] = (1 - SMOOTH_FACTOR) * field[v] + SMOOTH_FACTOR * mean;
          }
          for (const v of read) field[v] = next[v];
        }
        for (const v of read) if (inRegion[v] && field[v] > OFFER_THRESHOLD) offerInfluence(top, v, j, field[v]);
        options.onProgress?.(done, joints.length);
      });
      return { inRegion };
    },
  };
}

function diagonalOf(a: CsrMatrix, r: number): number {
  for (let k = a.rowPtr[r]; k < a.rowPtr[r + 1]; k++) if (a.col[k] === r) return k;
  return -1;
}

/** Checks what no transfer can mean (ragged arrays, indices out of range); returns the vertex count. */
function checkSurface(which: 'source' | 'target', s: TransferSurface): number {
  if (s.positions.length % 3 !== 0)
    throw new WeightsInputError('bad-positions', `${which} positions length is not a multiple of 3`);
  const n = s.positions.length / 3;
  if (s.indices) {
    if (s.indices.length % 3 !== 0)
      throw new WeightsInputError('bad-indices', `${which} indices length is not a multiple of 3`);
    for (let i = 0; i < s.indices.length; i++)
      if (s.indices[i] >= n)
        throw new WeightsInputError('bad-indices', `${which} index ${s.indices[i]} (at ${i}) is not below ${n}`);
  }
  return n;
}

function isFinite3(p: Float32Array, v: number): boolean {
  return Number.isFinite(p[3 * v]) && Number.isFinite(p[3 * v + 1]) && Number.isFinite(p[3 * v + 2]);
}

/** The triangles all of whose corners are finite, as an index list. */
function finiteTriangles(positions: Float32Array, indices: Uint32Array | null, n: number): Uint32Array {
  const corners = indices ?? Uint32Array.from({ length: n - (n % 3) }, (_, i) => i);
  const kept: number[] = [];
  for (let t = 0; t + 2 < corners.length; t += 3) {
    const a = corners[t],
      b = corners[t + 1],
      c = corners[t + 2];
    if (isFinite3(positions, a) && isFinite3(positions, b) && isFinite3(positions, c)) kept.push(a, b, c);
  }
  return Uint32Array.from(kept);
}

/** The positions with every vertex that is not finite moved to the centre of the finite ones. */
function finitePositions(positions: Float32Array, n: number): Float32Array {
  const centre = [0, 0, 0];
  let finite = 0;
  for (let v = 0; v < n; v++) {
    if (!isFinite3(positions, v)) continue;
    finite++;
    for (let k = 0; k < 3; k++) centre[k] += positions[3 * v + k];
  }
  if (finite === n) return positions;
  const fixed = positions.slice();
  for (let v = 0; v < n; v++)
    if (!isFinite3(positions, v))
      fixed.set(
        centre.map((c) => c / Math.max(finite, 1)),
        3 * v,
      );
  return fixed;
}
