// A preset carried out on the model before it is written: each step is a plain RigDocument → RigDocument
// function of its own file; what a step changes is said in a warning, what cannot be done is an ExportError.
import { edits, type RigDocument, type SpringChainSpec } from '@bonework/skeleton';
import type { GltfSource } from '../../source';
import { bakeBoneScale } from './bakeBoneScale';
import { BONE_NAMINGS, type BoneNaming } from './boneNames';
import { ExportError } from './exportError';
import { clipsInPlace } from './inPlace';
import { limitTo } from './limitInfluences';
import type { ExportPreset } from './presets';
import { singleRootPerSkin } from './singleRoot';
import { vrmHumanoid, vrmMetaJson, type VrmMeta } from './vrm';
import { writtenNames } from './writtenNames';

export interface PresetOptions {
  /** Bone naming, one of the preset's `namings` (default: its first, keep). */
  readonly naming?: BoneNaming;
  /** Hips travel removed from the clips (x and z held). */
  readonly inPlace?: boolean;
  /** Refuse (ExportError) when limiting influences moves a vertex by more than this share of the model's size. */
  readonly maxDeformation?: number;
  /** VRM meta fields (the VRM preset needs at least one author). */
  readonly vrm?: VrmMeta;
}

export interface PreparedExport {
  readonly document: RigDocument;
  /** Bone name → name written, for every bone; null: the file's names as they were. */
  readonly names: ReadonlyMap<string, string> | null;
  readonly vrm: {
    /** VRM role → written bone name. */
    readonly humanoid: ReadonlyMap<string, string>;
    readonly meta: Record<string, unknown>;
    /** Written names of the bones that carry meshes (first-person annotations). */
    readonly meshBones: readonly string[];
    /** The document's spring chains, by written names (VRMC_springBone). */
    readonly springChains: readonly SpringChainSpec[];
  } | null;
}

export function applyPreset(
  document: RigDocument,
  source: GltfSource | null,
  preset: ExportPreset,
  options: PresetOptions,
  warn: (message: string) => void,
): PreparedExport {
  const naming = options.naming ?? preset.namings[0];
  if (!preset.namings.includes(naming))
    throw new ExportError(
      'bad-option',
      `preset "${preset.id}"`,
      `bone naming "${naming}" is not one it offers (${preset.namings.join(', ')}; all: ${BONE_NAMINGS.map((n) => n.id).join(', ')})`,
    );
  // The VRM check first: a model without arms is refused before any work.
  if (preset.vrm) vrmHumanoid(document, () => {});
  const meta = preset.vrm ? vrmMetaJson(options.vrm ?? {}, document.name) : null;
  let doc = document;
  if (preset.bakeBoneScale) doc = bakeBoneScale(doc, warn);
  if (preset.singleRoot) doc = singleRootPerSkin(doc, preset.singleRoot, warn);
  if (options.inPlace) doc = clipsInPlace(doc, warn);
  if (preset.maxInfluences)
    doc = limitTo(doc, preset.maxInfluences, { tolerance: options.maxDeformation, warn }).document;
  const names = preset.uniqueNames ? writtenNames(doc, source, naming, preset.id === 'godot', warn) : null;
  const written = (name: string) => names?.get(name) ?? name;
  const vrm =
    preset.vrm && meta
      ? {
          humanoid: new Map([...vrmHumanoid(doc, warn)].map(([role, bone]) => [role, written(bone)])),
          meta,
          meshBones: doc.instances.map((instance) => written(instance.node)),
          springChains: edits.renameSpringChainBones(doc.springChains, written) ?? [],
        }
      : null;
  return { document: doc, names, vrm };
}
