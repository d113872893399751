// Skeleton edits: pure functions from Skeleton to a new Skeleton. Every edit is O(bones) at most,
// and the result is always ordered parents-before-children (bones[i].parent < i).
import { mat4 } from 'gl-matrix';
import { SkeletonError } from '../errors';
import { createMat4, matrixToTransform, transformToMatrix } from '../math/transform';
import type { Bone, Skeleton } from './skeleton.types';
import { IDENTITY_TRANSFORM, type Transform } from './transform';

/** A bone as the caller writes it: the parent by name (null for a root), rest defaulting to identity. */
export interface BoneSpec {
  readonly name: string;
  readonly parent: string | null;
  readonly rest?: Transform;
}

// Skeletons are immutable, so the name index of each one can be cached for its lifetime.
const nameIndexCache = new WeakMap<Skeleton, Map<string, number>>();

function nameIndex(s: Skeleton): Map<string, number> {
  let index = nameIndexCache.get(s);
  if (!index) {
    index = new Map(s.bones.map((b, i) => [b.name, i]));
    nameIndexCache.set(s, index);
  }
  return index;
}

/** Index of the bone called `name`, or -1. */
export function boneIndex(s: Skeleton, name: string): number {
  return nameIndex(s).get(name) ?? -1;
}

/** The bone called `name`; throws `SkeletonError('unknown-bone')` when there is none. */
export function getBone(s: Skeleton, name: string): Bone {
  return s.bones[requireBone(s, name)];
}

function requireBone(s: Skeleton, name: string): number {
  const i = boneIndex(s, name);
  if (i < 0) throw new SkeletonError('unknown-bone', `no bone named "${name}"`, name);
  return i;
}

function requireParent(s: Skeleton, parent: string | null, child: string): number {
  if (parent === null) return -1;
  const i = boneIndex(s, parent);
  if (i < 0) throw new SkeletonError('unknown-parent', `parent "${parent}" of "${child}" does not exist`, child);
  return i;
}

function checkNewName(taken: ReadonlyMap<string, unknown>, name: string): void {
  if (typeof name !== 'string' || name === '')
    throw new SkeletonError('empty-name', 'a bone name must be a non-empty string', name);
  if (taken.has(name)) throw new SkeletonError('duplicate-name', `a bone named "${name}" already exists`, name);
}

/**
 * A permutation of 0..n-1 in which every parent comes before its children, keeping the given order
 * wherever it is already valid (so that a re-sort moves as few bones as possible). O(n).
 */
function parentsFirst(parents: ArrayLike<number>, names: ArrayLike<string>): number[] {
  const n = parents.length;
  const state = new Uint8Array(n); // 0 unvisited, 1 on the current ancestor chain, 2 placed
  const order: number[] = [];
  const chain: number[] = [];
  for (let i = 0; i < n; i++) {
    for (let j = i; j !== -1 && state[j] !== 2; j = parents[j]) {
      if (state[j] === 1) throw new SkeletonError('cycle', `bone "${names[j]}" would be its own ancestor`, names[j]);
      state[j] = 1;
      chain.push(j);
    }
    while (chain.length) {
      const k = chain.pop()!;
      state[k] = 2;
      order.push(k);
    }
  }
  return order;
}

/** Bones listed in any order with parent indices into that list, put into parents-first order. */
function ordered(names: string[], parents: number[], rests: Transform[]): Skeleton {
  const order = parentsFirst(parents, names);
  const newIndex = new Int32Array(order.length);
  order.forEach((old, i) => (newIndex[old] = i));
  const bones = order.map((old): Bone => ({
    name: names[old],
    parent: parents[old] < 0 ? -1 : newIndex[parents[old]],
    rest: rests[old],
  }));
  return { bones };
}

/** A skeleton from bone specs in any order (parents may come after their children). */
export function createSkeleton(specs: readonly BoneSpec[]): Skeleton {
  const index = new Map<string, number>();
  for (const spec of specs) {
    checkNewName(index, spec.name);
    index.set(spec.name, index.size);
  }
  const parents = specs.map((spec) => {
    if (spec.parent === null) return -1;
    const p = index.get(spec.parent);
    if (p === undefined) {
      throw new SkeletonError('unknown-parent', `parent "${spec.parent}" of "${spec.name}" does not exist`, spec.name);
    }
    return p;
  });
  return ordered(
    specs.map((s) => s.name),
    parents,
    specs.map((s) => s.rest ?? IDENTITY_TRANSFORM),
  );
}

