import { GltfError } from '../errors';

const MAGIC = 0x46546c67; // "glTF"
const CHUNK_JSON = 0x4e4f534a; // "JSON"
const CHUNK_BIN = 0x004e4942; // "BIN\0"
const HEADER = 12;
const CHUNK_HEADER = 8;

/** True when the bytes start like a GLB file (the magic only; preflightGlb checks the rest). */
export function looksLikeGlb(bytes: Uint8Array): boolean {
  return bytes.length >= 4 && readU32(bytes, 0) === MAGIC;
}

/**
 * Checks the GLB container (header, chunk lengths and alignment, JSON chunk first) and parses the JSON chunk.
 * Returns the parsed JSON and the BIN chunk (a view into `bytes`, no copy) or null when there is none.
 */
export function preflightGlb(bytes: Uint8Array): { json: unknown; bin: Uint8Array | null } {
  if (bytes.length < 4)
    throw new GltfError('truncated', 'glb', `file is ${bytes.length} bytes, shorter than the GLB magic`);
  const magic = readU32(bytes, 0);
  if (magic !== MAGIC) throw new GltfError('bad-magic', 'glb', `magic is ${hex(magic)}, not "glTF" (0x46546c67)`);
  if (bytes.length < HEADER)
    throw new GltfError('truncated', 'glb', `file is ${bytes.length} bytes, shorter than the 12-byte GLB header`);
  const version = readU32(bytes, 4);
  if (version !== 2) throw new GltfError('bad-version', 'glb', `container version is ${version}, not 2`);
  const length = readU32(bytes, 8);
  if (length > bytes.length) {
    throw new GltfError('truncated', 'glb', `header declares ${length} bytes but the file has ${bytes.length}`);
  }
  if (length < HEADER + CHUNK_HEADER)
    throw new GltfError('invalid', 'glb', `header declares ${length} bytes, too short for a JSON chunk`);

  let json: unknown = undefined;
  let bin: Uint8Array | null = null;
  let offset = HEADER;
  for (let chunk = 0; offset < length; chunk++) {
    const path = `glb.chunks[${chunk}]`;
    if (offset + CHUNK_HEADER > length)
      throw new GltfError(
        'truncated',
        path,
        `chunk header at byte ${offset} runs past the end of the file (${length} bytes)`,
      );
    const chunkLength = readU32(bytes, offset);
    const chunkType = readU32(bytes, offset + 4);
    const start = offset + CHUNK_HEADER;
    if (chunkLength > length - start) {
      throw new GltfError(
        'truncated',
        path,
        `chunk of ${chunkLength} bytes at byte ${start} runs ${chunkLength - (length - start)} bytes past the end of the file`,
      );
    }
    if (chunkLength % 4 !== 0)
      throw new GltfError('invalid', path, `chunk length ${chunkLength} is not a multiple of 4`);
    const data = bytes.subarray(start, start + chunkLength);
    if (chunk === 0) {
      if (chunkType !== CHUNK_JSON)
        throw new GltfError('invalid', path, `first chunk has type ${hex(chunkType)}, not JSON`);
      json = parseJsonBytes(data, path);
    } else if (chunkType === CHUNK_JSON) {
      throw new GltfError('invalid', path, 'a second JSON chunk');
    } else if (chunkType === CHUNK_BIN) {
      if (chunk !== 1) throw new GltfError('invalid', path, 'the BIN chunk must directly follow the JSON chunk');
      bin = data;
    } // Chunks of other types are skipped, as the spec asks.
    offset = start + chunkLength;
  }
  return { json, bin };
}

/** Parses UTF-8 JSON text (a .gltf file or a GLB JSON chunk); TextDecoder drops a BOM, as loaders do. */
export function parseJsonBytes(bytes: Uint8Array, path = 'json'): unknown {
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new GltfError('bad-json', path, 'JSON text is not valid UTF-8');
  }
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new GltfError('bad-json', path, `JSON does not parse: ${(error as Error).message}`);
  }
}

function readU32(bytes: Uint8Array, offset: number): number {
  return (bytes[offset] | (bytes[offset + 1] << 8) | (bytes[offset + 2] << 16) | (bytes[offset + 3] << 24)) >>> 0;
}

function hex(n: number): string {
  return '0x' + n.toString(16).padStart(8, '0');
}
