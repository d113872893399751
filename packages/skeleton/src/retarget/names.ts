// What a bone's name says: its humanoid role in the common conventions (Mixamo with or without the
// `mixamorig:` namespace, Blender/Rigify with DEF-/ORG- prefixes, Unreal, Unity/VRM, Bonework's templates,
// generic names with side markers, animal rigs such as the Khronos Fox's `b_LeftUpperArm_09`). Names that say
// nothing usable give null; the structure pass decides those.
import { fingerRole, limbRole, type Finger, type LimbPart, type Side } from './roles';

/** What a name says: a role (limbs, fingers, hips, neck, head), or that the bone is a spine segment. */
export interface NameReading {
  readonly role: string | null;
  /** A segment of the spine column (spine, chest …): which one is decided by its place between hips and neck. */
  readonly spine: boolean;
  /** A segment of a tail: which one is decided by its place from the hips out. */
  readonly tail: boolean;
  /** Preference among bones claiming one role: 0 for deform bones (DEF-), 1 plain, 2 for Rigify's ORG- copies. */
  readonly priority: number;
}

const LIMB_WORDS: Record<string, LimbPart> = {
  shoulder: 'Shoulder',
  clavicle: 'Shoulder',
  collar: 'Shoulder',
  collarbone: 'Shoulder',
  arm: 'UpperArm',
  upperarm: 'UpperArm',
  uparm: 'UpperArm',
  forearm: 'LowerArm',
  lowerarm: 'LowerArm',
  hand: 'Hand',
  wrist: 'Hand',
  upleg: 'UpperLeg',
  upperleg: 'UpperLeg',
  thigh: 'UpperLeg',
  leg: 'LowerLeg',
  lowerleg: 'LowerLeg',
  calf: 'LowerLeg',
  shin: 'LowerLeg',
  foot: 'Foot',
  ankle: 'Foot',
  toe: 'Toes',
  toes: 'Toes',
  toebase: 'Toes',
  ball: 'Toes',
};
const CENTRE_WORDS: Record<string, string> = { hips: 'hips', hip: 'hips', pelvis: 'hips', neck: 'neck', head: 'head' };
const SPINE_WORDS = new Set(['spine', 'chest', 'upperchest', 'torso', 'abdomen', 'back']);
const FINGER_WORDS: Record<string, Finger> = {
  thumb: 'Thumb',
  index: 'Index',
  middle: 'Middle',
  ring: 'Ring',
  pinky: 'Little',
  little: 'Little',
};
const SEGMENT_WORDS: Record<string, number> = { metacarpal: 0, proximal: 0, intermediate: 1, distal: 2 };
/** Words of helper bones that must not take a role (twist and roll helpers, IK targets, end sites). */
const HELPER_WORDS = new Set([
  'twist',
  'roll',
  'ik',
  'fk',
  'pole',
  'target',
  'ctrl',
  'helper',
  'end',
  'nub',
  'tip',
  'top',
  'site',
  'mch',
]);
/** Words that carry nothing: joint/bone decorations and rig namespaces. */
const NOISE_WORDS = new Set([
  'joint',
  'jnt',
  'bone',
  'bn',
  'def',
  'org',
  'mixamorig',
  'bip',
  'bip01',
  'bip001',
  'cc',
  'base',
  'finger',
  'f',
  'hand',
  'b',
]);

/** Splits a name into lower-case words: at separators, case changes and digit runs. */
export function nameWords(name: string): string[] {
  const bare = name.replace(/^.*[:|]/, '');
  return bare
    .replace(/([a-z])([A-Z])/g, '$1 $2')
    .replace(/([A-Z]+)([A-Z][a-z])/g, '$1 $2')
    .replace(/([A-Za-z])(\d)/g, '$1 $2')
    .replace(/(\d)([A-Za-z])/g, '$1 $2')
    .split(/[^A-Za-z0-9]+/)
    .filter((w) => w.length > 0)
    .map((w) => w.toLowerCase());
}

/**
 * Reads one name. `thumbMetacarpal`: the rig names a thumb metacarpal (VRM 1.0), so its thumb "proximal" is the
 * second segment; otherwise (Unity, VRM 0.x) proximal, intermediate, distal are the thumb's three.
 */
export function readBoneName(name: string, thumbMetacarpal = false): NameReading {
  const bare = name.replace(/^.*[:|]/, '');
  const priority = /^DEF[-_.]/i.test(bare) ? 0 : /^ORG[-_.]/i.test(bare) ? 2 : 1;
  const none: NameReading = { role: null, spine: false, tail: false, priority };
  let side: Side | null = null;
  const numbers: number[] = [];
  const words: string[] = [];
  for (const word of nameWords(name)) {
    if (word === 'l' || word === 'left' || word === 'lf') side = 'left';
    else if (word === 'r' || word === 'right' || word === 'rt') side = 'right';
    else if (/^\d+$/.test(word)) numbers.push(Number(word));
    else if (HELPER_WORDS.has(word)) return none;
    else words.push(word);
  }
  // Fingers first: "LeftHandIndex1" names its hand too.
  const finger = words.map((w) => FINGER_WORDS[w]).find((f) => f !== undefined);
  if (finger) {
    if (side === null) return none;
    const named = words.map((w) => SEGMENT_WORDS[w]).find((s) => s !== undefined);
    let segment = named ?? (numbers.length > 0 ? numbers[0] - 1 : -1);
    // VRM/Unity name the thumb's segments metacarpal, proximal, distal; the others proximal, intermediate, distal.
    if (finger === 'Thumb' && thumbMetacarpal && words.includes('proximal')) segment = 1;
    return segment >= 0 && segment <= 2 ? { ...none, role: fingerRole(side, finger, segment) } : none;
  }
  const core = words.filter((w) => !NOISE_WORDS.has(w)).join('');
  const part = LIMB_WORDS[core] ?? (core === '' && words.includes('hand') ? 'Hand' : undefined);
  if (part) {
    // A numbered limb bone is a second segment (Rigify's upper_arm.L.001) or a generic chain: not a role by name.
    if (side === null || numbers.length > 0) return none;
    return { ...none, role: limbRole(side, part) };
  }
  if (side !== null) return none;
  if (CENTRE_WORDS[core]) return numbers.length > 0 && core !== 'neck' ? none : { ...none, role: CENTRE_WORDS[core] };
  if (SPINE_WORDS.has(core)) return { ...none, spine: true };
  if (core === 'tail') return { ...none, tail: true };
  return none;
}

/**
 * The names with a running index taken off their ends: some exporters number every bone (`b_Hip_01`,
 * `b_LeftUpperArm_09` … `b_RightFoot02_022`), and that number is not a segment number (`Left_leg_2`,
 * `upper_arm.L.001`, which a left and a right share). Taken off only where at least half the bones carry one
 * and no two carry the same.
 */
export function withoutRunningIndex(names: readonly string[]): string[] {
  const index = names.map((n) => /[_.-](\d+)$/.exec(n)?.[1]);
  const numbered = index.filter((i) => i !== undefined);
  const distinct = new Set(numbered.map(Number)).size === numbered.length;
  if (!distinct || numbered.length < 2 || 2 * numbered.length < names.length) return [...names];
  return names.map((n, k) => {
    const digits = index[k];
    return digits === undefined ? n : n.slice(0, n.length - digits.length - 1);
  });
}

/** True if any name says metacarpal (VRM 1.0's thumb). */
export function namesThumbMetacarpal(names: readonly string[]): boolean {
  return names.some((n) => /metacarpal/i.test(n));
}
