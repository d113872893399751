// Bone commands: rename, reparent, delete and set the rest transform of a bone, for the whole document.
// The skeleton edit itself is packages/skeleton's; these keep everything that refers to bones by name
// or by joint index (skins, mesh weights, clips, scenes, hand-set pose) consistent with it.
import { mat4 } from 'gl-matrix';
import {
  boneIndex,
  removeBone,
  renameBone,
  reparentBone,
  restWorldMatrices,
  setRest,
  type Mesh,
  type RigDocument,
  type Scene,
  type Skeleton,
  type Skin,
  type SkinWeights,
  type Transform,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import { CommandError, type Command } from './command';

// ——— rename ———

export function renameBoneIn(state: EditState, from: string, to: string): EditState {
  if (from === to) return state;
  const { rig } = state;
  const skeleton = renameBone(rig.skeleton, from, to);
  const rename = (name: string) => (name === from ? to : name);
  const pose: Record<string, Transform> = {};
  for (const [bone, t] of Object.entries(state.pose)) pose[rename(bone)] = t;
  return {
    rig: {
      ...rig,
      skeleton,
      skins: rig.skins.map((skin) =>
        skin.joints.includes(from) || skin.skeletonRoot === from
          ? { ...skin, joints: skin.joints.map(rename), skeletonRoot: skin.skeletonRoot && rename(skin.skeletonRoot) }
          : skin,
      ),
      instances: rig.instances.map((inst) => (inst.node === from ? { ...inst, node: to } : inst)),
      clips: rig.clips.map((clip) =>
        clip.tracks.some((t) => t.target === from)
          ? { ...clip, tracks: clip.tracks.map((t) => (t.target === from ? { ...t, target: to } : t)) }
          : clip,
      ),
      scenes: rig.scenes.map((scene) =>
        scene.roots.includes(from) ? { ...scene, roots: scene.roots.map(rename) } : scene,
      ),
    },
    pose,
  };
}

// ——— reparent ———

/** Moves a bone under a new parent (null: make it a root), keeping its world rest transform. */
export function reparentBoneIn(state: EditState, name: string, parent: string | null): EditState {
  const { rig } = state;
  const skeleton = reparentBone(rig.skeleton, name, parent);
  if (skeleton === rig.skeleton) return state;
  return { ...state, rig: { ...rig, skeleton, scenes: scenesAfter(rig, skeleton) } };
}

// ——— delete ———

/**
 * Deletes a bone; its children move up to its parent keeping their world rest. Vertices it deformed
 * follow the parent from now on (same rest shape), its animation tracks go. Refused (CommandError) for
 * a bone that carries a mesh, and for a root bone that deforms vertices.
 */
export function deleteBoneIn(state: EditState, name: string): EditState {
  const { rig } = state;
  const k = boneIndex(rig.skeleton, name);
  const bone = rig.skeleton.bones[k];
  const carried = rig.instances.find((inst) => inst.node === name);
  if (carried) {
    throw new CommandError(
      'carries-mesh',
      `"${name}" carries the mesh "${rig.meshes[carried.mesh]?.name ?? carried.mesh}"; it cannot be deleted`,
    );
  }
  const parent = bone && bone.parent >= 0 ? rig.skeleton.bones[bone.parent] : null;
  const skeleton = removeBone(rig.skeleton, name);

  let meshes = rig.meshes;
  const skins = rig.skins.map((skin, skinIndex) => {
    const j = skin.joints.indexOf(name);
    if (j < 0) return skin.skeletonRoot === name ? { ...skin, skeletonRoot: parent?.name ?? null } : skin;
    if (!parent)
      throw new CommandError('root-joint', `"${name}" is a root bone that deforms a mesh; it cannot be deleted`);
    const p = skin.joints.indexOf(parent.name);
    const skeletonRoot = skin.skeletonRoot === name ? parent.name : skin.skeletonRoot;
    if (p < 0) {
      // The parent takes the joint's place. Its inverse bind is chosen so that the bind shape stays:
      // B_parent = B_bone · L_bone⁻¹, hence IBM_parent = L_bone · IBM_bone.
      const inverseBindMatrices = skin.inverseBindMatrices.slice();
      const local = mat4.fromRotationTranslationScale(
        mat4.create(),
        bone.rest.rotation,
        bone.rest.translation,
        bone.rest.scale,
      );
      const ibm = inverseBindMatrices.subarray(16 * j, 16 * j + 16);
      mat4.multiply(ibm, local, ibm);
      return {
        ...skin,
        joints: skin.joints.map((n) => (n === name ? parent.name : n)),
        inverseBindMatrices,
        skeletonRoot,
      };
    }
    // The parent is a joint already: its vertices take over the bone's weights and the joint goes.
    meshes = meshesOfSkin(rig, skinIndex).reduce(
      (list, m) =>
        replaceAt(
          list,
          m,
          mapWeights(list[m], (w) => mergeJoint(w, j, p)),
        ),
      meshes,
    );
    const inverseBindMatrices = new Float32Array(skin.inverseBindMatrices.length - 16);
    inverseBindMatrices.set(skin.inverseBindMatrices.subarray(0, 16 * j));
    inverseBindMatrices.set(skin.inverseBindMatrices.subarray(16 * j + 16), 16 * j);
    return { ...skin, joints: skin.joints.filter((n) => n !== name), inverseBindMatrices, skeletonRoot };
  });

  const pose: Record<string, Transform> = { ...state.pose };
  delete pose[name];
  return {
    rig: {
      ...rig,
      skeleton,
      skins,
      meshes,
      clips: rig.clips.map((clip) =>
        clip.tracks.some((t) => t.target === name)
          ? { ...clip, tracks: clip.tracks.filter((t) => t.target !== name) }
          : clip,
      ),
      scenes: scenesAfter(rig, skeleton),
    },
    pose,
  };
}

/** Indices of the meshes drawn with skin `skinIndex`. */
function meshesOfSkin(rig: RigDocument, skinIndex: number): number[] {
  return [...new Set(rig.instances.filter((i) => i.skin === skinIndex).map((i) => i.mesh))];
}

function replaceAt<T>(list: readonly T[], i: number, value: T): readonly T[] {
  const copy = list.slice();
  copy[i] = value;
  return copy;
}

function mapWeights(mesh: Mesh, f: (w: SkinWeights) => SkinWeights): Mesh {
  return { ...mesh, primitives: mesh.primitives.map((prim) => (prim.skin ? { ...prim, skin: f(prim.skin) } : prim)) };
}

/**
 * Weights with joint `from` merged into joint `into`, and joint indices above `from` shifted down by one
 * (the joint leaves the skin). Where a vertex then names `into` twice, the weights are added into the first.
 */
export function mergeJoint(w: SkinWeights, from: number, into: number): SkinWeights {
  const joints = new Uint16Array(w.joints.length);
  const weights = w.weights.slice();
  const target = into > from ? into - 1 : into;
  const n = w.influences;
  for (let v = 0; v < joints.length; v += n) {
    let first = -1;
    for (let i = v; i < v + n; i++) {
      const jt = w.joints[i];
      const mapped = jt === from ? target : jt > from ? jt - 1 : jt;
      joints[i] = mapped;
      if (mapped !== target || weights[i] === 0) continue;
      if (first < 0) first = i;
      else {
        weights[first] += weights[i];
        weights[i] = 0;
        joints[i] = 0;
      }
    }
  }
  return { influences: w.influences, joints, weights };
}

// ——— rest transform ———

/**
 * Sets a bone's rest (local) transform. With `rebind` (Edit mode) the inverse bind matrices of every
 * joint whose world rest moved are updated so that the mesh keeps its rest shape:
 * B_new · IBM_new = B_old · IBM_old. Without it (Object mode) the mesh follows the bones.
 */
export function setBoneRestIn(state: EditState, name: string, rest: Transform, rebind: boolean): EditState {
  const { rig } = state;
  const skeleton = setRest(rig.skeleton, name, rest);
  const skins = rebind ? rig.skins.map((skin) => rebindSkin(skin, rig.skeleton, skeleton)) : rig.skins;
  return { ...state, rig: { ...rig, skeleton, skins } };
}

function rebindSkin(skin: Skin, before: Skeleton, after: Skeleton): Skin {
  const oldWorld = restWorldMatrices(before);
  const newWorld = restWorldMatrices(after);
  let inverseBindMatrices: Float32Array | null = null;
  const correction = mat4.create();
  skin.joints.forEach((joint, j) => {
    const b = boneIndex(after, joint);
    const bOld = boneIndex(before, joint);
    if (b < 0 || bOld < 0) return;
    const o = oldWorld.subarray(16 * bOld, 16 * bOld + 16);
    const n = newWorld.subarray(16 * b, 16 * b + 16);
    if (o.every((x, i) => x === n[i])) return;
    inverseBindMatrices ??= skin.inverseBindMatrices.slice();
    const ibm = inverseBindMatrices.subarray(16 * j, 16 * j + 16);
    mat4.invert(correction, n);
    mat4.multiply(correction, correction, o);
    mat4.multiply(ibm, correction, ibm);
  });
  return inverseBindMatrices ? { ...skin, inverseBindMatrices } : skin;
}

// ——— scenes ———

/**
 * Scene roots after a skeleton edit: roots that are still roots keep their place, and bones that became
 * roots join the scenes they belonged to (through their old root).
 */
function scenesAfter(rig: RigDocument, skeleton: Skeleton): readonly Scene[] {
  const newRoots = skeleton.bones.filter((b) => b.parent < 0).map((b) => b.name);
  const oldTop = topAncestors(rig.skeleton);
  return rig.scenes.map((scene) => {
    const member = (bone: string) => scene.roots.includes(oldTop.get(bone) ?? '');
    const kept = scene.roots.filter((r) => newRoots.includes(r));
    const joined = newRoots.filter((r) => !kept.includes(r) && member(r));
    const roots = [...kept, ...joined];
    return roots.length === scene.roots.length && roots.every((r, i) => r === scene.roots[i])
      ? scene
      : { ...scene, roots };
  });
}

function topAncestors(s: Skeleton): Map<string, string> {
  const top: string[] = [];
  s.bones.forEach((b, i) => (top[i] = b.parent < 0 ? b.name : top[b.parent]));
  return new Map(s.bones.map((b, i) => [b.name, top[i]]));
}

// ——— as commands ———

export const renameBoneCommand = (from: string, to: string): Command => ({
  label: `Rename "${from}" to "${to}"`,
  apply: (s) => renameBoneIn(s, from, to),
});

export const reparentBoneCommand = (name: string, parent: string | null): Command => ({
  label: parent ? `Parent "${name}" to "${parent}"` : `Unparent "${name}"`,
  apply: (s) => reparentBoneIn(s, name, parent),
});

export const deleteBoneCommand = (name: string): Command => ({
  label: `Delete "${name}"`,
  apply: (s) => deleteBoneIn(s, name),
});

export const setBoneRestCommand = (name: string, rest: Transform, rebind: boolean): Command => ({
  label: `Set rest of "${name}"`,
  apply: (s) => setBoneRestIn(s, name, rest, rebind),
});
