// Blending two poses of one skeleton, bone by bone; the crossfade of the player is built on it.
import type { PoseChannels } from './binding';
import { slerpBetween } from './interpolate';

/**
 * out = blend of a and b with `weight` of b (0 gives a, 1 gives b): translations, scales and morph
 * weights lerp, rotations slerp along the shorter arc. All three share one layout; `out` may be a
 * or b. Morph weights are blended for the bones `out` has them for (taken from whichever of a and b
 * has them when only one does). Allocates nothing.
 */
export function blendPoses(a: PoseChannels, b: PoseChannels, weight: number, out: PoseChannels): void {
  lerpArray(a.translations, b.translations, weight, out.translations);
  lerpArray(a.scales, b.scales, weight, out.scales);
  const ra = a.rotations,
    rb = b.rotations,
    ro = out.rotations;
  for (let o = 0; o < ro.length; o += 4) slerpBetween(ra, o, rb, o, weight, ro, o); // along the shorter arc
  if (out.morphWeights.size > 0) blendMorphWeights(a, b, weight, out);
}

function blendMorphWeights(a: PoseChannels, b: PoseChannels, weight: number, out: PoseChannels): void {
  for (const [bone, weights] of out.morphWeights) {
    const wa = a.morphWeights.get(bone);
    const wb = b.morphWeights.get(bone);
    if (wa && wb) lerpArray(wa, wb, weight, weights);
    else if (wa || wb) copyArray((wa ?? wb)!, weights);
  }
}

function lerpArray(a: Float32Array, b: Float32Array, weight: number, out: Float32Array): void {
  const n = Math.min(a.length, b.length, out.length);
  for (let i = 0; i < n; i++) out[i] = a[i] + (b[i] - a[i]) * weight;
}

function copyArray(from: Float32Array, to: Float32Array): void {
  const n = Math.min(from.length, to.length);
  for (let i = 0; i < n; i++) to[i] = from[i];
}

/** Copies every channel of `from` into `to` (same layout; morph weights where both have them). */
export function copyPose(from: PoseChannels, to: PoseChannels): void {
  to.translations.set(from.translations);
  to.rotations.set(from.rotations);
  to.scales.set(from.scales);
  if (to.morphWeights.size === 0) return; // skip the Map iterator, the common case
  for (const [bone, weights] of to.morphWeights) {
    const source = from.morphWeights.get(bone);
    if (source) copyArray(source, weights);
  }
}
