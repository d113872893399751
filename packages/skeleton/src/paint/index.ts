// Weight painting: brushes, auto-normalize, locks, X-mirror and the weight tools, as pure functions
// over typed arrays. Flow: paintableFromSkin once per primitive, buildPaintSurface once per pose,
// then per stroke beginStroke → dab… → endStroke ({before, after} = one undo step).
export { PaintError, type PaintErrorCode } from './errors';
export {
  createPaintable,
  paintableFromSkin,
  skinFromPaintable,
  writeVertex,
  clonePaintable,
  jointWeight,
  vertexWeightSum,
  copySkin,
  type PaintableWeights,
  type JointLocks,
} from './paintable';
export { setJointWeight } from './edit';
export { buildVertexGrid, queryVertexGrid, nearestVertex, type VertexGrid } from './grid';
export { buildAdjacency, type VertexAdjacency } from './adjacency';
export { mirrorBoneName, mirrorJointTable, mirrorVertexTable, buildPaintMirror, type PaintMirror } from './mirror';
export {
  defaultBrush,
  falloffAt,
  frontFacingMask,
  buildPaintSurface,
  reposeSurface,
  type Brush,
  type BlendMode,
  type Falloff,
  type VertexFilter,
  type PaintSurface,
  type SurfaceOptions,
} from './brush';
export {
  beginStroke,
  dab,
  endStroke,
  type StrokeSettings,
  type PaintStroke,
  type DabResult,
  type StrokeResult,
} from './stroke';
export { sampleWeight, sampleWeightOnTriangle, type WeightSample } from './sample';
export { normalizeAll, limitTotal, cleanWeights, smoothAll, mirrorWeights } from './tools';
export { vertexInfluences, setVertexWeight, recordEdit, type Influence } from './inspector';
