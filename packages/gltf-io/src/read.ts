import type { Document, JSONDocument } from '@gltf-transform/core';
import { gltfIO } from './io';
import { GltfError } from './errors';
import { lookupResource, isNetworkUri, type ResourceLookup } from './resources';
// TODO(preflight): import { preflightGlb, preflightJson } from './preflight' once it lands.
const preflightGlb = (_bytes: Uint8Array): void => {};
const preflightJson = (_json: unknown, _resources: ResourceLookup): void => {};

/** What importGltf accepts: GLB bytes, `.gltf` text bytes, or parsed/unparsed `.gltf` JSON with its files. */
export type GltfInput = Uint8Array | { readonly json: unknown; readonly resources?: ResourceLookup };

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;
/** The key glTF-Transform uses for the GLB's binary chunk. */
const GLB_BUFFER = '@glb.bin';

export function isGlb(bytes: Uint8Array): boolean {
  return bytes.byteLength >= 4 && new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) === GLB_MAGIC;
}

/** Reads any GltfInput into a glTF-Transform Document, after the structural preflight. Never fetches. */
export async function readDocument(input: GltfInput): Promise<Document> {
  const jsonDoc = toJSONDocument(input);
  try {
    return await gltfIO().readJSON(jsonDoc);
  } catch (error) {
    if (error instanceof GltfError) throw error;
    throw new GltfError('invalid', 'gltf', (error as Error).message);
  }
}

function toJSONDocument(input: GltfInput): JSONDocument {
  if (input instanceof Uint8Array) {
    if (isGlb(input)) return glbToJSONDocument(input);
    return jsonToJSONDocument(parseJsonText(input), new Map());
  }
  const json = typeof input.json === 'string' ? parseJsonText(new TextEncoder().encode(input.json)) : input.json;
  return jsonToJSONDocument(json, input.resources ?? new Map());
}

function parseJsonText(bytes: Uint8Array): unknown {
  try {
    return JSON.parse(new TextDecoder().decode(bytes));
  } catch (error) {
    throw new GltfError('bad-json', 'json', (error as Error).message);
  }
}

function glbToJSONDocument(bytes: Uint8Array): JSONDocument {
  preflightGlb(bytes);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let json: unknown = null;
  let bin: Uint8Array | null = null;
  for (let offset = 12; offset + 8 <= bytes.byteLength; ) {
    const length = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const chunk = bytes.subarray(offset + 8, offset + 8 + length);
    if (type === CHUNK_JSON && json === null) json = parseJsonText(chunk);
    else if (type === CHUNK_BIN && bin === null) bin = chunk;
    offset += 8 + length;
  }
  const resources: Record<string, Uint8Array<ArrayBuffer>> = {};
  if (bin) resources[GLB_BUFFER] = bin as Uint8Array<ArrayBuffer>;
  return resolveExternal(json as JSONDocument['json'], resources, new Map());
}

function jsonToJSONDocument(json: unknown, resources: ResourceLookup): JSONDocument {
  return resolveExternal(json as JSONDocument['json'], {}, resources);
}

/** Puts the bytes of every relative `uri` into the resource record; refuses network and absolute URIs. */
function resolveExternal(
  json: JSONDocument['json'],
  record: Record<string, Uint8Array<ArrayBuffer>>,
  lookup: ResourceLookup,
): JSONDocument {
  preflightJson(json, withGlbBuffer(lookup, record[GLB_BUFFER]));
  const resolveList = (kind: 'buffers' | 'images') => {
    (json[kind] ?? []).forEach((item: { uri?: string }, index: number) => {
      const uri = item.uri;
      if (uri === undefined || /^data:/i.test(uri)) return;
      if (isNetworkUri(uri)) {
        throw new GltfError('network-uri', `${kind}[${index}]`, `uri "${uri}" is not a relative file; nothing is fetched`);
      }
      const bytes = lookupResource(lookup, uri);
      if (!bytes) throw new GltfError('missing-resource', `${kind}[${index}]`, `file "${uri}" is missing`);
      record[uri] = bytes as Uint8Array<ArrayBuffer>;
    });
  };
  resolveList('buffers');
  resolveList('images');
  return { json, resources: record };
}

/** The preflight sees the GLB's binary chunk as a resource named like glTF-Transform names it. */
function withGlbBuffer(lookup: ResourceLookup, bin: Uint8Array | undefined): ResourceLookup {
  if (!bin) return lookup;
  return (uri: string) => (uri === GLB_BUFFER ? bin : lookupResource(lookup, uri));
}
