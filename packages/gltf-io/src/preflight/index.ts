/**
 * Structural preflight for untrusted glTF input: run before glTF-Transform parses anything, it turns every
 * defect that would make a loader crash, hang or allocate absurdly into a GltfError naming the part.
 *
 * Errors: broken containers, JSON, references, byte ranges, hierarchy, skins, animations, required extensions.
 * Left to the importer to fix: weights that do not sum to 1, IBM accessors with more matrices than joints.
 */
import { GltfError } from '../errors';
import { type ResourceLookup } from '../resources';
import { checkAccessors, checkFiniteFloats } from './accessors';
import { checkAnimations } from './animations';
import { checkBufferViews, checkImages, resolveBuffers } from './buffers';
import {
  checkExtensionReferences,
  checkMeshopt,
  checkRequiredExtensions,
  decodeMeshopt,
  SUPPORTED_EXTENSIONS,
  type MeshoptDecoderLike,
} from './extensions';
import { looksLikeGlb, parseJsonBytes, preflightGlb } from './glb';
import { checkHierarchy } from './hierarchy';
import { arrayAt, checkJsonDepth, describe, fail, isObject, objectAt, type Json } from './json';
import {
  checkCameras,
  checkMaterials,
  checkMeshes,
  checkNodes,
  checkScenes,
  checkSkins,
  checkTextures,
} from './references';
import { checkInverseBindMatrices, checkSkinnedPrimitives } from './skinning';

export { preflightGlb, looksLikeGlb } from './glb';
export { SUPPORTED_EXTENSIONS, type MeshoptDecoderLike } from './extensions';

export interface PreflightOptions {
  /** Extensions the importer reads; `extensionsRequired` outside it is an error. Default: SUPPORTED_EXTENSIONS. */
  readonly supportedExtensions?: ReadonlySet<string>;
  /**
   * Decodes EXT_meshopt_compression views so that their values are checked too. Without it the preflight
   * checks the layout of meshopt files but cannot look at their compressed values.
   */
  readonly meshoptDecoder?: MeshoptDecoderLike;
}

const COLLECTIONS = [
  'accessors',
  'animations',
  'buffers',
  'bufferViews',
  'cameras',
  'images',
  'materials',
  'meshes',
  'nodes',
  'samplers',
  'scenes',
  'skins',
  'textures',
] as const;

/** Loaders copy accessors out of their buffers: allow generous slack over the file, never orders of magnitude. */
const BUDGET_SLACK_BYTES = 64 * 2 ** 20;
const BUDGET_FACTOR = 16;
/**
 * Primitives that share accessors (submeshes over one vertex list are common) each get their own arrays: what
 * they expand to may exceed the file's budget up to this much, which a tab or the CLI still holds comfortably.
 */
const EXPANSION_FLOOR_BYTES = 512 * 2 ** 20;

/**
 * Checks a parsed glTF JSON document and the bytes it refers to. `bin` is the GLB BIN chunk (or null),
 * `resources` the external files. Throws a GltfError on the first defect.
 */
export function preflightJson(
  json: unknown,
  resources: ResourceLookup,
  bin: Uint8Array | null,
  options: PreflightOptions = {},
): void {
  checkJsonDepth(json);
  const root = checkShape(json);
  checkRequiredExtensions(root, options.supportedExtensions ?? SUPPORTED_EXTENSIONS);
  const fileBuffers = resolveBuffers(root, resources, bin);
  checkBufferViews(root);
  checkImages(root, resources);
  const bufferBytes = fileBuffers.reduce((sum, data) => sum + (data?.length ?? 0), 0);
  const budget = BUDGET_SLACK_BYTES + BUDGET_FACTOR * bufferBytes;
  checkMeshopt(root, fileBuffers, budget);
  const buffers = options.meshoptDecoder
    ? decodeMeshopt(root, fileBuffers, options.meshoptDecoder, budget)
    : fileBuffers;
  const accessors = checkAccessors(root, buffers, budget);
  checkMaterials(root);
  checkTextures(root);
  checkCameras(root);
  checkMeshes(root, accessors, buffers, Math.max(budget, EXPANSION_FLOOR_BYTES));
  checkNodes(root);
  checkSkins(root, accessors, buffers);
  checkScenes(root, checkHierarchy(root));
  checkExtensionReferences(root);
  checkSkinnedPrimitives(root, accessors, buffers);
  checkInverseBindMatrices(root, accessors, buffers);
  const keysChecked = checkAnimations(root, accessors, buffers);
  checkFiniteFloats(accessors, buffers, keysChecked);
}

