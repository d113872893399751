// The IK chains a template comes with: arms and legs as two-bone chains with poles (elbows bend back, knees
// forward: the figure faces +Z), the spine as a chain; the quadruped's four legs and its tail.
import type { IkChainSpec } from '../ik/ikChain.types';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import type { Vec3 } from '../rig/transform';
import type { TemplateKind } from './index';

interface TemplateChain {
  readonly tip: string;
  readonly length: number;
  /** The pole's offset from the middle joint, in units of the chain's length (two-bone chains). */
  readonly bend?: Vec3;
}

const sides = (chains: readonly TemplateChain[]) =>
  chains.flatMap((c) => ['.L', '.R'].map((s) => ({ ...c, tip: c.tip + s })));

const CHAINS: Record<TemplateKind, readonly TemplateChain[]> = {
  humanoid: [
    ...sides([
      { tip: 'Hand', length: 2, bend: [0, 0, -1] },
      { tip: 'Foot', length: 2, bend: [0, 0, 1] },
    ]),
    { tip: 'Neck', length: 2 },
  ],
  quadruped: [
    ...sides([
      { tip: 'FrontFoot', length: 2, bend: [0, 0, -1] },
      { tip: 'BackFoot', length: 2, bend: [0, 0, -1] },
    ]),
    { tip: 'Tail.001', length: 1 },
  ],
  chain: [],
};

/**
 * The template's chains on `skeleton` (as templateSkeleton built it; `rename` maps a template bone name to the
 * name it was given in the document). Poles are in the frame of each chain's first bone's parent.
 */
export function templateIkChains(
  kind: TemplateKind,
  skeleton: Skeleton,
  rename: (name: string) => string = (n) => n,
): IkChainSpec[] {
  const world = restWorldMatrices(skeleton);
  const at = (bone: number): Vec3 => [world[16 * bone + 12], world[16 * bone + 13], world[16 * bone + 14]];
  return CHAINS[kind].map(({ tip, length, bend }) => {
    const t = boneIndex(skeleton, tip);
    const bones = [t];
    for (let k = 0; k < length; k++) bones.unshift(skeleton.bones[bones[0]].parent);
    let pole: Vec3 | null = null;
    if (bend) {
      const root = at(bones[0]),
        middle = at(bones[1]),
        end = at(t);
      const size =
        Math.hypot(middle[0] - root[0], middle[1] - root[1], middle[2] - root[2]) +
        Math.hypot(end[0] - middle[0], end[1] - middle[1], end[2] - middle[2]);
      const parent = skeleton.bones[bones[0]].parent;
      const p = [0, 1, 2].map((i) => middle[i] + bend[i] * size);
      // Into the parent's frame (rotated when the bones carry rolls): its rest world matrix inverted.
      pole = parent >= 0 ? intoFrame(world.subarray(16 * parent, 16 * parent + 16), p) : (p as Vec3);
    }
    return {
      tip: rename(tip),
      length,
      kind: bend ? 'two-bone' : 'chain',
      pole,
      poleBone: null,
      poleAngle: 0,
      ik: true,
      pin: null,
    };
  });
}

/** A world point in the frame of a rigid (rotation and translation; uniform scale) world matrix. */
function intoFrame(m: ArrayLike<number>, p: readonly number[]): Vec3 {
  const d = [p[0] - m[12], p[1] - m[13], p[2] - m[14]];
  const out: number[] = [];
  for (let c = 0; c < 3; c++) {
    const axis = [m[4 * c], m[4 * c + 1], m[4 * c + 2]];
    const s2 = axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2] || 1;
    out.push((d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2]) / s2);
  }
  return out as Vec3;
}
