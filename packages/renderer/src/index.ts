// @bonework/renderer: WebGL2 viewport for the rig model (twgl.js). See README.md.
export { Renderer, RendererError, type RendererOptions } from './renderer';
export type { SyncCounts } from './gpu/documentGpu';
export { OrbitCamera, ORBIT_RADIANS_PER_PIXEL, type ViewSide } from './camera';
export { attachCameraControls, type CameraControlOptions } from './controls';
export { documentBounds, restWorld, type Bounds } from './bounds';
export {
  DEFAULT_VIEW,
  type ViewState,
  type IkHandleView,
  type GhostView,
  type OnionSkinView,
  type MotionPathView,
  type MeshHit,
  type PickSides,
  type ViewSkinningMethod,
  type RigRuntimeLike,
} from './types';
export { TriangleBvh, createHit, type Facing, type TriangleHit } from './picking/bvh';
export { createRay, rayFromCanvas, projectToCanvas, distanceToSegment2d, type Ray } from './picking/ray';
export { matricesToDualQuaternions } from './gpu/dualQuaternion';
export * from './gizmo/layout';
export * from './gizmo/drag';
