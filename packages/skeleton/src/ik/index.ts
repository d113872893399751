// Inverse kinematics on a Pose: solvers that write ordinary local rotations (glTF keys rotations, not IK).
export type { IkStatus } from './world';
export { IkError, type IkErrorCode } from './errors';
export { TwoBoneChain, createTwoBoneChain, type TwoBoneOptions } from './twoBone';
export { Chain, createChain, type ChainOptions, type JointLimit } from './chain';
export { Pin, createPin, type IkChain } from './pin';
export type { IkChainSpec, IkChainKind, IkPin } from './ikChain.types';
export { IkRig, type IkRigChain } from './ikRig';
export { bakeIk, BakeIkError, type BakeIkOptions } from './bake';
