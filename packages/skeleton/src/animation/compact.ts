// The thesis's compact form: a clip written per bone name, channel by channel, key by key.
//   clipFromCompact('Bend', { UpperBone: { rotation: { z: [[0, 0], [1, 45], [2, 0]] } } })
//   clipFromCompact('Bend', { UpperBone: { rotation: [[0, q0], [1, q1], [2, q0]] } })
import { quat } from 'gl-matrix';
import type { Clip, Interpolation, Track, TrackPath } from './clip.types';
import { createClip, PATHS } from './clip';
import { AnimationError } from './errors';

/** One key: [time in seconds, value], or for CUBICSPLINE [time, value, inTangent, outTangent] (missing = 0). */
export type CompactKey = readonly [number, readonly number[], (readonly number[])?, (readonly number[])?];

/** Keys of one channel, or keys with an interpolation other than the clip's default. */
export type CompactChannel =
  readonly CompactKey[] | { readonly interpolation: Interpolation; readonly keys: readonly CompactKey[] };

/**
 * Rotation as angles in degrees per axis, as the thesis writes it (`rotation: { z: sequence }`):
 * [time, degrees] keys; several axes must share their key times. Each key becomes the quaternion
 * turning about x, then y, then z (fixed axes); interpolation then runs on the quaternions.
 */
export interface CompactEulerRotation {
  readonly x?: readonly (readonly [number, number])[];
  readonly y?: readonly (readonly [number, number])[];
  readonly z?: readonly (readonly [number, number])[];
}

export interface CompactBone {
  readonly translation?: CompactChannel;
  readonly rotation?: CompactChannel | CompactEulerRotation;
  readonly scale?: CompactChannel;
  readonly weights?: CompactChannel;
}

/** Bone name → its animated channels. */
export type CompactClip = Readonly<Record<string, CompactBone>>;

export interface CompactOptions {
  /** Interpolation of channels that do not name their own; LINEAR by default. */
  readonly interpolation?: Interpolation;
  /** Clip duration; the last key time by default. */
  readonly duration?: number;
}

const WIDTH: Record<TrackPath, number | null> = { translation: 3, rotation: 4, scale: 3, weights: null };

function bad(where: string, problem: string): AnimationError {
  return new AnimationError('bad-compact', `${where}: ${problem}`);
}

/** Array.isArray for input that is typed but unchecked: it keeps the element type (Array.isArray makes it any). */
const isList = (value: unknown): value is readonly unknown[] => Array.isArray(value);

function isEuler(channel: CompactChannel | CompactEulerRotation): channel is CompactEulerRotation {
  return !Array.isArray(channel) && !('keys' in channel);
}

/** Euler-degree keys to quaternion keys. */
function eulerToKeys(euler: CompactEulerRotation, where: string): CompactKey[] {
  const axes = (['x', 'y', 'z'] as const).filter((a) => euler[a] !== undefined);
  if (axes.length === 0) throw bad(where, 'no rotation axis (x, y or z) given');
  const first = euler[axes[0]]!;
  for (const axis of axes) {
    const keys = euler[axis]!;
    if (!isList(keys)) throw bad(`${where}.${axis}`, 'expected [time, degrees] keys');
    if (keys.length !== first.length || keys.some((key, k) => key[0] !== first[k][0])) {
      throw bad(`${where}.${axis}`, `key times differ from those of ${where}.${axes[0]}`);
    }
  }
  const q = quat.create();
  return first.map(([time], k) => {
    const degrees = (axis: 'x' | 'y' | 'z') => euler[axis]?.[k][1] ?? 0;
    quat.fromEuler(q, degrees('x'), degrees('y'), degrees('z'));
    return [time, [q[0], q[1], q[2], q[3]]] as const;
  });
}

function channelToTrack(
  target: string,
  path: TrackPath,
  channel: CompactChannel | CompactEulerRotation,
  fallback: Interpolation,
): Track {
  const where = `${target}.${path}`;
  let keys: readonly CompactKey[];
  let interpolation = fallback;
  if (path === 'rotation' && isEuler(channel)) keys = eulerToKeys(channel, where);
  else if (Array.isArray(channel)) keys = channel;
  else if ('keys' in channel)
    ({ keys, interpolation } = channel as { interpolation: Interpolation; keys: CompactKey[] });
  else throw bad(where, 'expected an array of [time, value] keys');
  if (!isList(keys) || keys.length === 0) throw bad(where, 'expected a non-empty array of [time, value] keys');

  const width = WIDTH[path] ?? (isList(keys[0]?.[1]) ? keys[0][1].length : 0);
  const cubic = interpolation === 'CUBICSPLINE';
  const times = new Float32Array(keys.length);
  const values = new Float32Array(keys.length * width * (cubic ? 3 : 1));
  keys.forEach((key, k) => {
    const at = `${where}[${k}]`;
    if (!isList(key) || typeof key[0] !== 'number') throw bad(at, 'expected [time, value]');
    const parts = cubic ? [key[2], key[1], key[3]] : [key[1]]; // glTF order: in-tangent, value, out-tangent
    parts.forEach((part, p) => {
      const vector = part ?? (p === 1 || !cubic ? undefined : new Array<number>(width).fill(0));
      if (!Array.isArray(vector) || vector.length !== width || vector.some((x) => typeof x !== 'number')) {
        throw bad(at, `expected ${width} numbers`);
      }
      values.set(vector, (k * parts.length + p) * width);
    });
    times[k] = key[0];
  });
  return { target, path, interpolation, times, values };
}

/** A validated clip from the compact per-bone form. Tracks follow the object's bone and channel order. */
export function clipFromCompact(name: string, compact: CompactClip, options: CompactOptions = {}): Clip {
  const fallback = options.interpolation ?? 'LINEAR';
  const tracks: Track[] = [];
  for (const [target, bone] of Object.entries(compact)) {
    for (const path of Object.keys(bone) as TrackPath[]) {
      if (!PATHS.includes(path)) throw bad(`${target}.${path}`, `unknown channel (expected ${PATHS.join(', ')})`);
      tracks.push(channelToTrack(target, path, bone[path]!, fallback));
    }
  }
  return createClip(name, tracks, options.duration);
}

function trackToKeys(track: Track): CompactKey[] {
  const keyCount = track.times.length;
  const cubic = track.interpolation === 'CUBICSPLINE';
  const width = track.values.length / keyCount / (cubic ? 3 : 1);
  const vector = (k: number, part: number) => {
    const start = (k * (cubic ? 3 : 1) + part) * width;
    return Array.from(track.values.subarray(start, start + width));
  };
  return Array.from(track.times, (time, k) =>
    cubic ? ([time, vector(k, 1), vector(k, 0), vector(k, 2)] as const) : ([time, vector(k, 0)] as const),
  );
}

/**
 * The compact form of a clip; `clipFromCompact(clip.name, clipToCompact(clip), { interpolation })`
 * gives its tracks back, grouped by bone. Rotations come out as quaternions. Channels whose
 * interpolation is not `interpolation` (LINEAR by default) say their own.
 */
export function clipToCompact(clip: Clip, interpolation: Interpolation = 'LINEAR'): CompactClip {
  const compact: Record<string, Record<string, CompactChannel>> = {};
  clip.tracks.forEach((track, index) => {
    const bone = (compact[track.target] ??= {});
    if (bone[track.path] !== undefined) {
      throw new AnimationError('bad-compact', `${track.target}.${track.path}: animated by two tracks`, index);
    }
    const keys = trackToKeys(track);
    bone[track.path] = track.interpolation === interpolation ? keys : { interpolation: track.interpolation, keys };
  });
  return compact;
}
