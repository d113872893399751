// Whole-document edits: plain RigDocument → RigDocument functions that keep skins, joint indices, weights,
// inverse bind matrices, clips and scenes consistent (like glTF-Transform's prune() or weld()). The editor's
// commands wrap them with a label; the `rig` CLI calls them directly. Exported as the `edits` namespace.
export { EditError, type EditErrorCode } from './editError';
export { addBone, localFor, type AddBoneAt } from './addBone';
export { removeBone, mergeJoint } from './removeBone';
export { renameBone } from './renameBone';
export { reparentBone } from './reparentBone';
export { setRest, type SetRestOptions } from './setRest';
export { moveJoint, type MoveJointOptions } from './moveJoint';
export { applyTemplate, uniqueBoneName } from './applyTemplate';
export { applyFit } from './applyFit';
export { deleteMesh } from './deleteMesh';
export { deleteClip } from './deleteClip';
export { bindTarget, bindJoints, type BindMode, type BindTarget } from './bindTarget';
export { bindGroup, splitGroupWeights, applyBindGroup, type BindGroup } from './bindGroup';
export { bind, bindWeights, applyBind, bindableInstances, type BindMethod, type BindOptions } from './bind';
export { deformingJoints } from './deformingJoints';
export { restShape } from './restShape';
export { addMeshes } from './addMeshes';
export { transferPlan, transferWeights, type TransferPlan } from './transferWeights';
export {
  influenceLimitOf,
  influenceLimitOfMeshes,
  setInfluenceLimit,
  widenWeights,
  type InfluenceLimit,
} from './influenceLimit';
export { fixWeights, weightFixLabel, type WeightFix } from './weightFixes';
export {
  addIkChain,
  removeIkChain,
  setIkPin,
  setIkPole,
  setIkMode,
  pruneIkChains,
  ikChainProblem,
  renameIkChainBones,
  type NewIkChain,
} from './ikChains';
export {
  addSpringChain,
  removeSpringChain,
  setSpringSettings,
  pruneSpringChains,
  springChainProblem,
  springChainBones,
  springChainDown,
  renameSpringChainBones,
  type NewSpringChain,
} from './springChains';
