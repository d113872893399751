// The one place the editor talks to @bonework/gltf-io: file sets in, downloads out.
// gltf-io (with glTF-Transform) is loaded as its own chunk, so that the editor shell draws while it loads.
import type { ExportOptions, GltfInput, GltfSource, ImportResult } from '@bonework/gltf-io';
import type { Clip, RigDocument, Skeleton } from '@bonework/skeleton';
import { documentNameOf, type FileSet, type NamedBytes } from '../model/fileSet';
import type { SourceMapping } from './importProtocol';
import { openErrorOf, type OpenError } from './messages';

let gltfIo: Promise<typeof import('@bonework/gltf-io')> | null = null;

/** Starts loading gltf-io (once); every function here awaits it. */
export function loadGltfIo(): Promise<typeof import('@bonework/gltf-io')> {
  return (gltfIo ??= import('@bonework/gltf-io'));
}

/** The model file of a set: its first .glb, else its first .gltf (one model is opened at a time). */
export function modelFileOf(set: FileSet): NamedBytes | undefined {
  return set.files.find((f) => /\.glb$/i.test(f.name)) ?? set.files.find((f) => /\.gltf$/i.test(f.name));
}

/** Model files of the set that are not opened because another one is. */
export function otherModelFiles(set: FileSet): string[] {
  const main = modelFileOf(set);
  return set.files.filter((f) => f !== main && /\.(glb|gltf)$/i.test(f.name)).map((f) => f.name);
}

/** The FBX file of a set, when it has no .glb or .gltf (a glTF is preferred: it is what export writes back into). */
export function fbxFileOf(set: FileSet): NamedBytes | undefined {
  return modelFileOf(set) ? undefined : set.files.find((f) => /\.fbx$/i.test(f.name));
}

/** An opened model: an FBX has no glTF source to write back into (export writes the document afresh). */
export type OpenedModel = Omit<ImportResult, 'source'> & { readonly source: GltfSource | null };

/** A model to open: an .fbx (when the set has no glTF), else the glTF (importFileSet). */
export async function openModelSet(set: FileSet): Promise<OpenedModel> {
  const fbx = fbxFileOf(set);
  if (!fbx) return importFileSet(set);
  const { readFbx } = await loadGltfIo();
  const { document, warnings } = await readFbx(fbx.bytes, set.name);
  return { document, source: null, warnings };
}

/** A .glb, or a .gltf with the files it refers to (matched by file name). */
export async function importFileSet(set: FileSet): Promise<ImportResult> {
  const { importGltf } = await loadGltfIo();
  return importGltf(gltfInputOf(set), { name: set.name });
}

/** What gltf-io reads for a file set: the .glb's bytes, or the .gltf's text with the other files by name. */
function gltfInputOf(set: FileSet): GltfInput {
  const main = modelFileOf(set);
  if (!main) throw new NoModelError(set.files.map((f) => f.name));
  if (/\.glb$/i.test(main.name)) return main.bytes;
  const resources = new Map<string, Uint8Array>();
  for (const f of set.files) if (f !== main) resources.set(baseName(f.name), f.bytes);
  return { json: new TextDecoder().decode(main.bytes), resources };
}

/**
 * The source of a model imported elsewhere (in the import worker), from its files and mapping: export compares
 * `document` by identity as usual, and the glTF-Transform Document is parsed from the files when first asked
 * for, as importGltf itself does for most files.
 */
export function sourceOf(set: FileSet, document: RigDocument, mapping: SourceMapping): GltfSource {
  let gltf: ReturnType<GltfSource['gltf']> | null = null;
  return {
    ...mapping,
    imported: document,
    gltf: () => (gltf ??= loadGltfIo().then(({ readDocument }) => readDocument(gltfInputOf(set)))),
  };
}

/** The skeleton and clips of a file to take animations from (Import animations…). */
export interface Motion {
  readonly name: string;
  readonly skeleton: Skeleton;
  readonly clips: readonly Clip[];
  readonly warnings: readonly string[];
}

/**
 * A .bvh (its one clip named after the file), an .fbx, or a .glb / .gltf with its files (every node a bone,
 * as `rig retarget` reads a SOURCE): read on the page, only their skeleton and clips are kept.
 */
