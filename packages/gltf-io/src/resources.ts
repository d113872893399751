import { folderPathOf, outsideFolder } from './paths';

/**
 * External files a .gltf refers to. In Node these are the files inside the .gltf's folder (node.ts reads
 * them); in the browser, the set of files the user chose. Nothing is ever fetched.
 */
export type ResourceLookup = ((uri: string) => Uint8Array | undefined) | ReadonlyMap<string, Uint8Array>;

/**
 * The bytes for a relative URI as written in the glTF JSON: the URI verbatim, or the path it resolves to
 * inside the folder (percent-decoded, without `./`, `a/../b` as `b`: files chosen in a browser are keyed by
 * their plain names). A URI that resolves outside the folder names none of the files, whatever the keys.
 */
export function lookupResource(resources: ResourceLookup, uri: string): Uint8Array | undefined {
  const get = typeof resources === 'function' ? resources : (key: string) => resources.get(key);
  const inside = folderPathOf(uri);
  if ('refused' in inside) return undefined;
  return get(uri) ?? (inside.path === '' ? undefined : get(inside.path));
}

/** A buffer or image URI that names a file (not `data:`, not a network URL). */
export interface FileUri {
  /** The JSON path of the URI: `buffers[0].uri`, `images[2].uri`. */
  readonly part: string;
  readonly uri: string;
  /** Where it is inside the .gltf's folder, `/`-separated ('' for none). */
  readonly path: string;
}

/**
 * Every buffer and image of a glTF JSON that names a file, as a path inside the folder. One that resolves
 * outside it throws a GltfError (`outside-folder`) naming the part and the URI; `folder` names the .gltf in
 * that message. What is not well-formed is left to the preflight, network URIs too (`network-uri`).
 */
export function fileUrisOf(json: unknown, folder?: string): FileUri[] {
  const files: FileUri[] = [];
  for (const kind of ['buffers', 'images'] as const) {
    const items = (json as Record<string, unknown> | null)?.[kind];
    if (!Array.isArray(items)) continue;
    items.forEach((item: unknown, index) => {
      const uri = (item as { uri?: unknown } | null)?.uri;
      if (typeof uri !== 'string' || uri === '' || isDataUri(uri) || isNetworkUri(uri)) return;
      const part = `${kind}[${index}].uri`;
      const inside = folderPathOf(uri);
      if ('refused' in inside) throw outsideFolder(part, uri, inside.refused, folder);
      files.push({ part, uri, path: inside.path });
    });
  }
  return files;
}

export function isDataUri(uri: string): boolean {
  return /^data:/i.test(uri);
}

/** `http:`, `https:`, `file:`, protocol-relative `//host/...`: anything that would need a fetch. */
export function isNetworkUri(uri: string): boolean {
  return uri.startsWith('//') || (/^[a-z][a-z0-9+.-]+:/i.test(uri) && !isDataUri(uri));
}

/** Decodes a `data:[<mediatype>][;base64],<data>` URI, or returns null when it is malformed. */
export function decodeDataUri(uri: string): Uint8Array | null {
  const comma = uri.indexOf(',');
  if (!isDataUri(uri) || comma < 0) return null;
  const header = uri.slice(5, comma);
  const payload = uri.slice(comma + 1);
  if (/;base64$/i.test(header)) return decodeBase64(payload);
  const text = safeDecodeURIComponent(payload);
  return text === null ? null : new TextEncoder().encode(text);
}

function decodeBase64(text: string): Uint8Array | null {
  const clean = text.replace(/[\s]/g, '');
  if (!/^[A-Za-z0-9+/]*={0,2}$/.test(clean) || clean.length % 4 === 1) return null;
  try {
    const binary = atob(clean);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
    return bytes;
  } catch {
    return null;
  }
}

function safeDecodeURIComponent(text: string): string | null {
  try {
    return decodeURIComponent(text);
  } catch {
    return null;
  }
}
