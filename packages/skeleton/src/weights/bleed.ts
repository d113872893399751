// The one measure of weight bleed (issue 19): a vertex bleeds when more than a threshold of its weight comes
// from a bone of a limb that is not its own and does not border it (the left leg on the right leg, an arm on a
// leg or on the torso below the chest, a hand on the hip it touches, hair pulled along by an arm). A vertex's
// own limb is the limb of its strongest bone. Limbs come from the humanoid roles the retargeting finds (names
// first, the skeleton's shape where names say nothing); a bone without a role takes its nearest ancestor's.
import type { SkinWeights } from '../mesh/mesh.types';
import { humanoidRoles } from '../retarget/boneMap';
import type { Skeleton } from '../rig/skeleton.types';

export const LIMBS = ['leftArm', 'rightArm', 'leftLeg', 'rightLeg', 'head', 'upperTorso', 'lowerTorso'] as const;
export type Limb = (typeof LIMBS)[number];

/**
 * Limbs that meet at a joint share weights there by right: the shoulder blends arm and chest, the hip
 * leg and pelvis, the neck head and chest, the waist the two halves of the torso. Every other pair is bleed.
 */
const BORDERS: ReadonlyArray<readonly [Limb, Limb]> = [
  ['leftArm', 'upperTorso'],
  ['rightArm', 'upperTorso'],
  ['leftLeg', 'lowerTorso'],
  ['rightLeg', 'lowerTorso'],
  ['head', 'upperTorso'],
  ['upperTorso', 'lowerTorso'],
];

/** Whether weights of limb `a` on a vertex of limb `b` (or the other way) are normal, not bleed. */
export function limbsBorder(a: Limb, b: Limb): boolean {
  return a === b || BORDERS.some(([x, y]) => (x === a && y === b) || (x === b && y === a));
}

/** The limb of a humanoid role, or null for a role that is none of them. */
function limbOfRole(role: string): Limb | null {
  if (role === 'hips' || role === 'spine') return 'lowerTorso';
  if (role === 'chest' || role === 'upperChest') return 'upperTorso';
  if (role === 'neck' || role === 'head') return 'head';
  const side = role.startsWith('left') ? 'left' : role.startsWith('right') ? 'right' : null;
  if (!side) return null;
  const part = role.slice(side.length);
  if (/^(UpperLeg|LowerLeg|Foot|Toes)$/.test(part)) return side === 'left' ? 'leftLeg' : 'rightLeg';
  // Shoulder, upper and lower arm, hand and every finger segment.
  return side === 'left' ? 'leftArm' : 'rightArm';
}

/**
 * The limb of every bone of `skeleton` (bone order), or null where none is known: a bone above the hips
 * (an armature root), or every bone of a skeleton in which no humanoid role is found.
 */
export function limbsOfBones(skeleton: Skeleton): (Limb | null)[] {
  const limbs: (Limb | null)[] = skeleton.bones.map(() => null);
  for (const [role, { bone }] of humanoidRoles(skeleton)) limbs[bone] = limbOfRole(role);
  // Parents come before children, so one forward pass hands each bone without a role its parent's limb
  // (twist bones, finger ends, hair and skirt bones, eyes under the head).
  skeleton.bones.forEach((b, i) => {
    if (limbs[i] === null && b.parent >= 0) limbs[i] = limbs[b.parent];
  });
  return limbs;
}

/** The limb of each joint of a skin (`joints`: bone names in joint order, as a Skin or BindTarget lists them). */
export function limbsOfJoints(skeleton: Skeleton, joints: readonly string[]): (Limb | null)[] {
  const limbs = limbsOfBones(skeleton);
  const index = new Map(skeleton.bones.map((b, i) => [b.name, i]));
  return joints.map((name) => {
    const i = index.get(name);
    return i === undefined ? null : limbs[i];
  });
}

export interface BleedOptions {
  /** A foreign influence counts when its weight is above this (default 0.05, the rule). */
  readonly threshold?: number;
}

export interface BleedReport {
  readonly vertexCount: number;
  /** Vertices that bleed, ascending. */
  readonly bleeding: Uint32Array;
  /** Per joint: the vertices on which this joint is a foreign influence above the threshold. */
  readonly perJoint: Uint32Array;
  /** bleeding.length / vertexCount (0 for no vertices). */
  readonly share: number;
  /** Vertices with no weight at all (nothing moves them). */
  readonly unweighted: number;
}

/**
 * Measures bleed in `weights` (joint-indexed), with `limbs[j]` the limb of joint j (see limbsOfJoints). A joint
 * of unknown limb (an armature root) neither makes a vertex's own limb nor bleeds.
 */
export function measureBleed(
  weights: SkinWeights,
  limbs: readonly (Limb | null)[],
  options: BleedOptions = {},
): BleedReport {
  // Weights are float32: the threshold is rounded the same way, so a stored 0.05 is at it, not above.
  const threshold = Math.fround(options.threshold ?? 0.05);
  const k = weights.influences;
  const n = weights.joints.length / k;
  const perJoint = new Uint32Array(limbs.length);
  const bleeding: number[] = [];
  let unweighted = 0;
  for (let v = 0; v < n; v++) {
    let own: Limb | null = null;
    let best = 0;
    let total = 0;
    for (let s = k * v; s < k * v + k; s++) {
      const w = weights.weights[s];
      if (w > 0) total += w;
      const limb = limbs[weights.joints[s]] ?? null;
      if (limb !== null && w > best) {
        best = w;
        own = limb;
      }
    }
    if (!(total > 0)) unweighted++;
    if (own === null) continue;
    let bleeds = false;
    for (let s = k * v; s < k * v + k; s++) {
      const j = weights.joints[s];
      const limb = limbs[j] ?? null;
      if (weights.weights[s] > threshold && limb !== null && !limbsBorder(limb, own)) {
        perJoint[j]++;
        bleeds = true;
      }
    }
    if (bleeds) bleeding.push(v);
  }
  return {
    vertexCount: n,
    bleeding: Uint32Array.from(bleeding),
    perJoint,
    share: n ? bleeding.length / n : 0,
    unweighted,
  };
}
