import type { Skeleton } from './rig/skeleton.types';
import type { Skin } from './skin/skin.types';
import type { Mesh, Material, Image } from './mesh/mesh.types';
import type { Clip } from './animation/clip.types';
import type { IkChainSpec } from './ik/ikChain.types';
import type { LibraryPose } from './pose/library';
import type { SpringChainSpec } from './spring/springChain.types';

/** A mesh placed in the scene: it hangs under a bone (its node) and may be skinned. */
export interface MeshInstance {
  /** Name of the bone (scene node) carrying the mesh. */
  readonly node: string;
  /** Index into RigDocument.meshes. */
  readonly mesh: number;
  /** Index into RigDocument.skins, or -1 for a rigid mesh that follows its node. */
  readonly skin: number;
  /** Morph weights of this instance (glTF node.weights), or null to use the mesh defaults. */
  readonly morphWeights: readonly number[] | null;
}

export interface Scene {
  readonly name: string;
  /** Names of the root bones (nodes) of the scene. */
  readonly roots: readonly string[];
}

/**
 * Everything Bonework edits, as plain data. It knows nothing of WebGL, React or glTF-Transform.
 * The skeleton holds every scene node; meshes hang under nodes through `instances`.
 */
export interface RigDocument {
  readonly name: string;
  readonly skeleton: Skeleton;
  readonly skins: readonly Skin[];
  readonly meshes: readonly Mesh[];
  readonly instances: readonly MeshInstance[];
  readonly materials: readonly Material[];
  readonly images: readonly Image[];
  readonly clips: readonly Clip[];
  readonly scenes: readonly Scene[];
  /** Index into scenes of the scene shown and posed by default. */
  readonly scene: number;
  /** IK chains for posing (absent in documents from before IK: none). */
  readonly ikChains?: readonly IkChainSpec[];
  /**
   * Most joint influences per vertex the bind, painting and export keep: 4 (absent: what most engines load)
   * or 8 (exported as JOINTS_1/WEIGHTS_1). A file with 8 opens with 8. See edit/influenceLimit.ts.
   */
  readonly influenceLimit?: 4 | 8;
  /** Named poses, relative to each bone's rest (absent: none; see pose/library.ts). */
  readonly poseLibrary?: readonly LibraryPose[];
  /** Chains marked as spring bones (hair, tails; absent: none; see spring/springChain.types.ts). */
  readonly springChains?: readonly SpringChainSpec[];
}
