// Weight Paint mode's questions of the viewport, shared by its tools (tools/paintMode.ts, paintStroke.ts,
// brushAdjust.ts, inspectVertex.ts, sampleWeight.ts): which mesh a hit paints, the brush in world units at a depth,
// and the paint surface and X-mirror tables, kept between strokes (they do not depend on the pose).
import {
  buildPaintMirror,
  buildPaintSurface,
  reposeSurface,
  type Brush,
  type PaintMirror,
  type PaintSurface,
  type Primitive,
} from '@bonework/skeleton';
import type { PaintTarget } from '../commands/paintCommands';
import type { ViewportSession } from '../tools/viewportSession';
import { clampUnit } from './paintSettings';

/** The last surface built, kept for its adjacency (it does not depend on the pose). */
let surfaceCache: { positions: Float32Array; surface: PaintSurface } | null = null;

export function surfaceFor(primitive: Primitive, posed: Float32Array): PaintSurface {
  if (surfaceCache?.positions === primitive.positions) return reposeSurface(surfaceCache.surface, posed);
  const surface = buildPaintSurface(posed, primitive.indices);
  surfaceCache = { positions: primitive.positions, surface };
  return surface;
}

/** The last X-mirror tables built (rest positions and joint names only). */
let mirrorCache: { positions: Float32Array; joints: readonly string[]; mirror: PaintMirror } | null = null;

export function mirrorFor(positions: Float32Array, joints: readonly string[]): PaintMirror {
  if (mirrorCache?.positions !== positions || mirrorCache.joints !== joints)
    mirrorCache = { positions, joints, mirror: buildPaintMirror(positions, joints) };
  return mirrorCache.mirror;
}

/** The target of a mesh hit, if its instance is skinned by a skin that holds the active bone. */
export function targetOf(session: ViewportSession, instance: number, primitive: number): PaintTarget | null {
  const rig = session.deps.store.getState().edit.rig;
  const inst = rig.instances[instance];
  if (!inst || inst.skin < 0 || !rig.meshes[inst.mesh].primitives[primitive]?.skin) return null;
  return { instance, mesh: inst.mesh, primitive };
}

/** The brush of the settings at `distance` from the eye; `invert` (Ctrl) swaps Add and Subtract. */
/** What the pointer adds to the brush: Ctrl's invert, a pen's pressure (1: a mouse or finger) and eraser end. */
export interface BrushInput {
  readonly invert: boolean;
  readonly pressure: number;
  readonly eraser: boolean;
}

export function brushAt(session: ViewportSession, distance: number, input: BrushInput): Brush {
  const p = session.deps.paint.getState();
  const inverted = input.invert && p.blend !== 'mix' ? (p.blend === 'add' ? 'subtract' : 'add') : p.blend;
  const pressure = clampUnit(input.pressure);
  return {
    tool: p.tool === 'smooth' ? 'smooth' : 'draw',
    blend: input.eraser ? 'subtract' : inverted,
    weight: p.weight,
    radius: p.radiusPx * session.worldPerPixel(distance) * (p.penPressure === 'radius' ? pressure : 1),
    strength: p.strength * (p.penPressure === 'strength' ? pressure : 1),
    falloff: p.falloff,
  };
}

const BIND_WHERE = 'Automatic weights, under Bind in the Properties panel';
export const NOTHING_BOUND = `Nothing is bound yet, so there are no weights to paint: add bones in Edit mode, then bind (${BIND_WHERE})`;
export const unboundMessage = (name: string) => `"${name}" has no weights to paint yet: bind it first (${BIND_WHERE})`;
