// Buffers, buffer views and images: every byte range resolves to bytes that exist.
import { decodeDataUri, isDataUri, isNetworkUri, lookupResource, type ResourceLookup } from '../resources';
import { describe, fail, intAt, isObject, list, optIndex, reqIndex, type Json } from './json';

/**
 * The bytes of every buffer, at least `byteLength` long. null for a buffer that has no bytes by design
 * (an EXT_meshopt_compression fallback buffer): its byte ranges are checked but its values are not read.
 */
export type BufferData = readonly (Uint8Array | null)[];

export function resolveBuffers(root: Json, resources: ResourceLookup, bin: Uint8Array | null): BufferData {
  return list(root, 'buffers').map((buffer, i) => {
    const path = `buffers[${i}]`;
    const byteLength = intAt(buffer, 'byteLength', path);
    const data = bufferBytes(buffer, i, resources, bin, path);
    if (data && data.length < byteLength) {
      fail('truncated', path, `declares ${byteLength} bytes but its data has only ${data.length}`);
    }
    return data;
  });
}

function bufferBytes(
  buffer: Json,
  i: number,
  resources: ResourceLookup,
  bin: Uint8Array | null,
  path: string,
): Uint8Array | null {
  const uri = buffer.uri;
  if (uri === undefined) {
    const meshopt = buffer.extensions as Json | undefined;
    if (
      isObject(meshopt) &&
      isObject(meshopt.EXT_meshopt_compression) &&
      meshopt.EXT_meshopt_compression.fallback === true
    )
      return null;
    if (i !== 0) fail('invalid', path, 'has no uri, which only buffers[0] of a GLB may omit');
    if (!bin) fail('missing-resource', path, 'has no uri and the file has no GLB BIN chunk');
    return bin;
  }
  return uriBytes(uri, resources, `${path}.uri`);
}

/** Bytes for a buffer or image URI: decoded `data:`, or looked up among the given files, never fetched. */
function uriBytes(uri: unknown, resources: ResourceLookup, path: string): Uint8Array {
  if (typeof uri !== 'string' || uri === '') fail('invalid', path, `must be a non-empty string, is ${describe(uri)}`);
  if (isDataUri(uri)) {
    const data = decodeDataUri(uri);
    if (!data) fail('bad-uri', path, 'is a malformed data: URI');
    return data;
  }
  if (isNetworkUri(uri))
    fail('network-uri', path, `"${uri}" is a network URL; nothing is fetched, give the file instead`);
  const data = lookupResource(resources, uri);
  if (!data) fail('missing-resource', path, `external file "${uri}" is missing`);
  return data;
}

export function checkBufferViews(root: Json): void {
  const bufferDefs = list(root, 'buffers');
  list(root, 'bufferViews').forEach((view, i) => {
    const path = `bufferViews[${i}]`;
    const b = reqIndex(view, 'buffer', bufferDefs.length, path, 'buffers');
    const byteOffset = intAt(view, 'byteOffset', path, 0);
    const byteLength = intAt(view, 'byteLength', path, undefined, 1);
    const bufferLength = bufferDefs[b].byteLength as number; // checked against its bytes by resolveBuffers
    if (byteOffset + byteLength > bufferLength) {
      fail(
        'out-of-bounds',
        path,
        `reads ${byteOffset + byteLength - bufferLength} bytes past the end of buffers[${b}] (${bufferLength} bytes)`,
      );
    }
    if (view.byteStride !== undefined) {
      const stride = intAt(view, 'byteStride', path);
      if (stride < 4 || stride > 252 || stride % 4 !== 0)
        fail('invalid', `${path}.byteStride`, `must be a multiple of 4 in 4..252, is ${stride}`);
    }
  });
}

export function checkImages(root: Json, resources: ResourceLookup): void {
  const viewCount = list(root, 'bufferViews').length;
  list(root, 'images').forEach((image, i) => {
    const path = `images[${i}]`;
    if (image.bufferView !== undefined) {
      optIndex(image, 'bufferView', viewCount, path, 'bufferViews');
      if (image.uri !== undefined) fail('invalid', path, 'has both a uri and a bufferView');
    } else if (image.uri !== undefined) {
      uriBytes(image.uri, resources, `${path}.uri`);
    } else {
      fail('invalid', path, 'has neither a uri nor a bufferView');
    }
    if (image.mimeType !== undefined && typeof image.mimeType !== 'string')
      fail('invalid', `${path}.mimeType`, `must be a string, is ${describe(image.mimeType)}`);
  });
}
