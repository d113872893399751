// Node-only helpers (file system): not exported from index.ts, so the browser bundle has no `fs`.
// Every `rig` command reads and writes through these two, so that each stays inside the folders it is given:
// it reads only files inside the input's folder and writes only OUT and the files named after it beside it.
import { randomUUID } from 'node:crypto';
import { constants } from 'node:fs';
import { lstat, mkdir, open, readFile, realpath, rename, rm, writeFile } from 'node:fs/promises';
import { basename, dirname, extname, isAbsolute, join, relative, resolve, sep } from 'node:path';
import { GltfError } from './errors';
import { importGltf, type ImportOptions } from './import/importGltf';
import type { ImportResult } from './import/convert';
import type { ExportResult } from './export/exportGltf';
import { isPlainFileName, outsideFolder } from './paths';
import type { GltfInput } from './read';
import { fileUrisOf, isDataUri, isNetworkUri } from './resources';

/** A model file as read from disk. */
export interface GltfFile {
  readonly input: GltfInput;
  /** The bytes of the model file itself. */
  readonly bytes: Uint8Array;
  /** The real paths of the files the model names that were read: what writing its export must not replace. */
  readonly resources: readonly string[];
}

/**
 * A `.glb`, or a `.gltf` with the files its relative URIs name inside its folder. A URI that resolves
 * outside that folder (`..`, `%2e%2e`, an absolute path, a symlink out of it) is a GltfError naming it;
 * nothing outside is read. Files that cannot be read are left out: the import then reports them as missing.
 */
export async function readGltfFile(path: string): Promise<GltfFile> {
  let bytes: Uint8Array;
  try {
    bytes = await readRegularFile(path);
  } catch (error) {
    throw new GltfError(
      'missing-resource',
      '',
      `cannot read ${path}: ${(error as NodeJS.ErrnoException).code ?? (error as Error).message}`,
    );
  }
  if (extname(path).toLowerCase() !== '.gltf') return { input: bytes, bytes, resources: [] };
  let json: unknown;
  try {
    json = JSON.parse(new TextDecoder().decode(bytes));
  } catch (error) {
    throw new GltfError('bad-json', 'json', (error as Error).message);
  }
  const name = basename(path);
  const uris = fileUrisOf(json, name);
  const folder = await realpath(dirname(path));
  const resources = new Map<string, Uint8Array>();
  const read: string[] = [];
  for (const { part, uri, path: inside } of uris) {
    if (resources.has(uri) || inside === '') continue;
    const real = await realpath(join(folder, ...inside.split('/'))).catch(() => null);
    if (real === null) continue; // missing: reported by the import, with the part that names it
    if (!isInside(folder, real)) throw outsideFolder(part, uri, 'through a symlink', name);
    try {
      resources.set(uri, await readRegularFile(real));
      read.push(real);
    } catch {
      // unreadable, or not a regular file: reported by the import as missing
    }
  }
  return { input: { json, resources }, bytes, resources: read };
}

/**
 * The bytes of a regular file. A folder, a device or a named pipe is refused: reading a pipe would block forever.
 * The file is opened without blocking and checked through its handle, so it cannot be swapped between the check
 * and the read.
 */
export async function readRegularFile(path: string): Promise<Uint8Array> {
  const handle = await open(path, constants.O_RDONLY | constants.O_NONBLOCK);
  try {
    if (!(await handle.stat()).isFile()) throw new Error('not a regular file');
    return new Uint8Array(await handle.readFile());
  } finally {
    await handle.close();
  }
}

/** readGltfFile's input alone. */
export async function readGltfInput(path: string): Promise<GltfInput> {
  return (await readGltfFile(path)).input;
}

/** importGltf on a file path (`.glb`, or `.gltf` with its files inside its folder), with the files it read. */
export async function importGltfFile(
  path: string,
  options: ImportOptions = {},
): Promise<ImportResult & Pick<GltfFile, 'resources'>> {
  const name = options.name ?? basename(path, extname(path));
  const { input, resources } = await readGltfFile(path);
  return { ...(await importGltf(input, { ...options, name })), resources };
}

