// The Export dialog's choices, kept per device (localStorage): a student who exports for Godot every day
// finds Godot chosen the next time. Only plain fields are read back; anything else falls back to the default.
import type { BoneNaming, PresetId, VrmMeta } from '@bonework/gltf-io';
import type { ExportFormat } from './gltfFiles';

export interface ExportSettings {
  readonly preset: PresetId;
  readonly format: ExportFormat;
  readonly naming: BoneNaming;
  readonly inPlace: boolean;
  readonly vrm: VrmMeta;
}

const KEY = 'bonework.export';
export const DEFAULT_EXPORT: ExportSettings = {
  preset: 'gltf',
  format: 'glb',
  naming: 'keep',
  inPlace: false,
  vrm: {},
};

const PRESET_IDS: readonly string[] = ['gltf', 'godot', 'unity', 'unreal', 'vrm'];
const NAMINGS: readonly string[] = ['keep', 'godot', 'unity', 'unreal', 'mixamo'];

export function loadExportSettings(): ExportSettings {
  try {
    const stored = JSON.parse(globalThis.localStorage?.getItem(KEY) ?? 'null') as Record<string, unknown> | null;
    if (!stored || typeof stored !== 'object') return DEFAULT_EXPORT;
    const vrm = stored.vrm && typeof stored.vrm === 'object' ? (stored.vrm as Record<string, unknown>) : {};
    const text = (value: unknown) => (typeof value === 'string' ? value : undefined);
    return {
      preset: PRESET_IDS.includes(stored.preset as string) ? (stored.preset as PresetId) : DEFAULT_EXPORT.preset,
      format: stored.format === 'gltf' ? 'gltf' : 'glb',
      naming: NAMINGS.includes(stored.naming as string) ? (stored.naming as BoneNaming) : 'keep',
      inPlace: stored.inPlace === true,
      vrm: {
        name: text(vrm.name),
        authors: Array.isArray(vrm.authors) ? vrm.authors.filter((a): a is string => typeof a === 'string') : undefined,
        commercialUsage: text(vrm.commercialUsage) as VrmMeta['commercialUsage'],
        creditNotation: text(vrm.creditNotation) as VrmMeta['creditNotation'],
        modification: text(vrm.modification) as VrmMeta['modification'],
        allowRedistribution: typeof vrm.allowRedistribution === 'boolean' ? vrm.allowRedistribution : undefined,
      },
    };
  } catch {
    return DEFAULT_EXPORT; // no storage (private mode) or a damaged value
  }
}

export function saveExportSettings(settings: ExportSettings): void {
  try {
    globalThis.localStorage?.setItem(KEY, JSON.stringify(settings));
  } catch {
    // Storage refused: the choice holds for this visit only.
  }
}
