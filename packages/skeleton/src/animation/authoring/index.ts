// Key authoring: per-key interpolation and bezier handles over glTF tracks, and key edits on clips.
export * from './errors';
export {
  keyedTrack,
  toGltfTrack,
  sampleKeyedTrack,
  autoTangent,
  segmentHandles,
  gltfInterpolationOf,
  holdTime,
} from './keyedTrack';
export type { Key, KeyedTrack, KeyInterpolation } from './keyedTrack';
export {
  KEY_MERGE_DISTANCE,
  findTrack,
  insertKey,
  insertKeys,
  deleteKeys,
  moveKeys,
  earliestMove,
  setKeyInterpolation,
  setKeyHandles,
  copyKeys,
  pasteKeys,
  keyTimes,
} from './keyEdits';
export type { KeyRef, NewKey, KeyClipboard } from './keyEdits';
export {
  HANDLE_TYPES,
  autoSlope,
  autoClampedSlope,
  vectorSlopes,
  handlesFromSlopes,
  slopesOf,
  slopesOfType,
  withHandleType,
  handleTypeOf,
  draggedSlopes,
  easingSlopes,
  easeKeys,
} from './tangents';
export type { HandleType, Easing, Slopes } from './tangents';
export { setHandleType, easeSegments, dragHandle } from './handleEdits';
export {
  simplifyClip,
  cleanClip,
  CLEAN_TOLERANCE,
  bakeClip,
  snapKeysToFrames,
  scaleKeys,
  reverseKeys,
  loopMatch,
  setKeyValues,
} from './keyTools';
export type {
  SimplifyOptions,
  SimplifyResult,
  SimplifyTolerance,
  BakeOptions,
  ChannelSampler,
  TimeRange,
} from './keyTools';
