/**
 * A skin: which bones deform a mesh, and their inverse bind matrices.
 * Joints are addressed by bone name so that edits which reorder the skeleton never break it.
 */
export interface Skin {
  readonly name: string;
  /** Bone names, in the order the mesh's joint indices refer to. */
  readonly joints: readonly string[];
  /** 16 floats (column-major) per joint. A missing glTF accessor means identity. */
  readonly inverseBindMatrices: Float32Array;
  /** glTF `skin.skeleton`: the common root, informational. */
  readonly skeletonRoot: string | null;
}
