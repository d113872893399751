// Rig-building commands for Edit mode: add and extrude bones at points in the scene, move joints,
// roll, X-mirror twins (.L/.R) and templates. The document edits are packages/skeleton's (`edits`); these
// add X-mirror, names and labels. Edits rebind, so a mesh that is already bound keeps its shape.
import { mat4, quat, vec3 } from 'gl-matrix';
import {
  boneIndex,
  edits,
  matrixToTransform,
  mirrorBoneName,
  restWorldMatrices,
  type Quat,
  type RigDocument,
  type Skeleton,
  type TemplateKind,
  type Transform,
  type Vec3,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import { setBoneRestIn } from './boneCommands';
import type { Command } from './command';

/** Joints closer to the X = 0 plane than this (world units) are centre bones: they get no mirrored twin. */
export const DEFAULT_CENTRE_TOLERANCE = 0.01;

export interface RigEditOptions {
  /** X-mirror: bones created or moved off-centre get (or move) a twin mirrored in the X = 0 plane. */
  readonly mirror: boolean;
  readonly centreTolerance?: number;
  /**
   * Moving a joint moves its whole subtree. Default false: the joint alone moves, its children keep their
   * world rest and the bone above it gets longer or shorter (Edit mode's G).
   */
  readonly withChildren?: boolean;
}

// ——— names ———

/**
 * The mirrored counterpart's name (`Arm.L` ↔ `Arm.R`, `LeftArm` ↔ `RightArm`…); null for a name without a side.
 * The painting's rule, so that X-mirror, mirrored weights and paste flipped pair the same bones.
 */
export const mirrorName = mirrorBoneName;

/** `stem`, `stem.001`, `stem.002`… + suffix, the first whose every suffixed form is free (Blender's scheme). */
export const uniqueBoneName = edits.uniqueBoneName;

function sideOf(x: number, tolerance: number): '.L' | '.R' | '' {
  return x > tolerance ? '.L' : x < -tolerance ? '.R' : ''; // the character's left is +X (it faces +Z)
}

// ——— world ↔ local ———

function worldOf(skeleton: Skeleton, name: string): mat4 {
  const i = boneIndex(skeleton, name);
  return mat4.clone(restWorldMatrices(skeleton).subarray(16 * i, 16 * i + 16));
}

function parentWorldOf(skeleton: Skeleton, name: string): mat4 {
  const bone = skeleton.bones[boneIndex(skeleton, name)];
  return bone.parent >= 0 ? worldOf(skeleton, skeleton.bones[bone.parent].name) : mat4.create();
}

/** World head (joint position) of a bone at rest. */
export function restHead(skeleton: Skeleton, name: string): Vec3 {
  const w = worldOf(skeleton, name);
  return [w[12], w[13], w[14]];
}

/** The local rest that puts a bone's world matrix at `world`. */
function localFor(skeleton: Skeleton, name: string | null, world: mat4): Transform {
  return edits.localFor(skeleton, name === null ? -1 : boneIndex(skeleton, name), world);
}

/** Reflection in the X = 0 plane applied on both sides: S·M·S is M's mirror image (a proper rigid motion). */
function mirrored(m: mat4): mat4 {
  const s = mat4.fromScaling(mat4.create(), [-1, 1, 1]);
  return mat4.multiply(mat4.create(), mat4.multiply(mat4.create(), s, m), s);
}

function withRest(state: EditState, name: string, rest: Transform): EditState {
  return setBoneRestIn(state, name, rest, true);
}

/** Adds one bone whose joint is at world point `head`, under `parent` (null: a new root); see edits.addBone. */
function addOne(state: EditState, name: string, parent: string | null, head: Vec3): EditState {
  return { ...state, rig: edits.addBone(state.rig, { name, parent, head }) };
}

export interface AddBoneSpec {
  /** The bone the new one hangs under (extrude), or null for a new root. */
  readonly parent: string | null;
  /** World position of the new joint. */
  readonly head: Vec3;
  /** Name stem; default "Bone". A side suffix (.L/.R) is added off-centre when mirroring. */
  readonly stem?: string;
}

/** The names `addBonesIn` will give: the bone, and its mirrored twin when there is one. */
export function plannedNames(
  skeleton: Skeleton,
  spec: AddBoneSpec,
  options: RigEditOptions,
): { name: string; twin: string | null } {
  const taken = new Set(skeleton.bones.map((b) => b.name));
  const stemBase = spec.stem ?? 'Bone';
  const side = options.mirror ? sideOf(spec.head[0], options.centreTolerance ?? DEFAULT_CENTRE_TOLERANCE) : '';
  if (!side) return { name: uniqueBoneName(taken, stemBase), twin: null };
  const stem = uniqueBoneName(taken, stemBase, ['.L', '.R']);
  const name = stem + side;
  return { name, twin: mirrorName(name) };
}

/** Adds a bone (and with X-mirror its twin, under the parent's twin when that exists). */
export function addBonesIn(state: EditState, spec: AddBoneSpec, options: RigEditOptions): EditState {
  const { name, twin } = plannedNames(state.rig.skeleton, spec, options);
  let next = addOne(state, name, spec.parent, spec.head);
  if (twin) {
    const parentTwin = spec.parent && mirrorName(spec.parent);
    const twinParent = parentTwin && boneIndex(next.rig.skeleton, parentTwin) >= 0 ? parentTwin : spec.parent;
    next = addOne(next, twin, twinParent, [-spec.head[0], spec.head[1], spec.head[2]]);
  }
  return next;
}

export const addBoneCommand = (
  state: EditState,
  spec: AddBoneSpec,
  options: RigEditOptions,
): Command & { readonly name: string } => {
  const { name, twin } = plannedNames(state.rig.skeleton, spec, options);
  const what = twin ? `"${name}" and "${twin}"` : `"${name}"`;
  return {
    name,
    label: spec.parent ? `Extrude ${what} from "${spec.parent}"` : `Add bone ${what}`,
    apply: (s) => addBonesIn(s, spec, options),
  };
};

// ——— move, rotate, mirror ———

/**
 * With X-mirror: puts the twin of `name` (if it exists) at the mirror image of `name`'s world rest; with
 * `keepChildren` the twin's children stay where they are (a joint-only move).
 */
export function mirrorTwinIn(state: EditState, name: string, keepChildren = false): EditState {
  const twin = mirrorName(name);
  const { skeleton } = state.rig;
  if (!twin || boneIndex(skeleton, twin) < 0) return state;
  const twinBone = skeleton.bones[boneIndex(skeleton, twin)];
  const parentName = twinBone.parent >= 0 ? skeleton.bones[twinBone.parent].name : null;
  if (parentName === name) return state; // a twin under its own original cannot mirror it
  const rest = localFor(skeleton, parentName, mirrored(worldOf(skeleton, name)));
  return { ...state, rig: edits.setRest(state.rig, twin, rest, { rebind: true, keepChildren }) };
}

/**
 * Sets a bone's rest local transform in Edit mode (the mesh keeps its shape), mirrored to its twin. A change
 * of the translation alone is a move of the joint: unless `options.withChildren`, its children (and its
 * twin's) keep their world rest; a rotation or scale turns the subtree with the bone.
 */
export function setRestMirroredIn(state: EditState, name: string, rest: Transform, options: RigEditOptions): EditState {
  const bone = state.rig.skeleton.bones[boneIndex(state.rig.skeleton, name)];
  const keepChildren = !options.withChildren && bone !== undefined && movesOnly(bone.rest, rest);
  const next = { ...state, rig: edits.setRest(state.rig, name, rest, { rebind: true, keepChildren }) };
  return options.mirror ? mirrorTwinIn(next, name, keepChildren) : next;
}

function movesOnly(from: Transform, to: Transform): boolean {
  return from.rotation.every((x, i) => x === to.rotation[i]) && from.scale.every((x, i) => x === to.scale[i]);
}

/** A typed rest edit in Edit mode: the mesh keeps its shape, and with X-mirror the twin follows, as with G. */
export const setRestMirroredCommand = (
  skeleton: Skeleton,
  name: string,
  rest: Transform,
  options: RigEditOptions,
): Command => {
  const twin = options.mirror ? mirrorName(name) : null;
  const what = twin && boneIndex(skeleton, twin) >= 0 ? `"${name}" and "${twin}"` : `"${name}"`;
  return { label: `Set rest of ${what}`, apply: (s) => setRestMirroredIn(s, name, rest, options) };
};

/** Moves a joint to world point `head` (alone, or with its subtree with `options.withChildren`), mirrored to its twin. */
export function moveJointIn(state: EditState, name: string, head: Vec3, options: RigEditOptions): EditState {
  const { skeleton } = state.rig;
  const bone = skeleton.bones[boneIndex(skeleton, name)];
  const inverse = mat4.invert(mat4.create(), parentWorldOf(skeleton, name)) ?? mat4.create();
  const local = vec3.transformMat4(vec3.create(), head, inverse);
  return setRestMirroredIn(state, name, { ...bone.rest, translation: [local[0], local[1], local[2]] }, options);
}

export const moveJointCommand = (
  name: string,
  head: Vec3,
  options: RigEditOptions,
  label = `Move "${name}"`,
): Command => ({
  label,
  apply: (s) => moveJointIn(s, name, head, options),
});

// ——— roll ———

/** The bone's roll in degrees: its twist about its own +Y axis, relative to the shortest turn from world +Y. */
export function boneRoll(skeleton: Skeleton, name: string): number {
  const r = matrixToTransform(worldOf(skeleton, name)).rotation as unknown as quat;
  const axis = vec3.transformQuat(vec3.create(), [0, 1, 0], r);
  const swing = quat.rotationTo(quat.create(), [0, 1, 0], axis) as quat;
  const twist = quat.multiply(quat.create(), quat.invert(quat.create(), swing), r);
  const degrees = (2 * Math.atan2(twist[1], twist[3]) * 180) / Math.PI;
  return ((((degrees + 180) % 360) + 360) % 360) - 180;
}

/** Turns a bone about its own +Y axis to the given roll; its children keep their world rest. */
export function setRollIn(state: EditState, name: string, degrees: number, options: RigEditOptions): EditState {
  const { skeleton } = state.rig;
  const i = boneIndex(skeleton, name);
  const bone = skeleton.bones[i];
  const delta = ((degrees - boneRoll(skeleton, name)) * Math.PI) / 180;
  const spin = quat.setAxisAngle(quat.create(), [0, 1, 0], delta);
  const rotation = quat.multiply(quat.create(), bone.rest.rotation, spin);
  quat.normalize(rotation, rotation);
  const children = skeleton.bones
    .filter((b) => b.parent === i)
    .map((b) => ({ name: b.name, world: worldOf(skeleton, b.name) }));
  let next = withRest(state, name, {
    ...bone.rest,
    rotation: [rotation[0], rotation[1], rotation[2], rotation[3]] as Quat,
  });
  for (const child of children) next = withRest(next, child.name, localFor(next.rig.skeleton, name, child.world));
  if (options.mirror) {
    next = mirrorTwinIn(next, name);
    for (const child of children) next = mirrorTwinIn(next, child.name);
  }
  return next;
}

export const setRollCommand = (name: string, degrees: number, options: RigEditOptions): Command => ({
  label: `Roll "${name}" to ${Math.round(degrees * 10) / 10}°`,
  apply: (s) => setRollIn(s, name, degrees, options),
});

// ——— templates ———

export interface Bounds {
  readonly min: Vec3;
  readonly max: Vec3;
}

/**
 * Adds a template skeleton fitted to `bounds`: a humanoid or chain scaled to the box's height, a quadruped
 * to its length along Z; centred over the box, standing on its floor. Names already taken get a number.
 */
export function addTemplateIn(state: EditState, kind: TemplateKind, bounds: Bounds): EditState {
  return { ...state, rig: edits.applyTemplate(state.rig, kind, bounds) };
}

export const addTemplateCommand = (kind: TemplateKind, bounds: Bounds): Command => ({
  label: `Add ${kind} template`,
  apply: (s) => addTemplateIn(s, kind, bounds),
});

/** World-space bounds of every mesh at rest (each placed by its node's rest), or null without meshes. */
export function meshBounds(rig: RigDocument): Bounds | null {
  const world = restWorldMatrices(rig.skeleton);
  const min: Vec3 = [Infinity, Infinity, Infinity];
  const max: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (const inst of rig.instances) {
    const n = boneIndex(rig.skeleton, inst.node);
    const m = n >= 0 ? world.subarray(16 * n, 16 * n + 16) : mat4.create();
    for (const prim of rig.meshes[inst.mesh]?.primitives ?? []) {
      const pos = prim.positions;
      for (let v = 0; v + 2 < pos.length; v += 3) {
        const x = pos[v],
          y = pos[v + 1],
          z = pos[v + 2];
        for (let k = 0; k < 3; k++) {
          const c = m[k] * x + m[4 + k] * y + m[8 + k] * z + m[12 + k];
          if (c < min[k]) min[k] = c;
          if (c > max[k]) max[k] = c;
        }
      }
    }
  }
  return min[0] <= max[0] ? { min, max } : null;
}
