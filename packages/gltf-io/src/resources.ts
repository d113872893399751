/**
 * External files a .gltf refers to. In Node these are the files beside the .gltf; in the browser, the set of
 * files the user dropped. Nothing is ever fetched.
 */
export type ResourceLookup = ((uri: string) => Uint8Array | undefined) | ReadonlyMap<string, Uint8Array>;

/**
 * The bytes for a relative URI as written in the glTF JSON, trying it verbatim, percent-decoded, and both
 * without a leading `./` (files dropped in a browser are keyed by their plain names).
 */
export function lookupResource(resources: ResourceLookup, uri: string): Uint8Array | undefined {
  const get = typeof resources === 'function' ? resources : (key: string) => resources.get(key);
  const decoded = safeDecodeURIComponent(uri);
  const keys = decoded !== null && decoded !== uri ? [uri, decoded] : [uri];
  for (const key of keys) {
    const bytes = get(key) ?? (key.startsWith('./') ? get(key.slice(2)) : undefined);
    if (bytes) return bytes;
  }
  return undefined;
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
