// Binds: automatic (bone heat, geodesic voxels where heat bleeds), nearest bone and empty weights, as pure functions over typed arrays.
export type { BoneSegment, BindInput, CancelSignal, AutomaticWeightsOptions } from './weights.types';
export { CancelledError, WeightsInputError, type WeightsInputErrorCode } from './errors';
export { boneSegmentsFromSkeleton, type BoneSegmentOptions } from './segments';
export { weldByPosition, type WeldedMesh } from './weld';
export { cotangentLaplacian, type MeshLaplacian } from './laplacian';
export { multiplyCsr, csrFromDense, type CsrMatrix } from './csr';
export {
  solvePcg,
  createPcgWorkspace,
  incompleteCholesky,
  jacobiPreconditioner,
  inverseDiagonal,
  type Preconditioner,
  type PcgWorkspace,
  type PcgOptions,
  type PcgResult,
} from './pcg';
export { prepareBindInput, type PreparedBindInput } from './input';
export {
  computeAutomaticWeights,
  prepareHeatSystems,
  HeatBoneSolver,
  type HeatSystems,
  type BoneSolution,
} from './automatic';
export { HeatSolvePool, computeAutomaticWeightsInPool, defaultHeatPoolSize, type HeatSolveOptions } from './heatPool';
export type { HeatRequest, HeatReply, HeatWorker } from './heatProtocol';
export { createHeatWorkerHandler } from './heatWorker';
export { computeVoxelWeights, type VoxelWeightsOptions } from './voxel';
export { voxelizeSolid, type VoxelSolid } from './voxelSolid';
export { computeChosenWeights, type AutomaticChoiceOptions } from './automaticChoice';
export { keepToOwnLimb } from './limbConstraint';
export { computeNearestBoneWeights, type NearestBoneOptions } from './nearest';
export { emptyWeights } from './empty';
export {
  limbsOfBones,
  limbsOfJoints,
  limbsBorder,
  measureBleed,
  LIMBS,
  type Limb,
  type BleedOptions,
  type BleedReport,
} from './bleed';
export {
  weightReport,
  skinnedParts,
  foreignJointsOf,
  DEFAULT_CLEAN_THRESHOLD,
  type WeightReport,
  type WeightReportOptions,
  type BoneWeightLine,
  type VertexSet,
  type SkinnedPart,
} from './report';
export {
  transferWeights,
  type TransferSurface,
  type TransferSource,
  type TransferOptions,
  type TransferResult,
} from './transfer';
