// Export presets (issue 21 §2): plain data (presets.ts) and the functions that carry them out, shared by
// `rig convert --preset` and the editor's Export dialog.
export { PRESETS, presetById, type ExportPreset, type PresetId } from './presets';
export { BONE_NAMINGS, engineBoneName, type BoneNaming } from './boneNames';
export { applyPreset, type PresetOptions, type PreparedExport } from './applyPreset';
export { ExportError, isExportError, type ExportErrorCode } from './exportError';
export { VRM_REQUIRED_BONES, type VrmMeta } from './vrm';
export type { InfluenceChange } from './limitInfluences';
