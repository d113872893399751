// The one weight edit every brush and the vertex inspector make: set one joint's weight on one
// vertex, keeping the influence limit, the locks and (with auto-normalize) the sum of 1.
import type { JointLocks, PaintableWeights } from './paintable';

/**
 * Sets `joint`'s weight on vertex v to `target` (clamped to 0..1) and returns whether the vertex changed.
 *
 * - A locked joint is never changed, whatever the call; locked weights of the vertex stay exact.
 * - A joint new to a full vertex replaces the smallest unlocked other influence (painting wins);
 *   when every other influence is locked, the joint cannot be added.
 * - With `autoNormalize`, the unlocked other weights are rescaled so that the vertex sums to 1. The
 *   painted weight is clamped to what the locked weights leave, and when no unlocked other weight is
 *   left to take up the rest, it is set to exactly that (so a lone influence stays 1, as in Blender).
 * - Influences that reach 0 are removed.
 */
export function setJointWeight(
  p: PaintableWeights,
  v: number,
  joint: number,
  target: number,
  locks: JointLocks,
  autoNormalize: boolean,
): boolean {
  if (locks !== null && locks[joint]) return false;
  const { joints, weights, limit } = p;
  const o = v * limit;
  let c = p.counts[v];
  let slot = -1;
  for (let s = 0; s < c; s++) {
    if (joints[o + s] === joint) {
      slot = s;
      break;
    }
  }
  const countBefore = c;
  const old = slot >= 0 ? weights[o + slot] : 0;
  let w: number = target > 1 ? 1 : target > 0 ? target : 0;
  if (slot < 0 && w === 0) return false;
  let othersChanged = false;

  if (slot < 0) {
    if (c < limit) slot = c++;
    else {
      // Drop the smallest unlocked other influence to make room.
      let min = -1;
      for (let s = 0; s < c; s++) {
        if (locks !== null && locks[joints[o + s]]) continue;
        if (min < 0 || weights[o + s] < weights[o + min]) min = s;
      }
      if (min < 0) return false;
      slot = min;
      othersChanged = true;
    }
    joints[o + slot] = joint;
    weights[o + slot] = 0;
  }

  if (autoNormalize) {
    let lockedSum = 0;
    let freeSum = 0;
    for (let s = 0; s < c; s++) {
      if (s === slot) continue;
      if (locks !== null && locks[joints[o + s]]) lockedSum += weights[o + s];
      else freeSum += weights[o + s];
    }
    const available = lockedSum < 1 ? 1 - lockedSum : 0;
    if (freeSum <= 0 || w > available) w = available;
    const scale = freeSum > 0 ? (available - w) / freeSum : 0;
    if (freeSum > 0 && scale !== 1) othersChanged = true;
    weights[o + slot] = w;
    for (let s = 0; s < c; s++) {
      if (s === slot || (locks !== null && locks[joints[o + s]])) continue;
      weights[o + s] *= scale;
    }
  } else {
    weights[o + slot] = w;
  }

  // Remove the influences that reached 0, keeping the used slots first.
  let kept = 0;
  for (let s = 0; s < c; s++) {
    if (weights[o + s] > 0) {
      if (kept !== s) {
        joints[o + kept] = joints[o + s];
        weights[o + kept] = weights[o + s];
      }
      kept++;
    }
  }
  for (let s = kept; s < c; s++) weights[o + s] = 0;
  p.counts[v] = kept;
  return othersChanged || kept !== countBefore || Math.fround(w) !== old;
}
