// Whether a rig stands on two legs or four, as the role finder sees it: it reads a quadruped's fore legs as
// arms when they hang from the chest in mirror pairs, so a rig whose "hands" reach down to the ground as its
// feet do walks on them. Where the fore legs are not read as arms (they hang well forward of where a
// humanoid's shoulders would be, as the Fox's do), a second bone bearing a pair of legs says the same: chains
// from the body's height down to the ground, hanging from a bone other than the hips. Used to offer the
// matching starter library.
import type { Skeleton } from '../rig/skeleton.types';
import { humanoidRoles, restPositions } from './boneMap';

export type BodyPlan = 'humanoid' | 'quadruped';

/** 'quadruped' when the rig has fore legs beside its hind legs (see above); otherwise 'humanoid'. */
export function bodyPlan(skeleton: Skeleton): BodyPlan {
  const roles = humanoidRoles(skeleton);
  const at = restPositions(skeleton);
  const n = skeleton.bones.length;
  const y = (bone: number) => at[3 * bone + 1];
  let ground = Infinity;
  for (let i = 0; i < n; i++) ground = Math.min(ground, y(i));
  const hips = roles.get('hips')?.bone;
  if (hips === undefined || !(y(hips) - ground > 0)) return 'humanoid';
  const height = y(hips) - ground;
  /** Near the ground as a foot is: within a quarter of the hips' height. */
  const low = (v: number) => v - ground < 0.25 * height;
  const hand = (role: string) => roles.get(role)?.bone;
  const [left, right] = [hand('leftHand'), hand('rightHand')];
  if (left !== undefined && right !== undefined && low(y(left)) && low(y(right))) return 'quadruped';
  // Legs are chains that start at the body's height (half the hips' or more) and end near the ground.
  const lowest = Float64Array.from({ length: n }, (_, i) => y(i));
  for (let i = n - 1; i >= 0; i--) {
    const p = skeleton.bones[i].parent;
    if (p >= 0) lowest[p] = Math.min(lowest[p], lowest[i]);
  }
  const legsOf = new Map<number, number[]>();
  skeleton.bones.forEach((bone, i) => {
    if (bone.parent < 0 || !low(lowest[i]) || low(y(i)) || y(i) - ground < 0.5 * height) return;
    legsOf.set(bone.parent, [...(legsOf.get(bone.parent) ?? []), i]);
  });
  const sideOf = (bone: number, from: number) => Math.sign(at[3 * bone] - at[3 * from]);
  for (const [bearer, legs] of legsOf) {
    if (bearer === hips || legs.length < 2) continue;
    const sides = new Set(legs.map((leg) => sideOf(leg, bearer)));
    if (sides.has(1) && sides.has(-1)) return 'quadruped';
  }
  return 'humanoid';
}
