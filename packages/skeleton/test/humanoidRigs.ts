// Humanoid rigs built for the retargeting tests and bench: one character (joints with their humanoid role)
// named in each convention, posed at rest in a T- or an A-pose, with each bone's own axes chosen freely.
import { quat, vec3 } from 'gl-matrix';
import { createSkeleton, type BoneSpec, type Quat, type Skeleton, type Vec3 } from '../src/index';
import { random, randomRotation } from './fixtures';

export interface Joint {
  /** The key a convention names it by: a humanoid role, or an end such as 'headEnd', 'leftIndexEnd'. */
  readonly id: string;
  readonly parent: string | null;
  readonly at: Vec3;
  /** False for end bones, which have no humanoid role. */
  readonly role: boolean;
}

const FINGERS = ['Thumb', 'Index', 'Middle', 'Ring', 'Little'] as const;
const SEGMENTS = (finger: string) =>
  finger === 'Thumb' ? ['Metacarpal', 'Proximal', 'Distal'] : ['Proximal', 'Intermediate', 'Distal'];

/** The character: 1.85 tall, faces +Z, its left on +X, arms along ±X (T-pose), five fingers, end bones. */
export function humanoidJoints(options: { ends?: boolean; fingers?: boolean } = {}): Joint[] {
  const ends = options.ends ?? true;
  const joints: Joint[] = [];
  const add = (id: string, parent: string | null, at: Vec3, role = true) => joints.push({ id, parent, at, role });
  add('hips', null, [0, 1.0, 0]);
  add('spine', 'hips', [0, 1.1, -0.01]);
  add('chest', 'spine', [0, 1.25, -0.02]);
  add('upperChest', 'chest', [0, 1.4, -0.02]);
  add('neck', 'upperChest', [0, 1.55, -0.01]);
  add('head', 'neck', [0, 1.65, 0]);
  if (ends) add('headEnd', 'head', [0, 1.85, 0], false);
  for (const [side, s] of [
    ['left', 1],
    ['right', -1],
  ] as const) {
    const x = (v: number) => s * v;
    add(`${side}Shoulder`, 'upperChest', [x(0.05), 1.5, 0]);
    add(`${side}UpperArm`, `${side}Shoulder`, [x(0.18), 1.5, 0]);
    add(`${side}LowerArm`, `${side}UpperArm`, [x(0.45), 1.5, -0.01]);
    add(`${side}Hand`, `${side}LowerArm`, [x(0.7), 1.5, 0]);
    if (options.fingers ?? true) {
      FINGERS.forEach((finger, k) => {
        const z = 0.045 - 0.02 * k;
        const start = finger === 'Thumb' ? 0.72 : 0.78;
        let parent = `${side}Hand`;
        SEGMENTS(finger).forEach((segment, j) => {
          const id = `${side}${finger}${segment}`;
          add(id, parent, [
            x(start + 0.03 * j),
            finger === 'Thumb' ? 1.48 : 1.5,
            finger === 'Thumb' ? z + 0.01 * j : z,
          ]);
          parent = id;
        });
        if (ends) add(`${side}${finger}End`, parent, [x(start + 0.09), 1.5, z], false);
      });
    }
    add(`${side}UpperLeg`, 'hips', [x(0.1), 0.95, 0]);
    add(`${side}LowerLeg`, `${side}UpperLeg`, [x(0.1), 0.52, 0.02]);
    add(`${side}Foot`, `${side}LowerLeg`, [x(0.1), 0.08, 0]);
    add(`${side}Toes`, `${side}Foot`, [x(0.1), 0.01, 0.12]);
    if (ends) add(`${side}ToesEnd`, `${side}Toes`, [x(0.1), 0.01, 0.2], false);
  }
  return joints;
}

/** The same character with its arms lowered by `degrees` at the shoulder joint (an A-pose). */
export function aPose(joints: readonly Joint[], degrees = 45): Joint[] {
  const out = joints.map((j) => ({ ...j, at: [...j.at] as Vec3 }));
  const byId = new Map(out.map((j) => [j.id, j]));
  const below = (id: string, root: string): boolean => {
    for (let j: Joint | undefined = byId.get(id); j; j = j.parent ? byId.get(j.parent) : undefined)
      if (j.id === root) return true;
    return false;
  };
  for (const [side, s] of [
    ['left', -1],
    ['right', 1],
  ] as const) {
    const pivot = byId.get(`${side}UpperArm`)!.at;
    const q = quat.setAxisAngle(quat.create(), [0, 0, 1], (s * degrees * Math.PI) / 180);
    for (const j of out) {
      if (j.id === `${side}UpperArm` || !below(j.id, `${side}UpperArm`)) continue;
      const v = vec3.sub(vec3.create(), j.at, pivot);
      vec3.transformQuat(v, v, q);
      j.at = [pivot[0] + v[0], pivot[1] + v[1], pivot[2] + v[2]];
    }
  }
  return out;
}

