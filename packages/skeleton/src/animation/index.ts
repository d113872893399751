// Keyframe animation: clips, glTF interpolation, sampling into a Pose, the compact form, a player.
export type * from './clip.types';
export * from './errors';
export { createClip, validateTrack, trackComponents, lastKeyTime } from './clip';
export { KeyCursor } from './keyCursor';
export { TrackSampler } from './trackSampler';
export { compileClip, sampleClip, prepareMorphWeights } from './binding';
export type { ClipBinding, BoundTrack, UnresolvedTrack, PoseChannels } from './binding';
export { clipFromCompact, clipToCompact } from './compact';
export type {
  CompactClip,
  CompactBone,
  CompactChannel,
  CompactKey,
  CompactEulerRotation,
  CompactOptions,
} from './compact';
export { blendPoses, copyPose } from './blend';
export { Player } from './player';
export { LayeredSampler, bakeLayers, overrideLayer, additiveLayer } from './layers';
export type { ClipLayer, LayerMode, BakeLayersOptions } from './layers';
export type { PlayMode } from './player';
// Clip files live with the other file formats in serialize/; exported here with the rest of the clip API.
export { CLIP_FORMAT, CLIP_VERSION, clipToJson, clipFromJson, stringifyClip, parseClip } from '../serialize/clip';
export type { ClipFile, TrackJson } from '../serialize/clip';
export * from './authoring';
