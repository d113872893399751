import type { Transform } from './transform';

/**
 * A node of the rig hierarchy. Every node of the scene is a bone of the skeleton, so that
 * anything (a mesh, a sword, a hat) can hang under a joint and follow it in the same pass.
 * Which bones a mesh deforms with is said by a {@link Skin}.
 */
export interface Bone {
  /** Unique within its skeleton; the key that skins, clips and users address it by. */
  readonly name: string;
  /** Index of the parent bone, always lower than this bone's own index; -1 for a root. */
  readonly parent: number;
  /** Rest (bind) local transform, relative to the parent. */
  readonly rest: Transform;
}

/**
 * The skeleton resource: plain, immutable data. Bones are kept parents-before-children
 * (bones[i].parent < i) whatever the order of edits, so one forward pass computes world matrices.
 * Edits are pure functions returning a new Skeleton (see skeleton.ts), which makes undo a pointer swap.
 */
export interface Skeleton {
  readonly bones: readonly Bone[];
}