/** Scales the joints' offsets from their parents: `legs` for thigh and shin, `body` for the rest. */
export function reproportion(joints: readonly Joint[], body: number, thigh: number, shin: number): Joint[] {
  const byId = new Map(joints.map((j) => [j.id, j]));
  const placed = new Map<string, Vec3>();
  const out: Joint[] = [];
  for (const j of joints) {
    let at: Vec3;
    if (!j.parent) at = [j.at[0] * body, j.at[1] * body, j.at[2] * body];
    else {
      const p = byId.get(j.parent)!;
      const factor = j.id.endsWith('LowerLeg') ? thigh : j.id.endsWith('Foot') ? shin : body;
      const base = placed.get(j.parent)!;
      at = [0, 1, 2].map((k) => base[k] + factor * (j.at[k] - p.at[k])) as Vec3;
    }
    placed.set(j.id, at);
    out.push({ ...j, at });
  }
  // Feet back on the ground.
  const ground = Math.min(...out.map((j) => j.at[1])) - Math.min(...joints.map((j) => j.at[1])) * body;
  return out.map((j) => ({ ...j, at: [j.at[0], j.at[1] - ground, j.at[2]] as Vec3 }));
}

export type Convention = (id: string) => string;

const cap = (s: string) => s[0].toUpperCase() + s.slice(1);
const sideOf = (id: string): ['left' | 'right' | null, string] =>
  id.startsWith('left') ? ['left', id.slice(4)] : id.startsWith('right') ? ['right', id.slice(5)] : [null, id];
const fingerOf = (part: string): [string, number] | null => {
  const finger = FINGERS.find((f) => part.startsWith(f));
  if (!finger) return null;
  const rest = part.slice(finger.length);
  return [finger, rest === 'End' ? 3 : SEGMENTS(finger).indexOf(rest)];
};

export const CONVENTIONS: Record<string, Convention> = {
  mixamo: (id) => 'mixamorig:' + mixamoName(id),
  mixamoBare: (id) => mixamoName(id),
  rigify: (id) => 'DEF-' + rigifyName(id),
  rigifyOrg: (id) => 'ORG-' + rigifyName(id),
  unreal: (id) => {
    const [side, part] = sideOf(id);
    const centre: Record<string, string> = {
      hips: 'pelvis',
      spine: 'spine_01',
      chest: 'spine_02',
      upperChest: 'spine_03',
      neck: 'neck_01',
      head: 'head',
      headEnd: 'head_end',
    };
    if (!side) return centre[id];
    const l = side === 'left' ? '_l' : '_r';
    const f = fingerOf(part);
    if (f) return `${f[0] === 'Little' ? 'pinky' : f[0].toLowerCase()}_0${f[1] + 1}${l}`;
    const parts: Record<string, string> = {
      Shoulder: 'clavicle',
      UpperArm: 'upperarm',
      LowerArm: 'lowerarm',
      Hand: 'hand',
      UpperLeg: 'thigh',
      LowerLeg: 'calf',
      Foot: 'foot',
      Toes: 'ball',
      ToesEnd: 'ball_end',
    };
    return parts[part] + l;
  },
  unity: (id) => {
    const [side, part] = sideOf(id);
    if (!side) return id === 'headEnd' ? 'HeadTop End' : cap(id);
    const f = fingerOf(part);
    // Unity's humanoid: every finger (the thumb too) proximal, intermediate, distal.
    if (f) return `${cap(side)} ${f[0]} ${['Proximal', 'Intermediate', 'Distal', 'End'][f[1]]}`;
    return `${cap(side)}${part === 'ToesEnd' ? 'ToesEnd' : part}`;
  },
  vrm: (id) => id,
  bonework: (id) => {
    const [side, part] = sideOf(id);
    const centre: Record<string, string> = { upperChest: 'Chest', chest: 'Spine.001' };
    if (!side) return centre[id] ?? cap(id);
    const parts: Record<string, string> = {
      UpperArm: 'UpperArm',
      LowerArm: 'LowerArm',
      UpperLeg: 'UpperLeg',
      LowerLeg: 'LowerLeg',
      Toes: 'Toe',
      ToesEnd: 'Toe_end',
    };
    return (parts[part] ?? part) + (side === 'left' ? '.L' : '.R');
  },
  generic: (id) => {
    const [side, part] = sideOf(id);
    if (!side) return `${id}_joint`;
    const l = side === 'left' ? 'L' : 'R';
    const arm = ['Shoulder', 'UpperArm', 'LowerArm', 'Hand'].indexOf(part);
    if (arm >= 0) return `arm_joint_${l}_${arm + 1}`;
    const leg = ['UpperLeg', 'LowerLeg', 'Foot', 'Toes', 'ToesEnd'].indexOf(part);
    if (leg >= 0) return side === 'left' ? `Left_leg_${leg + 1}` : `R_leg_${leg + 1}`;
    const f = fingerOf(part)!;
    return `${f[0].toLowerCase()}.${f[1] + 1}.${side === 'left' ? 'L' : 'R'}`;
  },
};

