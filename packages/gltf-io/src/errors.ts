/**
 * Typed errors for broken glTF input. Every check that rejects a file throws a `GltfError` whose one-line
 * message starts with the glTF JSON path of the offending part, e.g.
 * `accessors[12]: reads 4096 bytes past the end of bufferViews[3]`.
 */

export type GltfErrorCode =
  /** The file or one of its resources ends before the data it declares. */
  | 'truncated'
  /** The GLB header does not start with "glTF". */
  | 'bad-magic'
  /** GLB container version or `asset.version` is not glTF 2.0. */
  | 'bad-version'
  /** The JSON text (or JSON chunk) is not valid UTF-8 JSON, or its root is not an object. */
  | 'bad-json'
  /** A read reaches past the end of the bufferView or buffer it names. */
  | 'out-of-bounds'
  /** An index names an object that does not exist (or is not an index at all). */
  | 'bad-reference'
  /** A JOINTS_n value is not below the joint count of the skin. */
  | 'joint-out-of-range'
  /** A WEIGHTS_n value is NaN or negative, or a vertex has only zero weights. */
  | 'bad-weights'
  /** A node is its own ancestor. */
  | 'node-cycle'
  /** A node is the child of two nodes. */
  | 'multiple-parents'
  /** An external buffer or image is not among the files given. */
  | 'missing-resource'
  /** A malformed `data:` URI. */
  | 'bad-uri'
  /** An `http(s)` (or other scheme) URI: nothing is fetched from the network. */
  | 'network-uri'
  /** A relative URI that resolves outside the folder of the .gltf (`..`, an absolute path, a symlink out). */
  | 'outside-folder'
  /** `extensionsRequired` names an extension the importer cannot read. */
  | 'unsupported-extension'
  /** A count no real file of this size could back (an accessor claiming 2³¹ elements). */
  | 'absurd-count'
  /** Two counts that must agree do not (IBM count vs joints, animation output vs input, attribute counts). */
  | 'count-mismatch'
  /** Nesting no real file reaches (a node chain 50,000 deep, extras nested 200,000 deep): refused before anything recurses. */
  | 'too-deep'
  /** Animation data a sampler cannot use (times not finite or decreasing, wrong output type). */
  | 'bad-animation'
  /** Anything else that breaks the glTF 2.0 schema in a way a loader would trip over. */
  | 'invalid';

export class GltfError extends Error {
  override readonly name = 'GltfError';

  /**
   * @param code  what kind of breakage
   * @param path  glTF JSON path of the part, e.g. `accessors[12]` or `meshes[0].primitives[1].attributes.JOINTS_0`;
   *              for the GLB container, `glb` or `glb.chunks[1]`
   * @param detail what is wrong with it, without the path
   */
  constructor(
    readonly code: GltfErrorCode,
    readonly path: string,
    detail: string,
  ) {
    super(oneLine(path ? `${path}: ${detail}` : detail));
  }
}

export function isGltfError(error: unknown): error is GltfError {
  return error instanceof GltfError;
}

/** Messages come partly from the file (names, URIs): keep them on one line and short. */
function oneLine(text: string): string {
  const flat = text.replace(/\s+/g, ' ').trim();
  return flat.length > 300 ? flat.slice(0, 297) + '...' : flat;
}
