import type { Vec3 } from '../rig/transform';

/** A deforming bone as a line segment in the mesh's space: from its joint (head) to its tip (tail). */
export interface BoneSegment {
  readonly name: string;
  readonly head: Vec3;
  readonly tail: Vec3;
}

/**
 * What a bind works on: plain typed arrays, so that it runs in Node and in a Web Worker alike.
 * The joint index of a weight is the index of its bone in `bones`.
 */
export interface BindInput {
  /** xyz per vertex, in the same space as `bones`. */
  readonly positions: Float32Array;
  /** Triangle list; null means non-indexed (vertices 0,1,2 form the first triangle). */
  readonly indices: Uint32Array | null;
  readonly bones: readonly BoneSegment[];
}

/** Something that says "stop": an AbortSignal fits, so does `{ aborted: false }` flipped later. */
export interface CancelSignal {
  readonly aborted: boolean;
}

export interface AutomaticWeightsOptions {
  /** Called after bone `boneIndex` (0-based) of `boneCount` has been solved; the last call is (boneCount-1, boneCount). */
  onProgress?(boneIndex: number, boneCount: number): void;
  /** Checked before each bone and during each solve; when set, the bind stops with a {@link CancelledError}. */
  signal?: CancelSignal;
  /** Vertices closer than this are welded into one (default: 1e-6 of the bounding-box diagonal). */
  weldEpsilon?: number;
  /** Influences below this share of a vertex's total are dropped before renormalizing (default 0.01). */
  minWeight?: number;
  /** Each bone's solve stops when no vertex would move by more than this in a Jacobi step (default 1e-5). */
  tolerance?: number;
  /**
   * Each bone's system is solved only within this many screening lengths (local distances to the bones)
   * of the vertices it heats, where its weight exceeds about exp(-radius) (default 8). Infinity solves the
   * whole mesh per bone, as Blender does, at several times the cost.
   */
  regionRadius?: number;
  /** Subdivide a mesh that is coarse next to its bones before solving (default true; see refineForHeat). */
  refine?: boolean;
  /** Influences kept per vertex: 4 (default) or 8, the document's influence limit. */
  influences?: 4 | 8;
}
