// Node-only helpers (file system): not exported from index.ts, so the browser bundle has no `fs`.
import { readFile, mkdir, writeFile } from 'node:fs/promises';
import { basename, dirname, extname, join } from 'node:path';
import { GltfError } from './errors';
import { importGltf, type ImportOptions } from './import/importGltf';
import type { ImportResult } from './import/convert';
import type { ExportResult } from './export/exportGltf';
import type { GltfInput } from './read';

/**
 * A `.glb`, or a `.gltf` with the files its relative URIs name (read from beside it), as an importGltf input.
 * Files that cannot be read are left out: the import then reports them as missing, naming the part.
 */
export async function readGltfInput(path: string): Promise<GltfInput> {
  let bytes: Uint8Array;
  try {
    bytes = new Uint8Array(await readFile(path));
  } catch (error) {
    throw new GltfError(
      'missing-resource',
      '',
      `cannot read ${path}: ${(error as NodeJS.ErrnoException).code ?? (error as Error).message}`,
    );
  }
  if (extname(path).toLowerCase() !== '.gltf') return bytes;
  const text = new TextDecoder().decode(bytes);
  let json: { buffers?: { uri?: unknown }[]; images?: { uri?: unknown }[] };
  try {
    json = JSON.parse(text) as typeof json; // checked below
  } catch (error) {
    throw new GltfError('bad-json', 'json', (error as Error).message);
  }
  const uris = [
    ...(Array.isArray(json?.buffers) ? json.buffers : []),
    ...(Array.isArray(json?.images) ? json.images : []),
  ]
    .map((item) => item?.uri)
    .filter(
      (uri): uri is string => typeof uri === 'string' && !/^[a-z][a-z0-9+.-]*:/i.test(uri) && !uri.startsWith('/'),
    );
  const resources = new Map<string, Uint8Array>();
  await Promise.all(
    [...new Set(uris)].map(async (uri) => {
      try {
        resources.set(uri, new Uint8Array(await readFile(join(dirname(path), safeDecode(uri)))));
      } catch {
        // Reported by the import as a missing file, with the part that names it.
      }
    }),
  );
  return { json, resources };
}

function safeDecode(uri: string): string {
  try {
    return decodeURIComponent(uri);
  } catch {
    return uri;
  }
}

/** importGltf on a file path (`.glb`, or `.gltf` with its files beside it). */
export async function importGltfFile(path: string, options: ImportOptions = {}): Promise<ImportResult> {
  const name = options.name ?? basename(path, extname(path));
  return importGltf(await readGltfInput(path), { ...options, name });
}

/** Writes an export to disk: the GLB at `path`, or the `.gltf` at `path` and its files beside it. */
export async function writeExport(result: ExportResult, path: string): Promise<string[]> {
  await mkdir(dirname(path), { recursive: true });
  if (result.format === 'glb') {
    await writeFile(path, result.glb);
    return [path];
  }
  const written: string[] = [];
  for (const [name, bytes] of result.files) {
    const target = name.endsWith('.gltf') ? path : join(dirname(path), name);
    await writeFile(target, bytes);
    written.push(target);
  }
  return written;
}
