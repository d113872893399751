// The strongest influences per vertex (4, or 8 under the document's limit of 8), gathered bone by bone, then
// normalized into SkinWeights.
import type { SkinWeights } from '../mesh/mesh.types';

/** Per vertex, the `slots` largest (joint, weight) pairs offered so far; weights start at 0. */
export interface TopInfluences {
  readonly slots: 4 | 8;
  readonly joints: Uint16Array;
  readonly weights: Float32Array;
}

export function createTopInfluences(vertexCount: number, slots: 4 | 8 = 4): TopInfluences {
  return { slots, joints: new Uint16Array(slots * vertexCount), weights: new Float32Array(slots * vertexCount) };
}

/** Offers weight w of joint j to vertex v; kept when larger than the smallest of its slots. */
export function offerInfluence(top: TopInfluences, v: number, j: number, w: number): void {
  const SLOTS = top.slots;
  const o = SLOTS * v;
  const weights = top.weights;
  let slot = o;
  for (let k = o + 1; k < o + SLOTS; k++) if (weights[k] < weights[slot]) slot = k;
  if (w > weights[slot]) {
    weights[slot] = w;
    top.joints[slot] = j;
  }
}

/**
 * Turns gathered influences into valid skin weights for the original vertices (`remap`: original →
 * gathered index): negatives and non-finite values are dropped, then influences below `minWeight` of the
 * vertex total, the rest renormalized to sum 1 and sorted strongest first. A vertex left with nothing
 * gets weight 1 on `fallback[v]` (its nearest bone).
 */
export function finishInfluences(
  top: TopInfluences,
  remap: Uint32Array | null,
  vertexCount: number,
  minWeight: number,
  fallback: ArrayLike<number>,
): SkinWeights {
  const SLOTS = top.slots;
  const joints = new Uint16Array(SLOTS * vertexCount);
  const weights = new Float32Array(SLOTS * vertexCount);
  const gathered = remap ? top.joints.length / SLOTS : vertexCount;
  const gJ = new Uint16Array(SLOTS * gathered);
  const gW = new Float32Array(SLOTS * gathered);
  const w = new Float64Array(SLOTS);
  const jj = new Uint16Array(SLOTS);
  for (let g = 0; g < gathered; g++) {
    const o = SLOTS * g;
    let sum = 0;
    for (let k = 0; k < SLOTS; k++) {
      const x = top.weights[o + k];
      w[k] = x > 0 && Number.isFinite(x) ? x : 0;
      jj[k] = top.joints[o + k];
      sum += w[k];
    }
    let kept = 0;
    if (sum > 0) {
      for (let k = 0; k < SLOTS; k++) if (w[k] < minWeight * sum) w[k] = 0;
      sum = 0;
      for (let k = 0; k < SLOTS; k++) sum += w[k];
      // Strongest first (insertion sort of four or eight).
      for (let i = 1; i < SLOTS; i++) {
        const x = w[i],
          j = jj[i];
        let k = i - 1;
        while (k >= 0 && w[k] < x) {
          w[k + 1] = w[k];
          jj[k + 1] = jj[k];
          k--;
        }
        w[k + 1] = x;
        jj[k + 1] = j;
      }
      for (let k = 0; k < SLOTS; k++) {
        if (w[k] > 0) {
          gJ[o + kept] = jj[k];
          gW[o + kept] = w[k] / sum;
          kept++;
        }
      }
      // Float32 rounding can leave the sum a hair off 1: give the difference to the strongest.
      let s = 0;
      for (let k = 0; k < kept; k++) s += gW[o + k];
      if (kept) gW[o] += 1 - s;
    }
    if (!kept) {
      gJ[o] = fallback[g];
      gW[o] = 1;
    }
  }
  for (let v = 0; v < vertexCount; v++) {
    const g = remap ? remap[v] : v;
    for (let k = 0; k < SLOTS; k++) {
      joints[SLOTS * v + k] = gJ[SLOTS * g + k];
      weights[SLOTS * v + k] = gW[SLOTS * g + k];
    }
  }
  return { influences: SLOTS, joints, weights };
}
