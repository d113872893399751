// A clip resolved against one skeleton layout, and sampling it into a pose.
import type { SkeletonLayout } from '../rig/layout';
import type { Clip, TrackPath } from './clip.types';
import { validateTrack } from './clip';
import { AnimationError } from './errors';
import { TrackSampler } from './trackSampler';

/** The part of a pose that animation writes; `Pose` (pose/pose.ts) is one. */
export interface PoseChannels {
  readonly layout: SkeletonLayout;
  /** xyz per bone. */
  readonly translations: Float32Array;
  /** xyzw per bone. */
  readonly rotations: Float32Array;
  /** xyz per bone. */
  readonly scales: Float32Array;
  /** Morph target weights of the meshes hanging under a bone, keyed by bone index. */
  readonly morphWeights: Map<number, Float32Array>;
}

/** One track whose target bone exists, ready to sample. */
export interface BoundTrack {
  /** Index into clip.tracks. */
  readonly track: number;
  readonly bone: number;
  readonly path: TrackPath;
  readonly sampler: TrackSampler;
}

/** A track whose target bone the layout does not have; it is skipped, not an error. */
export interface UnresolvedTrack {
  readonly track: number;
  readonly target: string;
}

/**
 * A clip compiled for one skeleton layout: targets resolved to bone indices once, samplers built.
 * The samplers remember their last keys, so give each player its own binding.
 */
export interface ClipBinding {
  readonly clip: Clip;
  readonly layout: SkeletonLayout;
  readonly tracks: readonly BoundTrack[];
  readonly unresolved: readonly UnresolvedTrack[];
}

/** Validates the clip's tracks and resolves their targets by bone name (missing bones are reported). */
export function compileClip(clip: Clip, layout: SkeletonLayout): ClipBinding {
  const tracks: BoundTrack[] = [];
  const unresolved: UnresolvedTrack[] = [];
  clip.tracks.forEach((track, index) => {
    validateTrack(track, index);
    const bone = layout.indexOf(track.target);
    if (bone < 0) unresolved.push({ track: index, target: track.target });
    else tracks.push({ track: index, bone, path: track.path, sampler: new TrackSampler(track) });
  });
  return { clip, layout, tracks, unresolved };
}

/**
 * Gives the pose a morph weight array for every bone the clip animates weights of and that has
 * none yet (sized to the track). sampleClip calls it on its first use of a pose; call it yourself
 * to keep even that allocation out of the frame loop.
 */
export function prepareMorphWeights(binding: ClipBinding, pose: PoseChannels): void {
  for (const bound of binding.tracks) {
    if (bound.path === 'weights' && !pose.morphWeights.has(bound.bone)) {
      pose.morphWeights.set(bound.bone, new Float32Array(bound.sampler.components));
    }
  }
}

/**
 * Writes the clip's values at `time` (seconds, clamped to the keys) into the pose's local TRS and
 * morph weights. Bones and channels the clip does not animate are left as they are, so reset the
 * pose to rest first when the clip should stand alone. Creates no objects or arrays once the pose is prepared.
 */
export function sampleClip(binding: ClipBinding, time: number, pose: PoseChannels): void {
  if (pose.layout !== binding.layout) {
    throw new AnimationError('layout-mismatch', `clip "${binding.clip.name}" was compiled for another skeleton`);
  }
  const tracks = binding.tracks;
  for (let i = 0; i < tracks.length; i++) {
    const { bone, path, sampler } = tracks[i];
    switch (path) {
      case 'translation':
        sampler.sample(time, pose.translations, 3 * bone);
        break;
      case 'rotation':
        sampler.sample(time, pose.rotations, 4 * bone);
        break;
      case 'scale':
        sampler.sample(time, pose.scales, 3 * bone);
        break;
      case 'weights': {
        let weights = pose.morphWeights.get(bone);
        if (weights === undefined) {
          prepareMorphWeights(binding, pose);
          weights = pose.morphWeights.get(bone)!;
        }
        // A pose array shorter than the track keeps its own length: typed arrays drop writes past the end.
        sampler.sample(time, weights, 0);
        break;
      }
    }
  }
}
