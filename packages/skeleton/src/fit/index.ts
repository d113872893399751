// Automatic skeleton fitting (see fitSkeleton.ts): pure, no DOM, runs in a Web Worker.
export {
  fitSkeleton,
  FitError,
  type FitKind,
  type FitMarkers,
  type FitOptions,
  type FittedJoint,
  type SkeletonFit,
} from './fitSkeleton';
export type { CharacterFrame, FitFacing } from './frame';
export type { FitSurface } from './voxels';
export { fitSurfaces } from './surfaces';
export { insideTest, jointsOutside } from './inside';
