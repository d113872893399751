// Turning one bone so that its child's joint lies along a world direction: the step of every chain solver.
import { quat, vec3 } from 'gl-matrix';
import type { Pose } from '../pose/pose';
import { normalizeSafe, quatFromTo, solveLinear } from './rotation';

const own = new Float64Array(3);
const wanted = new Float64Array(3);
const swing = new Float64Array(4);
const spare = new Float64Array(3);
const current = new Float64Array(4);

/**
 * The direction, in `bone`'s own frame before its rotation, from its joint to the joint of `child`
 * (the child's translation through the bone's scale), unit; false for a zero-length bone.
 */
export function boneDirection(out: Float64Array, pose: Pose, bone: number, child: number): boolean {
  const T = pose.translations,
    S = pose.scales;
  out[0] = S[3 * bone] * T[3 * child];
  out[1] = S[3 * bone + 1] * T[3 * child + 1];
  out[2] = S[3 * bone + 2] * T[3 * child + 2];
  return normalizeSafe(out);
}

/**
 * The local rotation (to `out`) nearest `rotation` (at offset `o`) that points `bone` at world direction `dir`,
 * `parentMatrix` being its parent's world matrix. Exact in direction under any invertible parent matrix:
 * the direction is pulled back through the parent's linear part rather than its rotation alone.
 * False (out untouched) for a zero-length bone, a singular parent or a zero direction.
 */
export function aimRotation(
  out: Float64Array,
  parentMatrix: ArrayLike<number>,
  pose: Pose,
  bone: number,
  child: number,
  dir: ArrayLike<number>,
  rotation: ArrayLike<number> = pose.rotations,
  o = 4 * bone,
): boolean {
  if (!boneDirection(own, pose, bone, child)) return false;
  if (!solveLinear(wanted, parentMatrix, dir) || !normalizeSafe(wanted)) return false;
  quat.set(current, rotation[o], rotation[o + 1], rotation[o + 2], rotation[o + 3]);
  quat.normalize(current, current);
  vec3.transformQuat(own, own, current);
  quatFromTo(swing, own, wanted, spare);
  quat.multiply(out, swing, current);
  return true;
}
