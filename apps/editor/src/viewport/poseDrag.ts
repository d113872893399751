// A mouse delta as a new local transform, for a drag that has no pivot on screen: grab moves in the view plane,
// rotate turns about the view axis (0.01 rad per pixel), scale scales uniformly. The keyboard's G / R / S are
// Blender's instead (tools/modalTransform.ts); both apply their result with tools/transformMath.ts.
import type { Transform } from '@bonework/skeleton';
import { applyGrab, applyRotate, applyScale, type TransformKind } from '../tools/transformMath';

export type PoseDragKind = TransformKind;

export interface ViewBasis {
  /** The camera's view matrix (its rows are the right, up and back axes in world space). */
  readonly view: ArrayLike<number>;
  /** World units per CSS pixel at the bone's depth. */
  readonly worldPerPixel: number;
}

/**
 * The local transform of a bone after dragging by (dx, dy) CSS pixels from `start`.
 * `parentWorld` is the parent's world matrix (identity for a root) in the current pose.
 */
export function dragTransform(
  kind: PoseDragKind,
  start: Transform,
  parentWorld: ArrayLike<number>,
  basis: ViewBasis,
  dx: number,
  dy: number,
): Transform {
  const v = basis.view;
  if (kind === 'scale') return applyScale(start, Math.exp(dx * 0.01));
  if (kind === 'grab') {
    const w = basis.worldPerPixel;
    return applyGrab(
      start,
      parentWorld,
      [0, 1, 2].map((k) => (v[4 * k] * dx - v[4 * k + 1] * dy) * w),
    );
  }
  return applyRotate(start, parentWorld, [v[2], v[6], v[10]], -dx * 0.01);
}
