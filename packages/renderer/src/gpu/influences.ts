// How many weight slots a primitive's data really uses, so the skinning shader reads only those: most glTF
// characters put 4 slots in the file but weigh 1 or 2 of them on most meshes, and a slot of weight exactly 0 adds
// exactly 0 to the blend, so leaving it out draws the same picture.
import type { SkinWeights } from '@bonework/skeleton';

export type InfluenceCount = 1 | 2 | 4 | 8;

/**
 * The smallest of 1, 2, 4 and 8 covering every slot with a non-zero weight (NaN counts as used) among vertices
 * [first, first + count), at least 1. Slots, not sorted weights: a vertex weighing only its third slot needs 4.
 */
export function usedInfluences(skin: SkinWeights, first = 0, count?: number): InfluenceCount {
  const k = skin.influences;
  const weights = skin.weights;
  const end = Math.min(weights.length, k * (first + (count ?? Math.floor(weights.length / k) - first)));
  let highest = 0;
  for (let i = k * first; i < end; i += k) {
    // Only slots above the highest found so far can raise it.
    for (let s = k - 1; s > highest; s--) {
      if (weights[i + s] !== 0) {
        highest = s;
        break;
      }
    }
    if (highest === k - 1) break;
  }
  return highest === 0 ? 1 : highest === 1 ? 2 : highest <= 3 ? 4 : 8;
}
