// The math of Blender-style modal G/R/S on a pose bone: a mouse delta becomes a new local transform.
// Grab moves in the view plane, Rotate turns about the view axis, Scale scales uniformly.
import { mat4, quat, vec3 } from 'gl-matrix';
import type { Quat, Transform, Vec3 } from '@bonework/skeleton';

export type PoseDragKind = 'grab' | 'rotate' | 'scale';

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
  if (kind === 'scale') {
    const f = Math.exp(dx * 0.01);
    return { ...start, scale: start.scale.map((s) => s * f) as Vec3 };
  }
  const inverseParent = mat4.invert(mat4.create(), parentWorld as mat4) ?? mat4.create();
  if (kind === 'grab') {
    const world = vec3.fromValues(
      (v[0] * dx - v[1] * dy) * basis.worldPerPixel,
      (v[4] * dx - v[5] * dy) * basis.worldPerPixel,
      (v[8] * dx - v[9] * dy) * basis.worldPerPixel,
    );
    const local = vec3.transformMat4(vec3.create(), world, inverseParent);
    const origin = vec3.transformMat4(vec3.create(), [0, 0, 0], inverseParent);
    const t = start.translation;
    return {
      ...start,
      translation: [t[0] + local[0] - origin[0], t[1] + local[1] - origin[1], t[2] + local[2] - origin[2]],
    };
  }
  // Rotate about the view axis (towards the viewer), expressed in the parent's space.
  const axisWorld = vec3.fromValues(v[2], v[6], v[10]);
  const axis = vec3.transformMat4(vec3.create(), axisWorld, inverseParent);
  vec3.sub(axis, axis, vec3.transformMat4(vec3.create(), [0, 0, 0], inverseParent));
  vec3.normalize(axis, axis);
  const turn = quat.setAxisAngle(quat.create(), axis, -dx * 0.01);
  const r = quat.multiply(quat.create(), turn, start.rotation);
  quat.normalize(r, r);
  return { ...start, rotation: [r[0], r[1], r[2], r[3]] as Quat };
}
