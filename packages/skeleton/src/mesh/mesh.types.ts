/** Per-vertex skin data: `influences` joint/weight pairs per vertex (4, or 8 for two glTF sets). */
export interface SkinWeights {
  readonly influences: 4 | 8;
  /** Joint indices into the skin's `joints` list; length = vertexCount * influences. */
  readonly joints: Uint16Array;
  /** Weights, length = vertexCount * influences; each vertex sums to 1. */
  readonly weights: Float32Array;
}

/** A morph target: per-vertex deltas added to the base attributes before skinning. */
export interface MorphTarget {
  readonly positions: Float32Array | null;
  readonly normals: Float32Array | null;
}

/** One drawable piece of a mesh (a glTF primitive, triangles). */
export interface Primitive {
  readonly vertexCount: number;
  /** xyz per vertex. */
  readonly positions: Float32Array;
  /** xyz per vertex, or null when the file has none (the renderer computes flat ones). */
  readonly normals: Float32Array | null;
  /** uv per vertex (TEXCOORD_0) or null. */
  readonly uvs: Float32Array | null;
  /** Triangle list; null means non-indexed (vertices 0,1,2 form the first triangle). */
  readonly indices: Uint32Array | null;
  readonly skin: SkinWeights | null;
  readonly morphTargets: readonly MorphTarget[];
  /** Index into the document's materials, or -1 for the default material. */
  readonly material: number;
}

export interface Mesh {
  readonly name: string;
  readonly primitives: readonly Primitive[];
  /** Default morph target weights (one per target). */
  readonly morphWeights: readonly number[];
}

/** The part of a glTF material the renderer draws with; the rest is kept by gltf-io. */
export interface Material {
  readonly name: string;
  readonly baseColorFactor: [number, number, number, number];
  /** Index into the document's images, or -1. */
  readonly baseColorTexture: number;
  readonly doubleSided: boolean;
}

export interface Image {
  readonly name: string;
  readonly mimeType: string;
  readonly data: Uint8Array;
}
