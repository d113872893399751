import type { Animation, Node } from '@gltf-transform/core';
import type { Clip, Interpolation, Track, TrackPath } from '@bonework/skeleton';
import { readFloats } from './accessors';

const PATHS: ReadonlySet<string> = new Set<TrackPath>(['translation', 'rotation', 'scale', 'weights']);
const INTERPOLATIONS: ReadonlySet<string> = new Set<Interpolation>(['STEP', 'LINEAR', 'CUBICSPLINE']);

export interface AnimationContext {
  readonly boneName: (node: Node) => string;
  readonly warn: (message: string) => void;
}

/** One glTF animation → one clip; every usable channel becomes a track, in channel order. */
export function importAnimation(
  animation: Animation,
  index: number,
  name: string,
  context: AnimationContext,
): { clip: Clip; channels: number[] } {
  const tracks: Track[] = [];
  const channels: number[] = [];
  let duration = 0;
  animation.listChannels().forEach((channel, channelIndex) => {
    const where = `animations[${index}].channels[${channelIndex}]`;
    const node = channel.getTargetNode();
    const path = channel.getTargetPath();
    const sampler = channel.getSampler();
    const input = sampler?.getInput();
    const output = sampler?.getOutput();
    if (!node || !path || !PATHS.has(path) || !sampler || !input || !output) {
      context.warn(`${where}: target "${path ?? 'none'}" is not a node transform or weights; kept unchanged on export`);
      return;
    }
    const interpolation = sampler.getInterpolation();
    if (!INTERPOLATIONS.has(interpolation)) {
      context.warn(`${where}: interpolation ${interpolation} is unknown; kept unchanged on export`);
      return;
    }
    const times = readFloats(input);
    if (times.length > 0) duration = Math.max(duration, times[times.length - 1]);
    channels.push(channelIndex);
    tracks.push({
      target: context.boneName(node),
      path,
      interpolation,
      times,
      values: readFloats(output),
    });
  });
  return { clip: { name, duration, tracks }, channels };
}
