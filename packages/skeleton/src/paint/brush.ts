// Brush settings, falloff curves, and the surface a brush paints on.
import { buildAdjacency, type VertexAdjacency } from './adjacency';
import { buildVertexGrid, type VertexGrid } from './grid';
import { PaintError } from './errors';

export type Falloff = 'smooth' | 'linear' | 'constant';
export type BlendMode = 'mix' | 'add' | 'subtract';

export interface Brush {
  /**
   * Draw changes the active joint's weight towards/by `weight`; Smooth pulls the vertex's whole weight
   * vector towards its neighbours' mean (always renormalized, see smooth.ts).
   */
  readonly tool: 'draw' | 'smooth';
  readonly blend: BlendMode;
  /** Draw's weight: the target of Mix, the amount of Add and Subtract (0..1). */
  readonly weight: number;
  /** World units (the UI converts its screen-pixel radius at the cursor's depth). */
  readonly radius: number;
  /** 0..1: the share of the full change a dab makes at the centre. */
  readonly strength: number;
  readonly falloff: Falloff;
}

export const defaultBrush: Brush = {
  tool: 'draw',
  blend: 'mix',
  weight: 1,
  radius: 0.1,
  strength: 0.5,
  falloff: 'smooth',
};

/**
 * The falloff at distance `d` from the centre as a fraction of the radius (0..1):
 * smooth 1 − 3d² + 2d³ (Blender's Smooth curve), linear 1 − d, constant 1; 0 beyond the radius.
 */
export function falloffAt(falloff: Falloff, d: number): number {
  if (d > 1) return 0;
  if (falloff === 'constant') return 1;
  if (falloff === 'linear') return 1 - d;
  return 1 - d * d * (3 - 2 * d);
}

/**
 * Which vertices a brush may touch: a mask (non-zero = paintable, e.g. front-facing computed once per
 * view), a predicate, or null for all ("through the mesh").
 */
export type VertexFilter = Uint8Array | ((vertex: number) => boolean) | null;

/**
 * A mask of the vertices whose normal faces the eye: dot(n, eye − p) > 0. Pass `out` to reuse a mask
 * between frames.
 */
export function frontFacingMask(
  positions: Float32Array,
  normals: Float32Array,
  eye: ArrayLike<number>,
  out?: Uint8Array,
): Uint8Array {
  const n = positions.length / 3;
  const mask = out ?? new Uint8Array(n);
  const ex = eye[0],
    ey = eye[1],
    ez = eye[2];
  for (let v = 0, i = 0; v < n; v++, i += 3) {
    const d =
      normals[i] * (ex - positions[i]) +
      normals[i + 1] * (ey - positions[i + 1]) +
      normals[i + 2] * (ez - positions[i + 2]);
    mask[v] = d > 0 ? 1 : 0;
  }
  return mask;
}

/**
 * What a brush paints on: the positions (rest or posed, the caller's choice) in a grid, and the
 * adjacency for Smooth (null if the mesh will not be smoothed). The adjacency does not depend on the
 * pose: on a new pose, `reposeSurface` rebuilds only the grid.
 */
export interface PaintSurface {
  readonly positions: Float32Array;
  readonly grid: VertexGrid;
  readonly adjacency: VertexAdjacency | null;
}

export interface SurfaceOptions {
  /** Grid cell size, best near the usual brush radius (default: from the mesh's size and vertex count). */
  readonly cellSize?: number;
  /** Skip the adjacency (no Smooth). */
  readonly withoutAdjacency?: boolean;
}

export function buildPaintSurface(
  positions: Float32Array,
  indices: Uint32Array | null,
  options: SurfaceOptions = {},
): PaintSurface {
  return {
    positions,
    grid: buildVertexGrid(positions, options.cellSize),
    adjacency: options.withoutAdjacency ? null : buildAdjacency(positions, indices),
  };
}

/** The surface at new positions of the same mesh (same adjacency, new grid). */
export function reposeSurface(surface: PaintSurface, positions: Float32Array, cellSize?: number): PaintSurface {
  if (positions.length !== surface.positions.length) {
    throw new PaintError(
      'bad-length',
      `positions of ${positions.length / 3} vertices for a surface of ${surface.positions.length / 3}`,
    );
  }
  return {
    positions,
    grid: buildVertexGrid(positions, cellSize ?? surface.grid.cellSize),
    adjacency: surface.adjacency,
  };
}