/** Adds a bone at the end (its parent is already earlier, so the order stays valid). */
export function addBone(s: Skeleton, spec: BoneSpec): Skeleton {
  checkNewName(nameIndex(s), spec.name);
  const parent = requireParent(s, spec.parent, spec.name);
  return { bones: [...s.bones, { name: spec.name, parent, rest: spec.rest ?? IDENTITY_TRANSFORM }] };
}

/** Removes a bone; its children move to its parent and keep their world rest transform. */
export function removeBone(s: Skeleton, name: string): Skeleton {
  const k = requireBone(s, name);
  const removed = s.bones[k];
  const removedLocal = transformToMatrix(removed.rest, createMat4());
  const childLocal = createMat4();
  const bones: Bone[] = [];
  for (let i = 0; i < s.bones.length; i++) {
    if (i === k) continue;
    const bone = s.bones[i];
    if (bone.parent === k) {
      // The child's new local rest is the removed bone's local rest followed by its own.
      transformToMatrix(bone.rest, childLocal);
      mat4.multiply(childLocal, removedLocal, childLocal);
      bones.push({ name: bone.name, parent: removed.parent, rest: matrixToTransform(childLocal) });
    } else {
      bones.push(bone.parent > k ? { ...bone, parent: bone.parent - 1 } : bone);
    }
  }
  return { bones };
}

export function renameBone(s: Skeleton, oldName: string, newName: string): Skeleton {
  const k = requireBone(s, oldName);
  if (oldName === newName) return s;
  checkNewName(nameIndex(s), newName);
  const bones = s.bones.slice();
  bones[k] = { ...bones[k], name: newName };
  return { bones };
}

/** World rest matrix of one bone, by walking up its ancestor chain (O(depth)). */
function restWorldOf(s: Skeleton, i: number): Float64Array {
  const world = createMat4();
  const local = createMat4();
  for (let j = i; j !== -1; j = s.bones[j].parent) {
    transformToMatrix(s.bones[j].rest, local);
    mat4.multiply(world, local, world);
  }
  return world;
}

/** Moves a bone (with its subtree) under a new parent, or to the root, keeping its world rest transform. */
export function reparentBone(s: Skeleton, name: string, newParent: string | null): Skeleton {
  const k = requireBone(s, name);
  const p = requireParent(s, newParent, name);
  for (let j = p; j !== -1; j = s.bones[j].parent) {
    if (j === k) throw new SkeletonError('cycle', `"${newParent}" is "${name}" or one of its descendants`, name);
  }
  if (p === s.bones[k].parent) return s;
  const local = restWorldOf(s, k);
  if (p >= 0) {
    const parentWorld = restWorldOf(s, p);
    if (!mat4.invert(parentWorld, parentWorld)) {
      throw new SkeletonError('singular-rest', `"${newParent}" has a zero-scale rest transform`, newParent);
    }
    mat4.multiply(local, parentWorld, local);
  }
  const bones = s.bones.slice();
  bones[k] = { name, parent: p, rest: matrixToTransform(local) };
  if (p < k) return { bones };
  return ordered(
    bones.map((b) => b.name),
    bones.map((b) => b.parent),
    bones.map((b) => b.rest),
  );
}

/** Changes a bone's rest (bind) local transform; its children follow (their local rests are unchanged). */
export function setRest(s: Skeleton, name: string, rest: Transform): Skeleton {
  const k = requireBone(s, name);
  const bones = s.bones.slice();
  bones[k] = { ...bones[k], rest };
  return { bones };
}

/** World rest matrix of every bone, 16 floats (column-major) per bone. */
export function restWorldMatrices(s: Skeleton): Float32Array {
  const n = s.bones.length;
  const world = new Float64Array(16 * n);
  const local = createMat4();
  for (let i = 0; i < n; i++) {
    const bone = s.bones[i];
    const out = world.subarray(16 * i, 16 * i + 16);
    transformToMatrix(bone.rest, local);
    if (bone.parent < 0) mat4.copy(out, local);
    else mat4.multiply(out, world.subarray(16 * bone.parent, 16 * bone.parent + 16), local);
  }
  return Float32Array.from(world);
}
