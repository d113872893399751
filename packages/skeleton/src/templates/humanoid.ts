// The humanoid template's joints, for any of its options (fingers per hand, toes, spine bones): one list that
// the template, the automatic fit and the README share, so their names never drift apart. The figure is 1 unit
// tall, feet on y = 0, facing +Z, arms in a T-pose along ±X with the palms down; only the centre line and the
// left side are listed (the right side is their mirror image, suffixed .R).
// Names are the ones retarget's role finder reads: `Index1.L` is the left index finger's first (proximal)
// segment, `Thumb1.L` the thumb's first (metacarpal); `UpperChest` and `Spine1` are spine segments.
import type { Vec3 } from '../rig/transform';

export interface HumanoidOptions {
  /** Fingers per hand: 0 (a mitten hand bone), 1–5. Default 0. */
  readonly fingers?: number;
  /** Toe bones (default true). */
  readonly toes?: boolean;
  /** Bones between the hips and the neck: 2 (Spine, Chest; default), 3 (+ UpperChest) or 4 (+ Spine1). */
  readonly spine?: number;
}

export interface TemplateJoint {
  readonly name: string;
  readonly parent: string | null;
  readonly at: Vec3;
  /** A left bone with a right twin (the name has no side suffix here). */
  readonly sided: boolean;
}

export const FINGER_NAMES = ['Thumb', 'Index', 'Middle', 'Ring', 'Little'] as const;
export type FingerName = (typeof FINGER_NAMES)[number];

/** Which fingers a hand with n of them has: a thumb as soon as there are two, then from the index outwards. */
export function fingersOf(count: number): readonly FingerName[] {
  const n = Math.max(0, Math.min(5, Math.floor(count)));
  if (n === 0) return [];
  if (n === 1) return ['Index'];
  return FINGER_NAMES.slice(0, n);
}

/** Joint shares along a finger from its root to its tip (phalanx lengths about 0.45 : 0.3 : 0.25). */
export const FINGER_SEGMENTS = [0, 0.45, 0.75] as const;
/** Spine joints as shares of the way from the hips to the neck, by bone count. */
export const SPINE_SHARES: Record<number, readonly number[]> = {
  2: [0.3, 0.63],
  3: [0.25, 0.5, 0.75],
  4: [0.2, 0.4, 0.6, 0.8],
};
const SPINE_NAMES: Record<number, readonly string[]> = {
  2: ['Spine', 'Chest'],
  3: ['Spine', 'Chest', 'UpperChest'],
  4: ['Spine', 'Spine1', 'Chest', 'UpperChest'],
};

/** The checked spine count (2–4): anything else is the default 2. */
export function spineCount(options: HumanoidOptions): number {
  const n = options.spine ?? 2;
  return n === 3 || n === 4 ? n : 2;
}

/** Where a finger lies on the T-pose template's left hand: its root and tip (palm down, thumb forward). */
const FINGER_LINES: Record<FingerName, [Vec3, Vec3]> = {
  Thumb: [
    [0.435, 0.795, 0.02],
    [0.49, 0.79, 0.055],
  ],
  Index: [
    [0.475, 0.8, 0.017],
    [0.525, 0.8, 0.02],
  ],
  Middle: [
    [0.477, 0.8, 0.004],
    [0.532, 0.8, 0.004],
  ],
  Ring: [
    [0.475, 0.8, -0.009],
    [0.525, 0.8, -0.012],
  ],
  Little: [
    [0.47, 0.8, -0.021],
    [0.51, 0.8, -0.028],
  ],
};

const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
  a[2] + (b[2] - a[2]) * t,
];

/** The humanoid's joints (centre, then left), parents before children. */
export function humanoidJoints(options: HumanoidOptions = {}): TemplateJoint[] {
  const hips: Vec3 = [0, 0.53, 0],
    neck: Vec3 = [0, 0.83, 0];
  const count = spineCount(options);
  const spineNames = SPINE_NAMES[count];
  const centre = (name: string, parent: string | null, at: Vec3): TemplateJoint => ({
    name,
    parent,
    at,
    sided: false,
  });
  const left = (name: string, parent: string, at: Vec3): TemplateJoint => ({ name, parent, at, sided: true });
  const joints: TemplateJoint[] = [centre('Hips', null, hips)];
  spineNames.forEach((name, i) =>
    joints.push(centre(name, i === 0 ? 'Hips' : spineNames[i - 1], lerp(hips, neck, SPINE_SHARES[count][i]))),
  );
  const top = spineNames[spineNames.length - 1];
  joints.push(centre('Neck', top, neck), centre('Head', 'Neck', [0, 0.88, 0]));
  joints.push(
    left('Shoulder', top, [0.04, 0.8, 0]),
    left('UpperArm', 'Shoulder', [0.11, 0.8, 0]),
    left('LowerArm', 'UpperArm', [0.27, 0.8, 0]),
    left('Hand', 'LowerArm', [0.42, 0.8, 0]),
  );
  for (const finger of fingersOf(options.fingers ?? 0)) {
    const [root, tip] = FINGER_LINES[finger];
    FINGER_SEGMENTS.forEach((share, s) =>
      joints.push(left(`${finger}${s + 1}`, s === 0 ? 'Hand' : `${finger}${s}`, lerp(root, tip, share))),
    );
  }
  joints.push(
    left('UpperLeg', 'Hips', [0.06, 0.5, 0]),
    left('LowerLeg', 'UpperLeg', [0.06, 0.27, 0]),
    left('Foot', 'LowerLeg', [0.06, 0.04, 0]),
  );
  if (options.toes ?? true) joints.push(left('Toe', 'Foot', [0.06, 0.01, 0.08]));
  return joints;
}
