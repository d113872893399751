import type { Vec3 } from '@bonework/skeleton';
import type { GizmoSpec } from './gizmo/layout';

/** Named apart from @bonework/skeleton's SkinningMethod ('dualQuaternion'); the viewport spells it 'dual-quaternion'. */
export type ViewSkinningMethod = 'linear' | 'dual-quaternion';

/** What the viewport shows; plain data so the editor can keep it in its store. */
export interface ViewState {
  /** One method for every mesh, or per mesh index (meshes not named use linear). */
  readonly skinning: ViewSkinningMethod | Readonly<Record<number, ViewSkinningMethod>>;
  readonly weights:
    { readonly mode: 'off' } | { readonly mode: 'bone'; readonly bone: string } | { readonly mode: 'all' };
  readonly bones: {
    readonly visible: boolean;
    /** Bones drawn over the mesh (depth cleared before the bone pass). */
    readonly xray: boolean;
    readonly style: 'octahedral' | 'stick';
    /** Width of the drawn bones and joints, times the usual (1 when absent). */
    readonly size?: number;
    readonly selected: readonly string[];
    readonly active: string | null;
  };
  readonly wireframe: boolean;
  readonly flatShading: boolean;
  readonly grid: boolean;
  /** The transform gizmo, drawn over everything at a constant screen size (gizmo/layout.ts); none when absent. */
  readonly gizmo?: GizmoSpec | null;
  /**
   * Addition for tests and thumbnails: draw every mesh flat white and unlit on black, nothing else
   * (no grid, bones, wireframe), so the canvas holds the exact silhouette.
   */
  readonly silhouette?: boolean;
  /** IK handles (Pose mode): small spheres drawn over everything at world points; a pinned tip is red. */
  readonly ikHandles?: readonly IkHandleView[];
  /** Vertex marks (Weight Paint's selected vertices): small dots over everything at world points, xyz each. */
  readonly vertexMarks?: Float32Array;
  /** Addition: clear colour (linear RGBA 0..1); a dark grey by default. */
  readonly background?: readonly [number, number, number, number];
  /** Onion skin: the model at other times, drawn tinted and see-through over the current pose; none when absent. */
  readonly onionSkin?: OnionSkinView | null;
  /** Motion paths of bones, drawn over the model (lines, frame dots, key dots); none when absent. */
  readonly motionPaths?: readonly MotionPathView[];
}

/**
 * One onion-skin ghost: the document posed at another time by the same runtime (its skin matrices copied out),
 * drawn by the same skinning shader into a joint texture of its own. The renderer uploads the joints only when
 * `version` changes, so a still playhead costs one draw per ghost and no upload.
 */
export interface GhostView {
  /** World matrix per bone, 16 floats each (mesh node matrices; bones-only ghosts). */
  readonly world: Float32Array;
  /** T_j per instance, as `RigRuntimeLike.skinMatrices` gives (empty for a rigid instance). */
  readonly skinMatrices: readonly Float32Array[];
  /** Morph weights per mesh node (bone index). */
  readonly morphWeights: ReadonlyMap<number, Float32Array>;
  /** Changes whenever the arrays above were rewritten. */
  readonly version: number;
  /** Linear RGB 0..1. */
  readonly color: readonly [number, number, number];
  /** 0..1. */
  readonly opacity: number;
}

export interface OnionSkinView {
  /** Drawn in order: put the farthest first, so the nearer ghosts blend over them. */
  readonly ghosts: readonly GhostView[];
  /** Ghost bones instead of ghost meshes (cheaper on big meshes). */
  readonly bonesOnly?: boolean;
}

export interface MotionPathView {
  /** World xyz per sampled frame, in time order (a line through them). */
  readonly points: Float32Array;
  /** World xyz of each key, drawn as larger dots. */
  readonly keys: Float32Array;
  /** Index of the sample at the playhead (drawn brighter), or -1. */
  readonly current?: number;
  /** Linear RGB 0..1. */
  readonly color: readonly [number, number, number];
}

export interface IkHandleView {
  readonly position: ArrayLike<number>;
  readonly kind: 'tip' | 'pole';
  readonly pinned: boolean;
}

export const DEFAULT_VIEW: ViewState = {
  skinning: 'linear',
  weights: { mode: 'off' },
  bones: { visible: true, xray: false, style: 'octahedral', selected: [], active: null },
  wireframe: false,
  flatShading: false,
  grid: true,
};

/** A ray hit on the posed mesh. */
export interface MeshHit {
  /** Index into RigDocument.instances. */
  readonly instance: number;
  readonly primitive: number;
  readonly triangle: number;
  /** Weights of the triangle's three vertices at the hit point (they sum to 1). */
  readonly barycentric: [number, number, number];
  /** World-space entry point. */
  readonly point: Vec3;
  /** The vertex of the hit triangle closest to the point (a vertex index of the primitive). */
  readonly nearestVertex: number;
  /** Where the ray leaves the mesh again: the next back-facing hit of the same instance, or null. */
  readonly exitPoint: Vec3 | null;
  /** Distance along the ray from the camera to the point, in world units. */
  readonly distance: number;
}

/**
 * The part of @bonework/skeleton's `RigRuntime` the renderer reads. Declared structurally so the
 * renderer stays decoupled from how the runtime is built (and tests can pass a runtime of their own).
 */
/** Which faces a pick may hit: those drawn (culled back faces are not), or every face of the solid. */
export type PickSides = 'drawn' | 'both';

export interface RigRuntimeLike {
  readonly pose: {
    /** World matrices, 16 floats per bone, in skeleton bone order. */
    readonly world: Float32Array;
    /** Morph weights per mesh node (bone index). */
    readonly morphWeights: ReadonlyMap<number, Float32Array>;
  };
  /** Skin matrices T_j = N⁻¹·B_j·IBM_j of a skinned instance, 16 floats per joint. */
  skinMatrices(instanceIndex: number): Float32Array;
  /** World-space posed vertices of one primitive (morphs, skinning or rigid attachment). */
  skinPrimitive(
    instanceIndex: number,
    primitiveIndex: number,
    outPositions: Float32Array,
    outNormals: Float32Array | null,
    method?: 'linear' | 'dualQuaternion',
  ): void;
}