export interface WriteOptions {
  /** Files the write must not replace (the input's resources, from readGltfFile): it is refused instead. */
  readonly keep?: readonly string[];
}

/**
 * Writes an export: the GLB at `path`, or the `.gltf` at `path` and the files it names beside it. Before
 * anything is written, every file must have a plain name (so it lands in `path`'s folder), every file the
 * `.gltf` names must be among them, and none may replace one of `keep`. Each file is written beside its target and renamed over it, so a symlink there is
 * replaced, never written through. Each is read back before the paths written are returned.
 */
export async function writeExport(result: ExportResult, path: string, options: WriteOptions = {}): Promise<string[]> {
  const files = plannedFiles(result, path);
  // A folder that does not exist yet holds none of the input's files.
  const folder = await realpath(dirname(path)).catch(() => null);
  const keep = new Set(options.keep ?? []);
  for (const file of files) {
    if (folder !== null && keep.has(join(folder, basename(file.target))))
      throw new Error(`would overwrite ${file.target}, a file the input reads; choose another OUT`);
  }
  await mkdir(dirname(path), { recursive: true });
  for (const file of files) await replaceFile(file.target, file.bytes);
  for (const file of files) {
    const back = (await lstat(file.target)).isFile() ? new Uint8Array(await readFile(file.target)) : null;
    if (!back || !sameBytes(back, file.bytes)) throw new Error(`${file.target} does not read back as written`);
  }
  return files.map((file) => file.target);
}

/** The files to write, the `.gltf` last, after checking that they stay in the folder and the `.gltf` names them. */
function plannedFiles(result: ExportResult, path: string): { target: string; bytes: Uint8Array }[] {
  if (result.format === 'glb') return [{ target: path, bytes: result.glb }];
  const names = [...result.files.keys()];
  const mains = names.filter((name) => name.toLowerCase().endsWith('.gltf'));
  if (mains.length !== 1) throw new Error(`the export holds ${mains.length} .gltf files, not 1; nothing written`);
  const main = mains[0];
  const others = names.filter((name) => name !== main);
  for (const name of others) {
    if (!isPlainFileName(name) || resolve(dirname(path), name) === resolve(path))
      throw new Error(`the export names a file "${name}" that cannot go beside ${basename(path)}; nothing written`);
  }
  let json: { buffers?: { uri?: unknown }[]; images?: { uri?: unknown }[] };
  try {
    json = JSON.parse(new TextDecoder().decode(result.files.get(main))) as typeof json; // checked by its use below
  } catch {
    throw new Error(`the exported ${main} is not JSON; nothing written`);
  }
  for (const item of [...(json.buffers ?? []), ...(json.images ?? [])]) {
    const uri = item.uri;
    if (typeof uri !== 'string' || isDataUri(uri) || isNetworkUri(uri)) continue;
    if (!others.includes(uri))
      throw new Error(`the exported ${main} names "${uri}", which is not among the files written; nothing written`);
  }
  return [
    ...others.map((name) => ({ target: join(dirname(path), name), bytes: result.files.get(name)! })),
    { target: path, bytes: result.files.get(main)! },
  ];
}

/** Writes a new file beside `target` and renames it over `target`: a symlink there is replaced, not followed. */
async function replaceFile(target: string, bytes: Uint8Array): Promise<void> {
  const temp = join(dirname(target), `.${basename(target)}.${randomUUID().slice(0, 8)}.tmp`);
  await writeFile(temp, bytes, { flag: 'wx' });
  try {
    await rename(temp, target);
  } catch (error) {
    await rm(temp, { force: true });
    throw error;
  }
}

function isInside(folder: string, path: string): boolean {
  const rel = relative(folder, path);
  return rel !== '' && !isAbsolute(rel) && rel.split(sep)[0] !== '..';
}

function sameBytes(a: Uint8Array, b: Uint8Array): boolean {
  return Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(b);
}
