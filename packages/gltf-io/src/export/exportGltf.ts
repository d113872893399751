import type { RigDocument } from '@bonework/skeleton';
import { unpartition } from '@gltf-transform/functions';
import { Format, type Document } from '@gltf-transform/core';
import { gltfIO, WRITABLE_EXTENSIONS } from '../io';
import type { GltfSource } from '../source';
import { nameFilesAfter } from './fileNames';
import { writeBack } from './writeBack';
import { checkDocument } from './presets/checkDocument';
import { applyPreset, type PresetOptions } from './presets/applyPreset';
import { ExportError } from './presets/exportError';
import { presetById, PRESETS, type PresetId } from './presets/presets';
import { attachVrm, VrmExtension } from './presets/vrm';
import { attachVrmSpringBones, VrmSpringBoneExtension } from './presets/vrmSpringBone';

export interface ExportOptions {
  readonly format?: 'glb' | 'gltf';
  /**
   * A limit on joint influences per vertex: 4 drops the rest and renormalizes. Absent (default): the
   * document's influence limit when it has one (the editor's choice), else each primitive keeps the count it
   * has, 8 as JOINTS_1/WEIGHTS_1 (a file keeps its influences unless asked).
   */
  readonly maxInfluences?: 4 | 8;
  /** File name stem for `.gltf` output and its `.bin` (default "model"). */
  readonly basename?: string;
  /**
   * The source is not exported again (a `rig` command): write into its glTF-Transform Document instead of a
   * copy, which on a 100,000-node file saves seconds. The editor exports the same source many times: not there.
   */
  readonly lastUseOfSource?: boolean;
  /** What the file is for (presets/presets.ts): 'gltf' (default) keeps everything; engines get what they need. */
  readonly preset?: PresetId;
  readonly presetOptions?: PresetOptions;
}

export type ExportResult =
  | { readonly format: 'glb'; readonly glb: Uint8Array; readonly warnings: readonly string[] }
  | {
      readonly format: 'gltf';
      /** `<basename>.gltf`, its `.bin` and images, by file name. */
      readonly files: ReadonlyMap<string, Uint8Array>;
      readonly warnings: readonly string[];
    };

/**
 * The (edited) model → GLB or `.gltf` + files. With the source importGltf returned, everything the model
 * does not carry is written back as it was read; what could not be kept is listed in `warnings`.
 */
/** A buffer nothing reads from would be written with no bytes, which glTF forbids (byteLength ≥ 1). */
export function dropUnusedBuffers(gltf: Document): void {
  for (const buffer of gltf.getRoot().listBuffers()) {
    if (buffer.listParents().every((parent) => parent.propertyType === 'Root')) buffer.dispose();
  }
}

export async function exportGltf(
  document: RigDocument,
  source: GltfSource | null,
  options: ExportOptions = {},
): Promise<ExportResult> {
  const warnings: string[] = [];
  const warn = (message: string) => void warnings.push(message);
  const preset = presetById(options.preset ?? 'gltf');
  if (!preset)
    throw new ExportError('bad-option', '', `no preset "${options.preset}" (${PRESETS.map((p) => p.id).join(', ')})`);
  // Everything that can refuse runs before the write: a refused export writes nothing.
  const prepared = applyPreset(checkDocument(document, warn), source, preset, options.presetOptions ?? {}, warn);
  const gltf = await writeBack(prepared.document, source, {
    maxInfluences: options.maxInfluences ?? prepared.document.influenceLimit,
    warn,
    inPlace: options.lastUseOfSource ?? false,
    names: prepared.names,
  });
  if (prepared.vrm) {
    attachVrm(gltf, prepared.vrm.humanoid, prepared.vrm.meta, prepared.vrm.meshBones);
    attachVrmSpringBones(gltf, prepared.vrm.springChains);
  }
  dropUnusedBuffers(gltf);
  // A VRM read back carries our write-only VRM extensions, empty; unless this export fills them, they go, or
  // extensionsUsed would name extensions the file does not have.
  for (const extension of gltf.getRoot().listExtensionsUsed())
    if (
      (extension instanceof VrmExtension && !extension.data) ||
      (extension instanceof VrmSpringBoneExtension && extension.springs.length === 0)
    )
      extension.dispose();
  for (const name of source?.extensionsUsed ?? []) {
    // Written again: VRMC_vrm from the bone roles, VRMC_springBone from the marked chains.
    if (prepared.vrm && (name === 'VRMC_vrm' || name === 'VRMC_springBone')) continue;
    if (!WRITABLE_EXTENSIONS.has(name))
      warnings.push(`extension "${name}" is not one Bonework can read or write; the export leaves it out`);
  }
  gltf.getRoot().getAsset().generator = 'Bonework gltf-io (glTF-Transform)';
  const io = gltfIO();
  if ((options.format ?? 'glb') === 'glb') {
    if (gltf.getRoot().listBuffers().length > 1) await gltf.transform(unpartition());
    for (const buffer of gltf.getRoot().listBuffers()) buffer.setURI('');
    return { format: 'glb', glb: await io.writeBinary(gltf), warnings };
  }
  const basename = options.basename ?? 'model';
  nameFilesAfter(gltf, basename);
  const { json, resources } = await io.writeJSON(gltf, { format: Format.GLTF, basename });
  const files = new Map<string, Uint8Array>();
  files.set(`${basename}.gltf`, new TextEncoder().encode(JSON.stringify(json, null, 2)));
  for (const [uri, bytes] of Object.entries(resources)) files.set(uri, bytes);
  return { format: 'gltf', files, warnings };
}