function mixamoName(id: string): string {
  const [side, part] = sideOf(id);
  const centre: Record<string, string> = {
    hips: 'Hips',
    spine: 'Spine',
    chest: 'Spine1',
    upperChest: 'Spine2',
    neck: 'Neck',
    head: 'Head',
    headEnd: 'HeadTop_End',
  };
  if (!side) return centre[id];
  const S = cap(side);
  const f = fingerOf(part);
  if (f) return `${S}Hand${f[0] === 'Little' ? 'Pinky' : f[0]}${f[1] + 1}`;
  const parts: Record<string, string> = {
    Shoulder: 'Shoulder',
    UpperArm: 'Arm',
    LowerArm: 'ForeArm',
    Hand: 'Hand',
    UpperLeg: 'UpLeg',
    LowerLeg: 'Leg',
    Foot: 'Foot',
    Toes: 'ToeBase',
    ToesEnd: 'Toe_End',
  };
  return S + parts[part];
}

function rigifyName(id: string): string {
  const [side, part] = sideOf(id);
  const centre: Record<string, string> = {
    hips: 'spine',
    spine: 'spine.001',
    chest: 'spine.002',
    upperChest: 'spine.003',
    neck: 'spine.004',
    head: 'spine.005',
    headEnd: 'spine.006',
  };
  if (!side) return centre[id];
  const L = side === 'left' ? '.L' : '.R';
  const f = fingerOf(part);
  if (f)
    return `${f[0] === 'Thumb' ? 'thumb' : 'f_' + (f[0] === 'Little' ? 'pinky' : f[0].toLowerCase())}.0${f[1] + 1}${L}`;
  const parts: Record<string, string> = {
    Shoulder: 'shoulder',
    UpperArm: 'upper_arm',
    LowerArm: 'forearm',
    Hand: 'hand',
    UpperLeg: 'thigh',
    LowerLeg: 'shin',
    Foot: 'foot',
    Toes: 'toe',
    ToesEnd: 'toe_end',
  };
  return parts[part] + L;
}

/** Names with nothing in them: only the shape says what is what. */
export const nameless: Convention = (() => {
  const ids = new Map<string, string>();
  return (id: string) => {
    if (!ids.has(id)) ids.set(id, `bone_${String(ids.size).padStart(3, '0')}`);
    return ids.get(id)!;
  };
})();

/**
 * The joints as a skeleton named by `name`. `axes`: each bone's own rest world rotation (its bone axes), from a
 * seeded random rotation per bone (`seed`), or identity; the joints' world places are the same either way.
 */
export function buildRig(joints: readonly Joint[], name: Convention, axes: { seed?: number } = {}): Skeleton {
  const rand = axes.seed === undefined ? null : random(axes.seed);
  const world = new Map<string, { at: Vec3; q: Quat }>();
  const specs: BoneSpec[] = joints.map((j) => {
    const q: Quat = rand ? randomRotation(rand) : [0, 0, 0, 1];
    world.set(j.id, { at: j.at, q });
    if (!j.parent)
      return {
        name: name(j.id),
        parent: null,
        rest: { translation: [...j.at] as Vec3, rotation: q, scale: [1, 1, 1] },
      };
    const p = world.get(j.parent)!;
    const inv = quat.invert(quat.create(), p.q);
    const t = vec3.transformQuat(vec3.create(), vec3.sub(vec3.create(), j.at, p.at), inv);
    const r = quat.multiply(quat.create(), inv, q);
    return {
      name: name(j.id),
      parent: name(j.parent),
      rest: { translation: [t[0], t[1], t[2]], rotation: [r[0], r[1], r[2], r[3]], scale: [1, 1, 1] },
    };
  });
  return createSkeleton(specs);
}
