// @bonework/skeleton: the framework-free rig model. See docs/ARCHITECTURE.md.
export * from './rig/transform';
export type * from './rig/skeleton.types';
export type * from './skin/skin.types';
export type * from './mesh/mesh.types';
export type * from './document';
export { emptyRigDocument } from './emptyDocument';
export * from './errors';
export * from './rig/skeleton';
export * from './rig/layout';
export * from './pose/pose';
export { relativePose, absolutePose } from './pose/relative';
export { sampleMotionPath, type MotionPathEnd } from './pose/motionPath';
export { mirrorQuat, mirrorFrameOffset, mirrorRelativePose, mirrorRelativePoses, mirrorTarget } from './pose/mirror';
export {
  PoseLibraryError,
  savePose,
  findPose,
  removePose,
  renamePoseLibraryBones,
  applyPose,
  blendTransform,
  type LibraryPose,
  type ApplyOptions,
  type PoseLibraryErrorCode,
} from './pose/library';
export * from './skin/skinMatrices';
export * from './skin/cpuSkinning';
export { writeDualQuaternion } from './skin/dualQuaternion';
export * from './runtime';
export * from './skin/skin';
export * from './skin/unboundBones';
export {
  TriangleBvh,
  createHit,
  createSurfacePoint,
  type Facing,
  type TriangleHit,
  type SurfacePoint,
} from './mesh/triangleBvh';
export * from './serialize/skeleton';
export * from './serialize/skin';
export { readRigDocument, readTransform } from './serialize/document';
export { readIkChains, ikChainsToJson } from './serialize/ikChains';
export { readPoseLibrary, poseLibraryToJson } from './serialize/poseLibrary';
export { readSpringChains, springChainsToJson } from './serialize/springChains';
export * from './spring';
/** The readers the file formats are made of (field-path errors), for other stored formats to use. */
export * as json from './serialize/json';
export * from './animation';
export * from './weights';
export * from './templates';
export * from './fit';
export * from './paint';
export { matrixToTransform, rotationOfMatrix } from './math/transform';
export * as edits from './edit';
export {
  EditError,
  type EditErrorCode,
  type BindTarget,
  type BindGroup,
  type BindMethod,
  type BindMode,
  type WeightFix,
  type InfluenceLimit,
  type TransferPlan,
} from './edit';
export * from './ik';
export * from './retarget';
export * from './library';
