// Engine bone naming conventions, by humanoid role (VRM 1.0's names, which `@bonework/skeleton`'s role finder
// speaks). Only bones with a role are renamed; every other bone keeps its name.
import { CENTRE_ROLES, FINGERS, LIMB_PARTS } from '@bonework/skeleton';

export type BoneNaming = 'keep' | 'godot' | 'unity' | 'unreal' | 'mixamo';

export const BONE_NAMINGS: readonly { readonly id: BoneNaming; readonly label: string }[] = [
  { id: 'keep', label: 'Keep the names' },
  { id: 'godot', label: 'Godot humanoid profile (Hips, LeftUpperArm…)' },
  { id: 'unity', label: 'Unity Humanoid / Mecanim (Hips, LeftUpperArm, Left Index Proximal…)' },
  { id: 'unreal', label: 'Unreal mannequin (pelvis, upperarm_l…)' },
  { id: 'mixamo', label: 'Mixamo (Hips, LeftArm, LeftHandIndex1…)' },
];

const cap = (s: string) => s[0].toUpperCase() + s.slice(1);
type Side = 'left' | 'right';
type Part = (typeof LIMB_PARTS)[number];
type Finger = (typeof FINGERS)[number];

/** A role split into its side, limb part or finger and segment (0–2 from the hand out). */
type Role =
  | { kind: 'centre'; name: (typeof CENTRE_ROLES)[number] }
  | { kind: 'limb'; side: Side; part: Part }
  | { kind: 'finger'; side: Side; finger: Finger; segment: number };

const SEGMENT_WORDS: Record<string, number> = { Metacarpal: 0, Proximal: 0, Intermediate: 1, Distal: 2 };

function parseRole(role: string): Role | null {
  if ((CENTRE_ROLES as readonly string[]).includes(role))
    return { kind: 'centre', name: role as (typeof CENTRE_ROLES)[number] };
  const side: Side | null = role.startsWith('left') ? 'left' : role.startsWith('right') ? 'right' : null;
  if (!side) return null;
  const rest = role.slice(side.length);
  if ((LIMB_PARTS as readonly string[]).includes(rest)) return { kind: 'limb', side, part: rest as Part };
  const finger = FINGERS.find((f) => rest.startsWith(f));
  if (!finger) return null;
  const word = rest.slice(finger.length);
  // VRM's thumb is Metacarpal, Proximal, Distal; the others Proximal, Intermediate, Distal.
  const segment = finger === 'Thumb' ? ['Metacarpal', 'Proximal', 'Distal'].indexOf(word) : SEGMENT_WORDS[word];
  return segment === undefined || segment < 0 ? null : { kind: 'finger', side, finger, segment };
}

const UNREAL_CENTRE = {
  hips: 'pelvis',
  spine: 'spine_01',
  chest: 'spine_02',
  upperChest: 'spine_03',
  neck: 'neck_01',
  head: 'head',
};
const UNREAL_LIMB: Record<Part, string> = {
  Shoulder: 'clavicle',
  UpperArm: 'upperarm',
  LowerArm: 'lowerarm',
  Hand: 'hand',
  UpperLeg: 'thigh',
  LowerLeg: 'calf',
  Foot: 'foot',
  Toes: 'ball',
};
const MIXAMO_CENTRE = {
  hips: 'Hips',
  spine: 'Spine',
  chest: 'Spine1',
  upperChest: 'Spine2',
  neck: 'Neck',
  head: 'Head',
};
const MIXAMO_LIMB: Record<Part, string> = {
  Shoulder: 'Shoulder',
  UpperArm: 'Arm',
  LowerArm: 'ForeArm',
  Hand: 'Hand',
  UpperLeg: 'UpLeg',
  LowerLeg: 'Leg',
  Foot: 'Foot',
  Toes: 'ToeBase',
};

/** The name a convention gives a humanoid role (null: the role is not one it names). */
export function engineBoneName(naming: Exclude<BoneNaming, 'keep'>, role: string): string | null {
  const r = parseRole(role);
  if (!r) return null;
  switch (naming) {
    case 'godot': // Godot 4's SkeletonProfileHumanoid: VRM's roles, capitalized.
      return cap(role);
    case 'unity': // Unity's HumanBodyBones as its avatar mapper shows them; every finger Proximal/Intermediate/Distal.
      if (r.kind === 'finger') return `${cap(r.side)} ${r.finger} ${['Proximal', 'Intermediate', 'Distal'][r.segment]}`;
      return cap(role);
    case 'unreal': {
      if (r.kind === 'centre') return UNREAL_CENTRE[r.name];
      const l = r.side === 'left' ? '_l' : '_r';
      if (r.kind === 'limb') return UNREAL_LIMB[r.part] + l;
      return `${r.finger === 'Little' ? 'pinky' : r.finger.toLowerCase()}_0${r.segment + 1}${l}`;
    }
    case 'mixamo': {
      // Without the "mixamorig:" prefix: Godot refuses ':' in node names, and retargeters read both.
      if (r.kind === 'centre') return MIXAMO_CENTRE[r.name];
      const S = cap(r.side);
      if (r.kind === 'limb') return S + MIXAMO_LIMB[r.part];
      return `${S}Hand${r.finger === 'Little' ? 'Pinky' : r.finger}${r.segment + 1}`;
    }
  }
}