export async function readMotion(set: FileSet): Promise<Motion> {
  const bvh = set.files.find((f) => /\.bvh$/i.test(f.name));
  if (bvh) {
    const { readBvh } = await loadGltfIo();
    const name = baseName(bvh.name).replace(/\.bvh$/i, '');
    const result = await readBvh(new TextDecoder().decode(bvh.bytes), name);
    return { name: bvh.name, skeleton: result.skeleton, clips: result.clips, warnings: result.warnings };
  }
  const fbx = fbxFileOf(set);
  if (fbx) {
    const { readFbx } = await loadGltfIo();
    const { document, warnings } = await readFbx(fbx.bytes, baseName(fbx.name));
    return { name: fbx.name, skeleton: document.skeleton, clips: document.clips, warnings };
  }
  const main = modelFileOf(set);
  if (!main)
    throw new Error(`No .glb, .gltf, .fbx or .bvh file among ${set.files.map((f) => `"${f.name}"`).join(', ')}`);
  const { document, warnings } = await importFileSet(set);
  return { name: main.name, skeleton: document.skeleton, clips: document.clips, warnings };
}

/** The user gave no .glb or .gltf. */
export class NoModelError extends Error {
  override readonly name = 'NoModelError';
  constructor(readonly fileNames: readonly string[]) {
    super(`No .glb or .gltf file among ${fileNames.map((n) => `"${n}"`).join(', ') || 'the files given'}`);
  }
}

/** The error for files with no .glb or .gltf among them (null when there is one): known before they are read. */
export function noModelAmong(fileNames: readonly string[]): NoModelError | null {
  return fileNames.some((n) => /\.(glb|gltf|fbx)$/i.test(n)) ? null : new NoModelError(fileNames);
}

/** What to show for a failed import: gltf-io's one-line message naming the part of the file, and a hint. */
export async function importErrorMessage(error: unknown, fileName: string): Promise<OpenError> {
  const { isGltfError } = await loadGltfIo();
  return openErrorOf(error, fileName, isGltfError);
}

export type ExportFormat = 'glb' | 'gltf';

/**
 * The file to download for the document: `<name>.glb`, or one self-contained `<name>.gltf` whose buffers
 * and images are embedded as `data:` URIs (one download instead of a .gltf, a .bin and images).
 */
export async function exportFiles(
  rig: RigDocument,
  source: GltfSource | null,
  format: ExportFormat,
  preset: Pick<ExportOptions, 'preset' | 'presetOptions'> = {},
): Promise<{ files: NamedBytes[]; warnings: readonly string[] }> {
  const { exportGltf } = await loadGltfIo();
  const basename = safeFileName(rig.name);
  const result = await exportGltf(rig, source, { format, basename, ...preset });
  if (result.format === 'glb')
    return { files: [{ name: `${basename}.glb`, bytes: result.glb }], warnings: result.warnings };
  const json = embedResources(result.files, `${basename}.gltf`);
  return {
    files: [{ name: `${basename}.gltf`, bytes: new TextEncoder().encode(JSON.stringify(json)) }],
    warnings: result.warnings,
  };
}

/** The .gltf JSON with every buffer and image URI that names one of `files` replaced by a data: URI. */
export function embedResources(files: ReadonlyMap<string, Uint8Array>, main: string): Record<string, unknown> {
  const json = JSON.parse(new TextDecoder().decode(files.get(main))) as {
    buffers?: { uri?: string }[];
    images?: { uri?: string; mimeType?: string }[];
  };
  const embed = (uri: string | undefined, mimeType: string): string | undefined => {
    const bytes = uri !== undefined ? (files.get(uri) ?? files.get(decodeURIComponent(uri))) : undefined;
    return bytes ? `data:${mimeType};base64,${toBase64(bytes)}` : uri;
  };
  for (const buffer of json.buffers ?? []) buffer.uri = embed(buffer.uri, 'application/octet-stream');
  for (const image of json.images ?? []) {
    const type = image.mimeType ?? (/\.png$/i.test(image.uri ?? '') ? 'image/png' : 'image/jpeg');
    image.uri = embed(image.uri, type);
  }
  return json;
}

function toBase64(bytes: Uint8Array): string {
  let binary = '';
  const CHUNK = 0x8000;
  for (let i = 0; i < bytes.length; i += CHUNK) binary += String.fromCharCode(...bytes.subarray(i, i + CHUNK));
  return btoa(binary);
}

export function safeFileName(name: string): string {
  return name.replace(/[\\/:*?"<>|]+/g, '_').trim() || 'model';
}

function baseName(path: string): string {
  return path.replace(/^.*[\\/]/, '');
}

/** Reads browser File objects into a FileSet, reporting progress (0..1) by bytes read. */
export async function readFiles(files: readonly File[], onProgress: (fraction: number) => void): Promise<FileSet> {
  const total = files.reduce((sum, f) => sum + f.size, 0) || 1;
  let done = 0;
  const read: NamedBytes[] = [];
  for (const file of files) {
    read.push({ name: file.name, bytes: new Uint8Array(await file.arrayBuffer()) });
    done += file.size;
    onProgress(done / total);
  }
  return { name: documentNameOf(read.map((f) => f.name)), files: read };
}
