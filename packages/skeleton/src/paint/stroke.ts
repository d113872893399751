// A stroke: beginStroke, any number of dabs, endStroke → one undo step (before/after SkinWeights).
//
// Why new arrays: the CPU skinner (skin/wasm/wasmSkinner.ts) keeps a copy of each skin keyed by the
// identity of its weights array, so arrays edited in place would skin with stale weights. A stroke
// therefore never touches the arrays it started from: `live` is a fresh copy that each dab updates for
// the GPU (put it in the edited document at stroke start, then call
// renderer.updateSkinWeights(mesh, prim, first, end - first, document) per dab), and endStroke returns
// `after` as yet another fresh pair of arrays, never seen by any skinner, for the document.
import type { SkinWeights } from '../mesh/mesh.types';
import { falloffAt, type Brush, type PaintSurface, type VertexFilter } from './brush';
import { setJointWeight } from './edit';
import { PaintError } from './errors';
import { queryVertexGrid } from './grid';
import { createSmoothScratch, smoothedVertex, storeVertex, type SmoothScratch } from './smooth';
import type { PaintMirror } from './mirror';
import {
  checkSkin,
  copySkin,
  jointWeight,
  skinFromPaintable,
  writeVertex,
  type JointLocks,
  type PaintableWeights,
} from './paintable';

export interface StrokeSettings {
  /** The active bone: an index into the skin's joints. */
  readonly joint: number;
  readonly locks?: JointLocks;
  /** On by default: the other unlocked weights rescale so each vertex sums to 1. */
  readonly autoNormalize?: boolean;
  /** X-mirror: also paint each vertex's twin for the joint's twin. */
  readonly mirror?: PaintMirror | null;
  /** Which vertices the brush centre's dabs may touch (twins of touched vertices are always painted). */
  readonly filter?: VertexFilter;
}

export interface PaintStroke {
  /** The working weights, edited in place by each dab. */
  readonly weights: PaintableWeights;
  /** The weights before the stroke (new arrays). */
  readonly before: SkinWeights;
  /** New arrays kept equal to `weights` after every dab: what the GPU uploads. */
  readonly live: SkinWeights;
  readonly settings: Required<StrokeSettings>;
  /** Vertices changed by the whole stroke so far: first .. end-1 (empty when first >= end). */
  first: number;
  end: number;
  // Scratch, sized once per stroke so that a dab allocates nothing.
  readonly hits: Int32Array;
  readonly hitDistance2: Float32Array;
  readonly opVertex: Int32Array;
  readonly opJoint: Int32Array;
  readonly opTarget: Float64Array;
  readonly stamp: Uint32Array;
  readonly changed: Int32Array;
  dabCount: number;
  /** Smooth's new influences per op (limit slots each), grown on the first Smooth dab. */
  smoothJoints: Uint16Array;
  smoothWeights: Float32Array;
  smoothCounts: Uint8Array;
  readonly smoothScratch: SmoothScratch;
}

/** The vertices one dab changed: `vertices` (a view, valid until the next dab) and their index range. */
export interface DabResult {
  readonly vertices: Int32Array;
  /** Re-upload first .. end-1 (end = first when nothing changed). */
  readonly first: number;
  readonly end: number;
}

export interface StrokeResult {
  readonly before: SkinWeights;
  readonly after: SkinWeights;
  /** Vertices the stroke changed: first .. end-1. */
  readonly first: number;
  readonly end: number;
}

/**
 * Starts a stroke on `weights`. Pass `current`, the document's present SkinWeights of the primitive, to
 * keep every vertex the stroke does not change byte-identical to it (slot order, zero slots, a second
 * influence set); without it, before/live/after are written from `weights` (largest influence first).
 */
export function beginStroke(weights: PaintableWeights, settings: StrokeSettings, current?: SkinWeights): PaintStroke {
  const n = weights.vertexCount;
  if (current) checkSkin(weights, current);
  if (settings.mirror && settings.mirror.vertices.length !== n) {
    throw new PaintError('bad-length', `mirror table of ${settings.mirror.vertices.length} vertices for ${n}`);
  }
  return {
    weights,
    before: current ? copySkin(current) : skinFromPaintable(weights),
    live: current ? copySkin(current) : skinFromPaintable(weights),
    settings: {
      joint: settings.joint,
      locks: settings.locks ?? null,
      autoNormalize: settings.autoNormalize ?? true,
      mirror: settings.mirror ?? null,
      filter: settings.filter ?? null,
    },
    first: n,
    end: 0,
    hits: new Int32Array(n),
    hitDistance2: new Float32Array(n),
    opVertex: new Int32Array(2 * n),
    opJoint: new Int32Array(2 * n),
    opTarget: new Float64Array(2 * n),
    stamp: new Uint32Array(n),
    changed: new Int32Array(n),
    dabCount: 0,
    smoothJoints: new Uint16Array(0),
    smoothWeights: new Float32Array(0),
    smoothCounts: new Uint8Array(0),
    smoothScratch: createSmoothScratch(),
  };
}

/**
 * One dab of `brush` centred at `centre` (a point on `surface`): finds the vertices within the radius,
 * changes the active joint's weight on each (and on the mirrored twins), and writes the changed vertices
 * into `stroke.live`. All targets are computed before any weight changes, so Smooth is one Jacobi step
 * (see smooth.ts: Smooth moves the vertex's whole weight vector, Draw only the active joint's weight).
 */
