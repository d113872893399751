// Building and checking clips: plain data in, plain data out.
import type { Clip, Interpolation, Track, TrackPath } from './clip.types';
import { AnimationError } from './errors';

/** Floats per key value of a path; weights have one per morph target, so they depend on the track. */
const FIXED_COMPONENTS: Record<Exclude<TrackPath, 'weights'>, number> = {
  translation: 3,
  rotation: 4,
  scale: 3,
};

export const PATHS: readonly TrackPath[] = ['translation', 'rotation', 'scale', 'weights'];
export const INTERPOLATIONS: readonly Interpolation[] = ['STEP', 'LINEAR', 'CUBICSPLINE'];

/** Floats stored per key: CUBICSPLINE keeps in-tangent, value and out-tangent. */
function floatsPerComponent(track: Track): number {
  return track.interpolation === 'CUBICSPLINE' ? 3 : 1;
}

/** Floats in one key value of the track (3, 4, or the morph target count for weights). */
export function trackComponents(track: Track): number {
  if (track.path !== 'weights') return FIXED_COMPONENTS[track.path];
  const keys = track.times.length;
  return keys === 0 ? 0 : track.values.length / (keys * floatsPerComponent(track));
}

/**
 * Throws an {@link AnimationError} unless the track is one glTF could store: at least one key,
 * finite strictly increasing times, finite values, and values.length = components × keys
 * (× 3 for CUBICSPLINE). `index` only labels the error.
 */
export function validateTrack(track: Track, index = -1): void {
  const label = `track ${index >= 0 ? index + ' ' : ''}(${track.target}.${track.path})`;
  const { times, values } = track;
  if (!PATHS.includes(track.path)) throw new AnimationError('unknown-path', `${label}: unknown path`, index);
  if (!INTERPOLATIONS.includes(track.interpolation)) {
    throw new AnimationError(
      'unknown-interpolation',
      `${label}: unknown interpolation "${track.interpolation}"`,
      index,
    );
  }
  if (times.length === 0) throw new AnimationError('empty-track', `${label}: no keys`, index);
  for (let k = 0; k < times.length; k++) {
    const t = times[k];
    if (!Number.isFinite(t) || (k > 0 && !(t > times[k - 1]))) {
      throw new AnimationError(
        'times-not-increasing',
        `${label}: times[${k}] = ${t} is not after times[${k - 1}]`,
        index,
      );
    }
  }
  const components = trackComponents(track);
  if (!Number.isInteger(components) || components < 1) {
    throw new AnimationError(
      'bad-value-count',
      `${label}: ${values.length} values do not fit ${times.length} keys`,
      index,
    );
  }
  const expected = components * times.length * floatsPerComponent(track);
  if (values.length !== expected) {
    throw new AnimationError('bad-value-count', `${label}: ${values.length} values, expected ${expected}`, index);
  }
  for (let i = 0; i < values.length; i++) {
    if (!Number.isFinite(values[i])) {
      throw new AnimationError('bad-value', `${label}: values[${i}] = ${values[i]}`, index);
    }
  }
}

/** Time of the last key over all tracks (0 for a clip without tracks). */
export function lastKeyTime(tracks: readonly Track[]): number {
  let end = 0;
  for (const track of tracks) end = Math.max(end, track.times[track.times.length - 1]);
  return end;
}

/**
 * A validated clip. Its duration is the last key time, unless a longer one is given
 * (a clip may hold still after its last key).
 */
export function createClip(name: string, tracks: readonly Track[], duration?: number): Clip {
  tracks.forEach(validateTrack);
  const end = lastKeyTime(tracks);
  if (duration !== undefined && !(duration >= end)) {
    throw new AnimationError('bad-value', `clip "${name}": duration ${duration} is before the last key at ${end}`);
  }
  return { name, duration: duration ?? end, tracks };
}
