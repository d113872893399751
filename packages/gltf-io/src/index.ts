// @bonework/gltf-io: glTF/GLB ↔ the Bonework rig model, on glTF-Transform. Browser-safe (no fs);
// Node file helpers are in ./node.ts. See README.md.
export { importGltf, type ImportOptions } from './import/importGltf';
export type { ImportResult } from './import/convert';
export { readDocument, type GltfInput } from './read';
export type { GltfSource } from './source';
export type { ResourceLookup } from './resources';
export { openGltf, type GltfFile } from './lazy';
export { GltfError, isGltfError, type GltfErrorCode } from './errors';
export { exportGltf, type ExportOptions, type ExportResult } from './export/exportGltf';
export { skinErrors, validateWithKhronos, type KhronosReport } from './validate';
export { posePrimitives, findClip, type PoseOptions, type PoseReport, type PosedPrimitive } from './pose';
export { readBvh, type BvhResult } from './bvh/readBvh';
export { BvhError, checkBvh, type BvhErrorCode } from './bvh/checkBvh';
export {
  PRESETS,
  presetById,
  BONE_NAMINGS,
  ExportError,
  isExportError,
  VRM_REQUIRED_BONES,
  type ExportPreset,
  type PresetId,
  type BoneNaming,
  type PresetOptions,
  type ExportErrorCode,
  type VrmMeta,
} from './export/presets';
export { readFbx, type FbxResult } from './fbx/readFbx';
export { FbxError, type FbxErrorCode } from './fbx/fbxError';
