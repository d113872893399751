// Retargeting: clips from any humanoid rig onto another (bone map, rest-pose correction, proportions, feet).
export { Retargeter, retargetClip, type RetargetOptions } from './retarget';
export {
  findBoneMap,
  humanoidRoles,
  readBoneMap,
  type BoneMap,
  type BoneMapReport,
  type MappedBone,
  type UnmappedBone,
  type FoundBy,
  type RoleAssignment,
} from './boneMap';
export { bodyPlan, type BodyPlan } from './bodyPlan';
export { readBoneName, nameWords } from './names';
export { rolesByStructure } from './structure';
export { HUMANOID_ROLES, CENTRE_ROLES, LIMB_PARTS, FINGERS, fingerRole, limbRole, type Side } from './roles';
export { RetargetError, type RetargetErrorCode } from './errors';
