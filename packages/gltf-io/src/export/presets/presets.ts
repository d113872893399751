// Export presets as plain data: what each engine needs of a file, said once, shared by `rig convert --preset`
// and the editor's Export dialog. The functions that carry them out live beside this file (applyPreset.ts).
import type { BoneNaming } from './boneNames';

export type PresetId = 'gltf' | 'godot' | 'unity' | 'unreal' | 'vrm';

export interface ExportPreset {
  readonly id: PresetId;
  readonly label: string;
  /** What the preset does to the file, one line each (the dialog and `rig convert --help` show them). */
  readonly does: readonly string[];
  /** Influences per vertex at most (limited and renormalized); absent: as the file has them. */
  readonly maxInfluences?: 4;
  /** Each skin's joints under one root joint; the name of the bone added when no bone can be that root. */
  readonly singleRoot: string | null;
  /** Uniform, unanimated bone scale baked into rest, clips and inverse binds. */
  readonly bakeBoneScale: boolean;
  /** Bone names written unique (and, for Godot, without the characters its importer replaces). */
  readonly uniqueNames: boolean;
  /** Namings the preset offers, its default first. */
  readonly namings: readonly BoneNaming[];
  /** Write VRMC_vrm 1.0 (humanoid, meta, look-at, first person). */
  readonly vrm: boolean;
}

const ENGINE = {
  maxInfluences: 4,
  singleRoot: 'Root',
  bakeBoneScale: true,
  uniqueNames: true,
  vrm: false,
} as const;

const ENGINE_DOES = [
  'at most 4 influences per vertex (the largest, renormalized; what that changes is reported)',
  "each skin's joints under a single root bone (one is added when the joints have none in common)",
  'uniform bone scale baked into rest, clips and inverse binds (bones keep scale 1)',
  'unique bone names; clip names kept',
];

export const PRESETS: readonly ExportPreset[] = [
  {
    id: 'gltf',
    label: 'glTF (default, lossless)',
    does: ['everything as the file has it: influences, names, scale and extensions kept'],
    singleRoot: null,
    bakeBoneScale: false,
    uniqueNames: false,
    namings: ['keep'],
    vrm: false,
  },
  {
    id: 'godot',
    label: 'Godot 4',
    does: [...ENGINE_DOES, 'bone names without ":" or "/" (Godot replaces them); Godot humanoid names optional'],
    ...ENGINE,
    namings: ['keep', 'godot', 'mixamo'],
  },
  {
    id: 'unity',
    label: 'Unity (glTFast, UniGLTF)',
    does: [...ENGINE_DOES, 'Unity Humanoid (Mecanim) or Mixamo bone names optional'],
    ...ENGINE,
    namings: ['keep', 'unity', 'mixamo'],
  },
  {
    id: 'unreal',
    label: 'Unreal (Interchange glTF)',
    does: [...ENGINE_DOES, 'the added root bone is "root", as on the mannequin; mannequin or Mixamo names optional'],
    ...ENGINE,
    singleRoot: 'root',
    namings: ['keep', 'unreal', 'mixamo'],
  },
  {
    id: 'vrm',
    label: 'VRM 1.0 avatar',
    does: [
      ...ENGINE_DOES,
      'VRMC_vrm 1.0: the humanoid bone map from the bone roles (required bones checked), meta with the author and licence fields, a bone look-at and first-person defaults',
    ],
    ...ENGINE,
    namings: ['keep'],
    vrm: true,
  },
];

export function presetById(id: string): ExportPreset | undefined {
  return PRESETS.find((preset) => preset.id === id);
}
