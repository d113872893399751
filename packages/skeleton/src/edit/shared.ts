// What several document edits need: scene roots after a skeleton edit, skins rebound after a rest change.
import { mat4 } from 'gl-matrix';
import type { RigDocument, Scene } from '../document';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import type { Skin } from '../skin/skin.types';

export function replaceAt<T>(list: readonly T[], i: number, value: T): readonly T[] {
  const copy = list.slice();
  copy[i] = value;
  return copy;
}

/**
 * Scene roots after a skeleton edit: roots that are still roots keep their place, and bones that became
 * roots join the scenes they belonged to (through their old root).
 */
export function scenesAfter(doc: RigDocument, skeleton: Skeleton): readonly Scene[] {
  const newRoots = skeleton.bones.filter((b) => b.parent < 0).map((b) => b.name);
  const oldTop = topAncestors(doc.skeleton);
  return doc.scenes.map((scene) => {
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

/** Adds a root to the shown scene (creating one when there is none), so that it is drawn and exported. */
export function withSceneRoot(doc: RigDocument, root: string): RigDocument {
  const scenes = doc.scenes.length ? doc.scenes : [{ name: 'Scene', roots: [] }];
  const index = Math.min(Math.max(doc.scene, 0), scenes.length - 1);
  return {
    ...doc,
    scene: index,
    scenes: scenes.map((s, i) => (i === index ? { ...s, roots: [...s.roots, root] } : s)),
  };
}

/**
 * The skins after the skeleton went from `before` to `after`, with the inverse bind matrices of every joint
 * whose world rest moved corrected so that the meshes keep their rest shape: B_new · IBM_new = B_old · IBM_old.
 * Skins with no moved joint are kept as they are (same object).
 */
export function rebindSkins(skins: readonly Skin[], before: Skeleton, after: Skeleton): readonly Skin[] {
  if (skins.length === 0 || before === after) return skins;
  const oldWorld = restWorldMatrices(before);
  const newWorld = restWorldMatrices(after);
  const correction = mat4.create();
  let changed = false;
  const result = skins.map((skin) => {
    let inverseBindMatrices: Float32Array | null = null;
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
    if (!inverseBindMatrices) return skin;
    changed = true;
    return { ...skin, inverseBindMatrices };
  });
  return changed ? result : skins;
}

/** World rest matrix of one bone (a copy, 16 floats). */
export function restWorldOf(skeleton: Skeleton, name: string): Float32Array {
  const i = boneIndex(skeleton, name);
  return restWorldMatrices(skeleton).slice(16 * i, 16 * i + 16);
}