export function dab(stroke: PaintStroke, surface: PaintSurface, brush: Brush, centre: ArrayLike<number>): DabResult {
  const { weights, settings, hits, hitDistance2, opVertex, opJoint, opTarget, stamp, changed } = stroke;
  if (surface.positions.length !== 3 * weights.vertexCount) {
    throw new PaintError(
      'bad-length',
      `surface of ${surface.positions.length / 3} vertices for weights of ${weights.vertexCount}`,
    );
  }
  const adjacency = surface.adjacency;
  if (brush.tool === 'smooth' && adjacency === null)
    throw new PaintError('no-adjacency', 'the Smooth brush needs a surface built with adjacency');
  const { joint, locks, autoNormalize, mirror, filter } = settings;
  const mask = filter instanceof Uint8Array ? filter : null;
  const accept = typeof filter === 'function' ? filter : null;
  const radius = brush.radius;
  const count =
    radius > 0 ? queryVertexGrid(surface.grid, centre[0], centre[1], centre[2], radius, hits, hitDistance2) : 0;
  const inverseRadius = 1 / radius;
  const mirrorJoint = mirror && joint < mirror.joints.length ? mirror.joints[joint] : joint;

  // 1. Targets, from the weights before this dab.
  const smooth = brush.tool === 'smooth';
  if (smooth && stroke.smoothCounts.length < count * 2) growSmooth(stroke, count * 2);
  let ops = 0;
  for (let i = 0; i < count; i++) {
    const v = hits[i];
    if ((mask !== null && !mask[v]) || (accept !== null && !accept(v))) continue;
    const f = brush.strength * falloffAt(brush.falloff, Math.sqrt(hitDistance2[i]) * inverseRadius);
    if (!(f > 0)) continue;
    const twin = mirror ? mirror.vertices[v] : -1;
    if (smooth) {
      // The whole weight vector is smoothed, so the twin needs no joint mapping.
      opVertex[ops] = v;
      stroke.smoothCounts[ops] = smoothedVertex(
        weights,
        v,
        adjacency!,
        f,
        locks,
        stroke.smoothScratch,
        stroke.smoothJoints,
        stroke.smoothWeights,
        ops * weights.limit,
      );
      ops++;
      if (twin >= 0 && twin !== v) {
        opVertex[ops] = twin;
        stroke.smoothCounts[ops] = smoothedVertex(
          weights,
          twin,
          adjacency!,
          f,
          locks,
          stroke.smoothScratch,
          stroke.smoothJoints,
          stroke.smoothWeights,
          ops * weights.limit,
        );
        ops++;
      }
      continue;
    }
    opVertex[ops] = v;
    opJoint[ops] = joint;
    opTarget[ops++] = target(weights, brush, v, joint, f);
    if (twin >= 0 && (twin !== v || mirrorJoint !== joint)) {
      opVertex[ops] = twin;
      opJoint[ops] = mirrorJoint;
      opTarget[ops++] = target(weights, brush, twin, mirrorJoint, f);
    }
  }

  // 2. Apply, collecting each changed vertex once.
  const id = ++stroke.dabCount;
  let changedCount = 0;
  let first = weights.vertexCount;
  let end = 0;
  for (let k = 0; k < ops; k++) {
    const v = opVertex[k];
    const changedNow = smooth
      ? storeVertex(weights, v, stroke.smoothJoints, stroke.smoothWeights, k * weights.limit, stroke.smoothCounts[k])
      : setJointWeight(weights, v, opJoint[k], opTarget[k], locks, autoNormalize);
    if (!changedNow || stamp[v] === id) continue;
    stamp[v] = id;
    changed[changedCount++] = v;
    if (v < first) first = v;
    if (v >= end) end = v + 1;
  }

  // 3. The GPU's copy of the changed vertices.
  for (let k = 0; k < changedCount; k++) writeVertex(weights, changed[k], stroke.live);
  if (first < stroke.first) stroke.first = first;
  if (end > stroke.end) stroke.end = end;
  if (changedCount === 0) first = end = 0;
  return { vertices: changed.subarray(0, changedCount), first, end };
}

/** Draw's new weight of `joint` on v for a dab of strength × falloff `f`. */
function target(weights: PaintableWeights, brush: Brush, v: number, joint: number, f: number): number {
  const current = jointWeight(weights, v, joint);
  if (brush.blend === 'mix') return current + (brush.weight - current) * f;
  if (brush.blend === 'add') return current + brush.weight * f;
  return current - brush.weight * f;
}

function growSmooth(stroke: PaintStroke, ops: number): void {
  const size = Math.min(Math.max(ops, 2 * stroke.smoothCounts.length), 2 * stroke.weights.vertexCount);
  stroke.smoothJoints = new Uint16Array(size * stroke.weights.limit);
  stroke.smoothWeights = new Float32Array(size * stroke.weights.limit);
  stroke.smoothCounts = new Uint8Array(size);
}

/**
 * Ends the stroke: the weights before it and after it, each in new arrays (one undo step); `after`
 * differs from `before` only at the vertices the stroke changed.
 */
export function endStroke(stroke: PaintStroke): StrokeResult {
  const empty = stroke.first >= stroke.end;
  return {
    before: stroke.before,
    after: copySkin(stroke.live),
    first: empty ? 0 : stroke.first,
    end: empty ? 0 : stroke.end,
  };
}
