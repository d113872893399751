// The humanoid roles a bone map speaks of: VRM 1.0's humanoid bone names (Unity's Humanoid uses the same
// set), the common ground of every naming convention. Limbs and fingers come in a left and a right.

export type Side = 'left' | 'right';

export const CENTRE_ROLES = ['hips', 'spine', 'chest', 'upperChest', 'neck', 'head'] as const;
export const LIMB_PARTS = ['Shoulder', 'UpperArm', 'LowerArm', 'Hand', 'UpperLeg', 'LowerLeg', 'Foot', 'Toes'] as const;
export const FINGERS = ['Thumb', 'Index', 'Middle', 'Ring', 'Little'] as const;
/** The three segments of a finger, root first (VRM: the thumb's first is its metacarpal). */
export const FINGER_SEGMENTS = ['Proximal', 'Intermediate', 'Distal'] as const;
const THUMB_SEGMENTS = ['Metacarpal', 'Proximal', 'Distal'] as const;

export type LimbPart = (typeof LIMB_PARTS)[number];
export type Finger = (typeof FINGERS)[number];

/** The role of a finger's segment (0, 1, 2 from the hand out), e.g. leftIndexIntermediate. */
export function fingerRole(side: Side, finger: Finger, segment: number): string {
  const names = finger === 'Thumb' ? THUMB_SEGMENTS : FINGER_SEGMENTS;
  return `${side}${finger}${names[segment]}`;
}

export function limbRole(side: Side, part: LimbPart): string {
  return side + part;
}

/**
 * The k-th segment of a tail from the hips out (0 the root): animals' bones beyond the humanoid set, so a
 * quadruped's tail follows another's. Not in HUMANOID_ROLES.
 */
export function tailRole(segment: number): string {
  return segment === 0 ? 'tail' : `tail${segment}`;
}

/** Every role, centre first, then each side's limbs and fingers. */
export const HUMANOID_ROLES: readonly string[] = [
  ...CENTRE_ROLES,
  ...(['left', 'right'] as const).flatMap((side) => [
    ...LIMB_PARTS.map((part) => limbRole(side, part)),
    ...FINGERS.flatMap((finger) => [0, 1, 2].map((s) => fingerRole(side, finger, s))),
  ]),
];