export type PreflightInput =
  Uint8Array | { readonly json: unknown; readonly resources?: ResourceLookup; readonly bin?: Uint8Array | null };

/**
 * Convenience over both steps. `input` is GLB bytes, .gltf bytes (JSON text, resolved against `resources`),
 * or already parsed JSON with its resources. Returns the parsed JSON and the BIN chunk.
 */
export function preflight(
  input: PreflightInput,
  resources: ResourceLookup = new Map(),
  options: PreflightOptions = {},
): { json: unknown; bin: Uint8Array | null } {
  if (input instanceof Uint8Array) {
    const { json, bin } = splitGltfBytes(input);
    preflightJson(json, resources, bin, options);
    return { json, bin };
  }
  const bin = input.bin ?? null;
  preflightJson(input.json, input.resources ?? resources, bin, options);
  return { json: input.json, bin };
}

/**
 * The JSON and BIN chunk of file bytes: a GLB's container is checked and split, a .gltf's text parsed.
 * Throws a GltfError for a broken container or JSON; the JSON's content is not checked yet.
 */
export function splitGltfBytes(bytes: Uint8Array): { json: unknown; bin: Uint8Array | null } {
  if (looksLikeGlb(bytes) || !startsLikeJson(bytes)) return preflightGlb(bytes);
  return { json: parseJsonBytes(bytes), bin: null };
}

/** A .gltf file starts with `{` (or, broken, `[`) after optional whitespace or a UTF-8 BOM. */
function startsLikeJson(bytes: Uint8Array): boolean {
  let i = bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf ? 3 : 0;
  while (i < bytes.length && (bytes[i] === 0x20 || bytes[i] === 0x0a || bytes[i] === 0x0d || bytes[i] === 0x09)) i++;
  return bytes[i] === 0x7b || bytes[i] === 0x5b;
}

/** The top level: an object, glTF 2.0, collections that are arrays of objects, extension lists of strings. */
function checkShape(json: unknown): Json {
  if (!isObject(json)) throw new GltfError('bad-json', 'json', `the root must be an object, is ${describe(json)}`);
  const asset = objectAt(json.asset, 'asset');
  if (typeof asset.version !== 'string')
    fail('bad-version', 'asset.version', `must be a string, is ${describe(asset.version)}`);
  if (asset.version !== '2.0') fail('bad-version', 'asset.version', `is "${asset.version}", not "2.0"`);
  if (asset.minVersion !== undefined && asset.minVersion !== '2.0')
    fail('bad-version', 'asset.minVersion', `is ${describe(asset.minVersion)}, not "2.0"`);
  for (const key of COLLECTIONS) {
    if (json[key] === undefined) continue;
    arrayAt(json[key], key).forEach((item, i) => {
      const name = objectAt(item, `${key}[${i}]`).name;
      if (name !== undefined && typeof name !== 'string')
        fail('invalid', `${key}[${i}].name`, `must be a string, is ${describe(name)}`);
    });
  }
  for (const key of ['extensionsUsed', 'extensionsRequired']) {
    if (json[key] === undefined) continue;
    arrayAt(json[key], key).forEach((name, i) => {
      if (typeof name !== 'string') fail('invalid', `${key}[${i}]`, `must be an extension name, is ${describe(name)}`);
    });
  }
  if (json.extensions !== undefined) objectAt(json.extensions, 'extensions');
  return json;
}
