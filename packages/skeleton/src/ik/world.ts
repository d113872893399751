// What every IK solver shares: the world matrix of one bone from its parent's and its local TRS (the step of
// Pose.computeWorld, for the few bones a solve changes), the bones below a bone, and writing a solved local
// rotation back into the pose. Everything here works on preallocated scratch: safe per frame.
import { mat4 } from 'gl-matrix';
import type { SkeletonLayout } from '../rig/layout';
import type { Pose } from '../pose/pose';

/** How a solve ended. A solve never writes NaN into the pose: with bad input it leaves the pose as it was. */
export type IkStatus = 'reached' | 'out-of-reach' | 'unchanged';

const local = new Float64Array(16);
const t = new Float64Array(3);
const r = new Float64Array(4);
const s = new Float64Array(3);

/** The parent's world matrix of `bone` (the pose's instance root for a root bone). */
export function parentWorld(pose: Pose, bone: number): Float32Array {
  const parent = pose.layout.parents[bone];
  return parent < 0 ? pose.root : pose.worldViews[parent];
}

/** out = parentMatrix · local TRS of `bone` in `pose`, its rotation read from `q` at `o` if given. */
export function composeWorld(
  out: Float64Array | Float32Array,
  parentMatrix: ArrayLike<number>,
  pose: Pose,
  bone: number,
  q: ArrayLike<number> = pose.rotations,
  o = 4 * bone,
): void {
  const { translations: T, scales: S } = pose;
  t[0] = T[3 * bone];
  t[1] = T[3 * bone + 1];
  t[2] = T[3 * bone + 2];
  r[0] = q[o];
  r[1] = q[o + 1];
  r[2] = q[o + 2];
  r[3] = q[o + 3];
  s[0] = S[3 * bone];
  s[1] = S[3 * bone + 1];
  s[2] = S[3 * bone + 2];
  mat4.fromRotationTranslationScale(local, r, t, s);
  mat4.multiply(out, parentMatrix as Float64Array, local);
}

/** Recomputes the pose's world matrices of `bones` (parents first), exactly as Pose.computeWorld does. */
export function refreshWorld(pose: Pose, bones: Int32Array): void {
  for (let k = 0; k < bones.length; k++) {
    const bone = bones[k];
    composeWorld(pose.worldViews[bone], parentWorld(pose, bone), pose, bone);
  }
  // Caches of world-derived data (skin matrices) refresh on a version change.
  pose.version++;
}

/** `bone` and every bone below it, parents first (bones are stored parents first, so one forward scan). */
export function subtreeOf(layout: SkeletonLayout, bone: number): Int32Array {
  const inside = new Uint8Array(layout.count);
  inside[bone] = 1;
  const out: number[] = [bone];
  for (let i = bone + 1; i < layout.count; i++) {
    const parent = layout.parents[i];
    if (parent >= 0 && inside[parent]) {
      inside[i] = 1;
      out.push(i);
    }
  }
  return Int32Array.from(out);
}

/**
 * Writes a solved local rotation (any scale, unnormalized) into the pose, on the same hemisphere as the
 * rotation it replaces so that keys baked frame after frame interpolate the short way. Returns false and
 * writes nothing if the rotation is not finite or has no length.
 */
export function writeRotation(pose: Pose, bone: number, q: ArrayLike<number>): boolean {
  const R = pose.rotations;
  const o = 4 * bone;
  let n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(n > 1e-12) || !Number.isFinite(n)) return false;
  if (q[0] * R[o] + q[1] * R[o + 1] + q[2] * R[o + 2] + q[3] * R[o + 3] < 0) n = -n;
  R[o] = q[0] / n;
  R[o + 1] = q[1] / n;
  R[o + 2] = q[2] / n;
  R[o + 3] = q[3] / n;
  return true;
}
