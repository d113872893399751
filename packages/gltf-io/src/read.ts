import type { Document, JSONDocument } from '@gltf-transform/core';
import { gltfIO } from './io';
import { keepWhatTheReaderDefaults } from './fidelity';
import { GltfError } from './errors';
import { fileUrisOf, isDataUri, isNetworkUri, lookupResource, type ResourceLookup } from './resources';
import { preflightJson, splitGltfBytes, SUPPORTED_EXTENSIONS, type MeshoptDecoderLike } from './preflight';

/**
 * What importGltf accepts: GLB bytes, `.gltf` text bytes, or `.gltf` JSON (parsed, or as text) with the files
 * it refers to. `data:` URIs are decoded; other URIs are looked up in `resources`, never fetched.
 */
export type GltfInput = Uint8Array | { readonly json: unknown; readonly resources?: ResourceLookup };

/** The key glTF-Transform uses for the GLB's binary chunk. */
const GLB_BUFFER = '@glb.bin';

/** An input the preflight passed: its JSON, the GLB binary chunk, and the files. */
export interface CheckedInput {
  readonly json: JSONDocument['json'];
  readonly bin: Uint8Array | null;
  readonly resources: ResourceLookup;
  /** External image files the input named but did not give; they stand in as empty bytes (see checkInput). */
  readonly missingImages: readonly MissingImage[];
}

export interface MissingImage {
  /** Index into the glTF `images`. */
  readonly index: number;
  readonly uri: string;
}

const MESHOPT = 'EXT_meshopt_compression';

/** What documentOf can read: glTF-Transform's extensions, and meshopt with the decoder it loads on demand. */
const READABLE: ReadonlySet<string> = new Set([...SUPPORTED_EXTENSIONS, MESHOPT]);

/**
 * Runs the structural preflight on any GltfInput; a broken file throws a GltfError naming the part.
 * A texture is not structure: an external image file that was not given does not refuse the model. It reads
 * as an image with no bytes (which nothing can decode, so it draws as the material's factor alone), and
 * `missingImages` lists it so that import can warn and export can leave it out.
 */
export function checkInput(input: GltfInput): CheckedInput {
  const given = input instanceof Uint8Array ? new Map<string, Uint8Array>() : (input.resources ?? new Map());
  // A GLB may name external images too: its JSON is read first, so that they are found missing the same way.
  const { json, bin } =
    input instanceof Uint8Array
      ? splitGltfBytes(input)
      : { json: typeof input.json === 'string' ? parseJsonText(input.json) : input.json, bin: null };
  fileUrisOf(json); // a URI that resolves outside the folder names none of the files: refused, naming it
  const missingImages = findMissingImages(json, given);
  const resources = withEmptyImages(given, missingImages);
  preflightJson(json, resources, bin, { supportedExtensions: READABLE });
  return { json: json as JSONDocument['json'], bin, resources, missingImages };
}

/** Images whose `uri` is a relative file name that is not among the given files. */
function findMissingImages(json: unknown, resources: ResourceLookup): MissingImage[] {
  const images = (json as { images?: unknown } | null)?.images;
  if (!Array.isArray(images)) return []; // the preflight reports a malformed list
  const missing: MissingImage[] = [];
  images.forEach((image: unknown, index) => {
    const uri = (image as { uri?: unknown } | null)?.uri;
    if (typeof uri !== 'string' || uri === '' || isDataUri(uri) || isNetworkUri(uri)) return;
    if (!lookupResource(resources, uri)) missing.push({ index, uri });
  });
  return missing;
}

function withEmptyImages(resources: ResourceLookup, missing: readonly MissingImage[]): ResourceLookup {
  if (missing.length === 0) return resources;
  const empty = new Map(missing.map((m) => [m.uri, new Uint8Array(0)]));
  return (uri: string) => lookupResource(resources, uri) ?? empty.get(uri);
}

/** Reads any GltfInput into a glTF-Transform Document, after the structural preflight. */
export async function readDocument(input: GltfInput): Promise<Document> {
  return documentOf(checkInput(input));
}

/** A checked input as a glTF-Transform Document. Never fetches. */
export async function documentOf({
  json,
  bin,
  resources,
}: Pick<CheckedInput, 'json' | 'bin' | 'resources'>): Promise<Document> {
  const jsonDoc = withResources(json, bin, resources);
  try {
    if (json.extensionsUsed?.includes(MESHOPT)) {
      // checkInput could only check the layout of the compressed data; now its values are checked as well.
      const meshoptDecoder = await registerMeshopt();
      preflightJson(json, resources, bin, { supportedExtensions: READABLE, meshoptDecoder });
    }
    const document = await gltfIO().readJSON(jsonDoc);
    keepWhatTheReaderDefaults(json, document);
    return document;
  } catch (error) {
    if (error instanceof GltfError) throw error;
    throw new GltfError('invalid', 'gltf', (error as Error).message);
  }
}

let meshopt: Promise<MeshoptDecoderLike> | null = null;

/**
 * The meshopt codec (WebAssembly embedded in the meshoptimizer package, so it loads the same way in Node and in
 * the browser), loaded the first time a file uses it: the decoder to read it, the encoder so that export writes
 * the file compressed as it came.
 */
function registerMeshopt(): Promise<MeshoptDecoderLike> {
  meshopt ??= (async () => {
    const [{ MeshoptDecoder }, { MeshoptEncoder }] = await Promise.all([
      import('meshoptimizer/decoder'),
      import('meshoptimizer/encoder'),
    ]);
    await Promise.all([MeshoptDecoder.ready, MeshoptEncoder.ready]);
    gltfIO().registerDependencies({ 'meshopt.decoder': MeshoptDecoder, 'meshopt.encoder': MeshoptEncoder });
    return MeshoptDecoder;
  })();
  return meshopt;
}

function parseJsonText(text: string): unknown {
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new GltfError('bad-json', 'json', (error as Error).message);
  }
}

/** The resource record glTF-Transform reads from: the GLB chunk and every relative `uri`'s bytes. */
function withResources(json: JSONDocument['json'], bin: Uint8Array | null, lookup: ResourceLookup): JSONDocument {
  const record: Record<string, Uint8Array<ArrayBuffer>> = {};
  if (bin) record[GLB_BUFFER] = bin as Uint8Array<ArrayBuffer>;
  for (const kind of ['buffers', 'images'] as const) {
    (json[kind] ?? []).forEach((item: { uri?: string }, index: number) => {
      const uri = item.uri;
      if (uri === undefined || /^data:/i.test(uri)) return;
      if (isNetworkUri(uri))
        throw new GltfError('network-uri', `${kind}[${index}]`, `uri "${uri}" would need a fetch; nothing is fetched`);
      const bytes = lookupResource(lookup, uri);
      if (!bytes) throw new GltfError('missing-resource', `${kind}[${index}]`, `file "${uri}" is missing`);
      record[uri] = bytes as Uint8Array<ArrayBuffer>;
    });
  }
  return { json, resources: record };
}
