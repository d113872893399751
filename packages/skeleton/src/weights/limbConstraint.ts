// The anatomical constraint of the automatic bind: a vertex is moved only by its own limb and the limbs that meet it
// (bleed.ts's borders). Why: where two limbs touch (the thighs, a hand resting on the hip, an arm hanging against
// the torso, a sleeve over the chest) the distances through the solid cross the contact, and the far limb's share
// there is a few per cent to a third: enough to drag the skin when that limb moves. The strongest bone decides
// the limb: on the messy character it is the limb the vertex was built from on 99 % of the vertices
// (weights.limbConstraint.test.ts), while the secondary weights are what bleeds.
// Bone heat is held only to the pairs no rig blends (see LimbPairs): on the Khronos characters the artists blend
// an arm with the spine below the chest, which the measure calls bleed, and heat's weights there are what keeps
// its deformation close to theirs (held to every limb, RiggedFigure's max deformation error rose from 1.36 to
// 2.29 % and CesiumMan's from 3.23 to 4.41 %; held to the pairs that never blend, the four are unchanged).
import type { SkinWeights } from '../mesh/mesh.types';
import { limbsBorder, type Limb } from './bleed';

/**
 * Which foreign limbs go: `all` (the voxel bind), or `apart` (bone heat): those no rig blends, where a leg is one
 * of the two (a leg shares weight with the pelvis alone), an arm on the other arm, and an arm and the head. What
 * is left, an arm and the spine below the chest, artists blend too (see the note at the top).
 */
export type LimbPairs = 'all' | 'apart';

const isLeg = (l: Limb) => l === 'leftLeg' || l === 'rightLeg';
const isArm = (l: Limb) => l === 'leftArm' || l === 'rightArm';
const apart = (a: Limb, b: Limb) =>
  isLeg(a) || isLeg(b) || (isArm(a) && isArm(b)) || (isArm(a) && b === 'head') || (a === 'head' && isArm(b));

/**
 * `weights` (joint-indexed, `limbs[j]` the limb of joint j) with every influence of a limb that neither is nor
 * borders the vertex's own limb (the limb of its strongest joint of known limb; of the pairs `pairs` names) removed, the rest renormalized and
 * kept strongest first. Joints of unknown limb (an armature root) stay; a vertex with no known limb is unchanged.
 * Returns `weights` itself when nothing is removed.
 */
export function keepToOwnLimb(
  weights: SkinWeights,
  limbs: readonly (Limb | null)[],
  pairs: LimbPairs = 'all',
): SkinWeights {
  const removes = pairs === 'all' ? () => true : apart;
  const k = weights.influences;
  const n = weights.joints.length / k;
  let out: SkinWeights | null = null;
  for (let v = 0; v < n; v++) {
    const o = k * v;
    let own: Limb | null = null;
    let best = 0;
    for (let s = o; s < o + k; s++) {
      const limb = limbs[weights.joints[s]] ?? null;
      if (limb !== null && weights.weights[s] > best) {
        best = weights.weights[s];
        own = limb;
      }
    }
    if (own === null) continue;
    let foreign = false;
    for (let s = o; s < o + k; s++) {
      const limb = limbs[weights.joints[s]] ?? null;
      if (weights.weights[s] > 0 && limb !== null && !limbsBorder(limb, own) && removes(own, limb)) foreign = true;
    }
    if (!foreign) continue;
    out ??= { influences: weights.influences, joints: weights.joints.slice(), weights: weights.weights.slice() };
    let kept = 0;
    let sum = 0;
    for (let s = o; s < o + k; s++) {
      const limb = limbs[weights.joints[s]] ?? null;
      const w = weights.weights[s];
      if (!(w > 0) || (limb !== null && !limbsBorder(limb, own) && removes(own, limb))) continue;
      out.joints[o + kept] = weights.joints[s];
      out.weights[o + kept] = w;
      sum += w;
      kept++;
    }
    // The own limb's strongest weight is kept, so sum > 0; the slots keep their order, strongest first.
    let total = 0;
    for (let s = o; s < o + k; s++) {
      if (s < o + kept) {
        out.weights[s] /= sum;
        total += out.weights[s];
      } else {
        out.joints[s] = 0;
        out.weights[s] = 0;
      }
    }
    out.weights[o] += 1 - total; // float32 rounding: the strongest takes the difference, as finishInfluences does
  }
  return out ?? weights;
}
