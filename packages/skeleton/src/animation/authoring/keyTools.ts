// Key tools over whole clips: simplify within a tolerance, clean, bake, snap to frames, scale in time,
// reverse, loop-match. Pure functions like keyEdits.ts: a new clip out, sharing the tracks they do not
// change, and the very same clip when nothing changes (so that an editor records no empty undo step).
//
// Simplify and clean work on the glTF tracks as stored (that is what plays): a key goes when the curve
// through the keys left reproduces the original within the tolerance at every original key time (and,
// for CUBICSPLINE, half-way between them too, since a cubic bends between its keys). Interpolation is the
// glTF one of interpolate.ts. The other tools move keys in time and work on the authoring form
// (keyedTrack.ts), so interpolation per key, handles and hold keys come along.
import type { Clip, Track, TrackPath } from '../clip.types';
import { lastKeyTime, trackComponents } from '../clip';
import { hermiteValues, lerpValues, normalizeQuatAt, slerpBetween } from '../interpolate';
import { TrackSampler } from '../trackSampler';
import { KeyEditError } from './errors';
import { keyedTrack, type Key, type KeyInterpolation } from './keyedTrack';
import { KEY_MERGE_DISTANCE, withTracks, type KeyRef } from './keyEdits';

/** Largest error allowed per channel kind: degrees for rotations, scene units for translations and scale. */
export interface SimplifyTolerance {
  /** Degrees of angle between the original and the simplified rotation; 0.5 by default. */
  readonly rotation?: number;
  /** Distance in scene units; 0.001 by default. */
  readonly translation?: number;
  /** Distance between scale vectors; 0.001 by default. */
  readonly scale?: number;
  /** Largest difference of one morph weight; 0.001 by default. */
  readonly weights?: number;
}

export interface SimplifyOptions {
  readonly tolerance?: SimplifyTolerance;
  /** Only the tracks of these bones; every track by default. */
  readonly targets?: ReadonlySet<string>;
  /**
   * Always keep the keys where a component reaches its highest or lowest value in the track (rotations:
   * of the quaternion, each key in the hemisphere of the one before), so that peaks stay where they were.
   * True by default.
   */
  readonly keepExtremes?: boolean;
}

export interface SimplifyResult {
  readonly clip: Clip;
  /** Keys in the simplified clip, and in the original one. */
  readonly keys: number;
  readonly originalKeys: number;
  /** Largest error left per channel kind, in the tolerance's units (0 where nothing was removed). */
  readonly maxError: Readonly<Record<TrackPath, number>>;
}

const DEFAULT_TOLERANCE: Required<SimplifyTolerance> = {
  rotation: 0.5,
  translation: 0.001,
  scale: 0.001,
  weights: 0.001,
};

/**
 * How far apart two values are, as a number that grows with the true error (so that maxima compare
 * without a square root or an arc cosine per key); `toUnits` turns it into the tolerance's units.
 */
interface Metric {
  distance(a: Float32Array, i: number, b: Float32Array, j: number, components: number): number;
  fromUnits(tolerance: number): number;
  toUnits(distance: number): number;
}

const EUCLIDEAN: Metric = {
  distance(a, i, b, j, components) {
    let sum = 0;
    for (let c = 0; c < components; c++) sum += (a[i + c] - b[j + c]) ** 2;
    return sum;
  },
  fromUnits: (t) => t * t,
  toUnits: (d) => Math.sqrt(d),
};

/** Per weight: the largest difference of one component. */
const LARGEST: Metric = {
  distance(a, i, b, j, components) {
    let worst = 0;
    for (let c = 0; c < components; c++) worst = Math.max(worst, Math.abs(a[i + c] - b[j + c]));
    return worst;
  },
  fromUnits: (t) => t,
  toUnits: (d) => d,
};

/** The angle between two rotations, as 1 − |cos(angle / 2)| (sign-blind: q and −q are one rotation). */
const ANGLE: Metric = {
  distance(a, i, b, j) {
    const dot = a[i] * b[j] + a[i + 1] * b[j + 1] + a[i + 2] * b[j + 2] + a[i + 3] * b[j + 3];
    // Norms by hand: Math.hypot is several times slower, and this runs for every key of every segment tried.
    const na = a[i] * a[i] + a[i + 1] * a[i + 1] + a[i + 2] * a[i + 2] + a[i + 3] * a[i + 3];
    const nb = b[j] * b[j] + b[j + 1] * b[j + 1] + b[j + 2] * b[j + 2] + b[j + 3] * b[j + 3];
    return 1 - Math.min(1, Math.abs(dot) / (Math.sqrt(na * nb) || 1));
  },
  fromUnits: (degrees) => 1 - Math.cos((degrees * Math.PI) / 360),
  toUnits: (d) => (360 / Math.PI) * Math.acos(Math.max(-1, Math.min(1, 1 - d))),
};

const METRIC: Record<TrackPath, Metric> = {
  rotation: ANGLE,
  translation: EUCLIDEAN,
  scale: EUCLIDEAN,
  weights: LARGEST,
};

function sameAt(values: Float32Array, a: number, b: number, width: number): boolean {
  for (let i = 0; i < width; i++) if (values[a + i] !== values[b + i]) return false;
  return true;
}

/** The keys (indices) where some component is highest or lowest. */
function extremeKeys(track: Track, components: number, stride: number, offset: number, keep: Uint8Array): void {
  const n = track.times.length;
  const { values } = track;
  const rotation = track.path === 'rotation';
  const sign = new Float64Array(n).fill(1);
  if (rotation) {
    for (let k = 1; k < n; k++) {
      let dot = 0;
      for (let c = 0; c < 4; c++) dot += values[(k - 1) * stride + offset + c] * values[k * stride + offset + c];
      sign[k] = dot < 0 ? -sign[k - 1] : sign[k - 1];
    }
  }
  for (let c = 0; c < components; c++) {
    let lo = 0,
      hi = 0;
    for (let k = 1; k < n; k++) {
      const x = sign[k] * values[k * stride + offset + c];
      if (x < sign[lo] * values[lo * stride + offset + c]) lo = k;
      if (x > sign[hi] * values[hi * stride + offset + c]) hi = k;
    }
    keep[lo] = keep[hi] = 1;
  }
}

/**
 * The track with only the keys it needs to stay within `tolerance` (the tolerance's units) of the
 * original: Ramer–Douglas–Peucker over the keys, the error measured at every original key time (and
 * half-way between keys for CUBICSPLINE), so that a segment is split at its worst key until none is
 * off by more. STEP tracks lose only keys that repeat the one before (what they play never changes).
 */
function simplifyTrack(track: Track, tolerance: number, keepExtremes: boolean): { track: Track; error: number } {
  const { times, values, interpolation } = track;
  const n = times.length;
  if (n <= 2) return { track, error: 0 };
  const components = trackComponents(track);
  const cubic = interpolation === 'CUBICSPLINE';
  const stride = cubic ? 3 * components : components;
  const offset = cubic ? components : 0;
  const keep = new Uint8Array(n);
  keep[0] = keep[n - 1] = 1;
  const metric = METRIC[track.path];
  let worstKept = 0;

  if (interpolation === 'STEP') {
    for (let k = 1; k < n - 1; k++) if (!sameAt(values, k * stride, (k - 1) * stride, components)) keep[k] = 1;
  } else {
    if (keepExtremes) extremeKeys(track, components, stride, offset, keep);
    const rotation = track.path === 'rotation';
    const limit = metric.fromUnits(tolerance);
    const out = new Float32Array(components);
    // For cubic tracks: the original half-way between keys, and the two end keys of a segment (in, value, out each).
    const middles = cubic ? new Float32Array((n - 1) * components) : out;
    const ends = new Float32Array(6 * components);
    if (cubic) {
      const sampler = new TrackSampler(track);
      for (let k = 0; k + 1 < n; k++) sampler.sample((times[k] + times[k + 1]) / 2, middles, k * components);
    }
    /** The curve from kept key a to kept key b at `time`, into out. */
    const between = (a: number, b: number, time: number) => {
      const dt = times[b] - times[a];
      const u = (time - times[a]) / dt;
      if (cubic) {
        hermiteValues(ends, 0, components, u, dt, out, 0);
        if (rotation) normalizeQuatAt(out, 0);
      } else if (rotation) slerpBetween(values, a * stride, values, b * stride, u, out, 0);
      else lerpValues(values, a * stride, b * stride, components, u, out, 0);
    };
    const stack: number[] = [];
    let previous = 0;
    for (let k = 1; k < n; k++) {
      if (!keep[k]) continue;
      stack.push(previous, k);
      previous = k;
    }
    while (stack.length) {
      const b = stack.pop()!;
      const a = stack.pop()!;
      if (b - a < 2) continue; // two neighbouring keys: the original segment itself
      if (cubic) {
        ends.set(values.subarray(a * stride, (a + 1) * stride), 0);
        ends.set(values.subarray(b * stride, (b + 1) * stride), stride);
      }
      let split = -1;
      let worst = 0;
      for (let k = a + 1; k < b; k++) {
        between(a, b, times[k]);
        const d = metric.distance(out, 0, values, k * stride + offset, components);
        if (d > worst) {
          worst = d;
          split = k;
        }
      }
      if (cubic) {
        for (let k = a; k < b; k++) {
          between(a, b, (times[k] + times[k + 1]) / 2);
          const d = metric.distance(out, 0, middles, k * components, components);
          if (d > worst) {
            worst = d;
            split = k === a ? k + 1 : k; // a key inside the segment, next to the worst half-way point
          }
        }
      }
      if (worst > limit) {
        keep[split] = 1;
        stack.push(a, split, split, b);
      } else worstKept = Math.max(worstKept, worst);
    }
  }

  let count = 0;
  for (let k = 0; k < n; k++) count += keep[k];
  if (count === n) return { track, error: 0 };
  const newTimes = new Float32Array(count);
  const newValues = new Float32Array(count * stride);
  for (let k = 0, j = 0; k < n; k++) {
    if (!keep[k]) continue;
    newTimes[j] = times[k];
    newValues.set(values.subarray(k * stride, (k + 1) * stride), j * stride);
    // LINEAR rotations: each kept key in the hemisphere of the one before (slerp plays the same either way).
    if (track.path === 'rotation' && interpolation === 'LINEAR' && j > 0) {
      const p = (j - 1) * stride;
      const q = j * stride;
      let dot = 0;
      for (let c = 0; c < 4; c++) dot += newValues[p + c] * newValues[q + c];
      if (dot < 0) for (let c = 0; c < 4; c++) newValues[q + c] = -newValues[q + c];
    }
    j++;
  }
  return {
    track: { ...track, times: newTimes, values: newValues },
    error: metric.toUnits(worstKept),
  };
}

const countKeys = (tracks: readonly Track[]) => tracks.reduce((n, t) => n + t.times.length, 0);

function checkTolerance(tolerance: SimplifyTolerance): Required<SimplifyTolerance> {
  const t = { ...DEFAULT_TOLERANCE, ...tolerance };
  for (const [kind, value] of Object.entries(t)) {
    if (!(value >= 0) || !Number.isFinite(value))
      throw new KeyEditError('bad-value', `the ${kind} tolerance must be a number ≥ 0, not ${value}`);
  }
  return t;
}

/**
 * Removes the keys that the clip does not need to stay within the tolerance: the first and last key of
 * every track stay (and the extremes, see keepExtremes). Returns the clip (the same object when no key
 * could go), how many keys remain and the largest error left.
 */
export function simplifyClip(clip: Clip, options: SimplifyOptions = {}): SimplifyResult {
  const tolerance = checkTolerance(options.tolerance ?? {});
  const keepExtremes = options.keepExtremes ?? true;
  const maxError: Record<TrackPath, number> = { translation: 0, rotation: 0, scale: 0, weights: 0 };
  let changed = false;
  const tracks = clip.tracks.map((track) => {
    if (options.targets && !options.targets.has(track.target)) return track;
    const result = simplifyTrack(track, tolerance[track.path], keepExtremes);
    maxError[track.path] = Math.max(maxError[track.path], result.error);
    changed ||= result.track !== track;
    return result.track;
  });
  const originalKeys = countKeys(clip.tracks);
  if (!changed) return { clip, keys: originalKeys, originalKeys, maxError };
  return { clip: { ...clip, tracks }, keys: countKeys(tracks), originalKeys, maxError };
}

/** Tolerance of cleaning: far below anything visible, above float32 noise. */
export const CLEAN_TOLERANCE = 1e-5;

/**
 * Removes the keys that change nothing (within CLEAN_TOLERANCE in every unit, degrees for rotations):
 * those the interpolation of their neighbours reproduces. Extremes are not kept for their own sake.
 */
export function cleanClip(clip: Clip, targets?: ReadonlySet<string>): Clip {
  const t = CLEAN_TOLERANCE;
  return simplifyClip(clip, {
    tolerance: { rotation: t, translation: t, scale: t, weights: t },
    targets,
    keepExtremes: false,
  }).clip;
}

// ——— Tools that move keys in time (authoring form) ———

type KeyMap = (keys: readonly Key[], track: Track) => readonly Key[] | null;

const sameArray = (a: Float32Array, b: Float32Array) => a.length === b.length && a.every((x, i) => x === b[i]);

/**
 * The rebuilt clip, with the original track objects wherever a track came out as it was, and the
 * original clip itself when every track did (and the duration is the same).
 */
function settled(clip: Clip, next: Clip, duration: number): Clip {
  const tracks = next.tracks.map((track) => {
    const old = clip.tracks.find((t) => t.target === track.target && t.path === track.path);
    return old &&
      old.interpolation === track.interpolation &&
      sameArray(old.times, track.times) &&
      sameArray(old.values, track.values)
      ? old
      : track;
  });
  const end = Math.max(lastKeyTime(tracks), duration);
  const same = tracks.length === clip.tracks.length && tracks.every((t, i) => t === clip.tracks[i]);
  return same && end === clip.duration ? clip : { ...next, tracks, duration: end };
}

/** Applies a key list edit to the chosen tracks; `null` from the edit = unchanged. */
function editTracks(clip: Clip, targets: ReadonlySet<string> | undefined, edit: KeyMap, duration?: number): Clip {
  const changed = new Map<number, readonly Key[]>();
  clip.tracks.forEach((track, i) => {
    if (targets && !targets.has(track.target)) return;
    const keys = edit(keyedTrack(track).keys, track);
    if (keys) changed.set(i, keys);
  });
  if (changed.size === 0) return clip;
  return settled(clip, withTracks(clip, changed), duration ?? clip.duration);
}

/** Keys sorted by time with those closer than KEY_MERGE_DISTANCE merged: the one `rank` prefers wins. */
function merged(keys: readonly Key[], rank: (k: number) => number): Key[] {
  const order = keys.map((_, k) => k).sort((a, b) => keys[a].time - keys[b].time || rank(a) - rank(b));
  const out: { key: Key; rank: number }[] = [];
  for (const k of order) {
    const last = out[out.length - 1];
    if (last && keys[k].time - last.key.time < KEY_MERGE_DISTANCE) {
      if (rank(k) < last.rank) out[out.length - 1] = { key: keys[k], rank: rank(k) };
    } else out.push({ key: keys[k], rank: rank(k) });
  }
  return out.map((o) => o.key);
}

function checkFps(fps: number): void {
  if (!(fps > 0) || !Number.isFinite(fps)) throw new KeyEditError('bad-value', `frame rate ${fps} is not a number > 0`);
}

/**
 * Moves every key to the nearest whole frame at `fps`. Keys landing on one frame become one: the key
 * that was nearest to it stays.
 */
export function snapKeysToFrames(clip: Clip, fps: number, targets?: ReadonlySet<string>): Clip {
  checkFps(fps);
  const frameOf = (time: number) => Math.fround(Math.round(time * fps) / fps);
  return editTracks(clip, targets, (keys) => {
    if (keys.every((key) => key.time === frameOf(key.time))) return null;
    const snapped = keys.map((key) => ({ ...key, time: frameOf(key.time) }));
    return merged(snapped, (k) => Math.abs(keys[k].time - snapped[k].time));
  });
}

/**
 * Scales key times around `pivot` by `factor` (> 0): 2 makes the motion twice as slow. Values and
 * handles stay, so the slopes follow. A key that would go before 0 s throws `negative-time`; keys that
 * meet become one (the one that was nearest to the pivot stays).
 */
export function scaleKeys(clip: Clip, factor: number, pivot: number, targets?: ReadonlySet<string>): Clip {
  if (!(factor > 0) || !Number.isFinite(factor))
    throw new KeyEditError('bad-value', `scale factor ${factor} is not a number > 0`);
  if (!Number.isFinite(pivot)) throw new KeyEditError('bad-value', `pivot time ${pivot} is not a number`);
  if (factor === 1) return clip;
  const map = (time: number) => Math.fround(pivot + (time - pivot) * factor);
  return editTracks(
    clip,
    targets,
    (keys) => {
      const scaled = keys.map((key) => {
        const time = map(key.time);
        if (time < 0)
          throw new KeyEditError('negative-time', `a key at ${key.time.toFixed(3)} s would go to ${time.toFixed(3)} s`);
        return { ...key, time };
      });
      return merged(scaled, (k) => Math.abs(keys[k].time - pivot));
    },
    targets ? clip.duration : Math.max(0, map(clip.duration)),
  );
}

export interface TimeRange {
  readonly start: number;
  readonly end: number;
}

function checkRange(range: TimeRange): void {
  if (!Number.isFinite(range.start) || !Number.isFinite(range.end) || range.start < 0 || !(range.end >= range.start))
    throw new KeyEditError('bad-value', `range ${range.start}–${range.end} s is not a range of times ≥ 0`);
}

/**
 * Plays the keys inside `range` (the whole clip by default) backwards: a key at t goes to start + end − t.
 * Each segment keeps its curve: its interpolation moves to the key that now starts it, and the handles
 * of a key swap sides. Keys outside the range stay.
 */
export function reverseKeys(
  clip: Clip,
  range: TimeRange = { start: 0, end: clip.duration },
  targets?: ReadonlySet<string>,
): Clip {
  checkRange(range);
  const { start, end } = range;
  const inside = (key: Key) => key.time >= start - 1e-6 && key.time <= end + 1e-6;
  return editTracks(clip, targets, (keys) => {
    const first = keys.findIndex(inside);
    if (first < 0) return null;
    let last = first;
    while (last + 1 < keys.length && inside(keys[last + 1])) last++;
    const flipped: Key[] = [];
    for (let k = last; k >= first; k--) {
      const key = keys[k];
      // The segment that now leaves this key is the one that arrived at it: that of the key before.
      const interpolation: KeyInterpolation = k > first ? keys[k - 1].interpolation : key.interpolation;
      flipped.push({
        time: Math.fround(start + end - key.time),
        value: key.value,
        interpolation,
        inHandle: key.outHandle,
        outHandle: key.inHandle,
      });
    }
    return [...keys.slice(0, first), ...flipped, ...keys.slice(last + 1)];
  });
}

const sameValue = (a: readonly number[], b: readonly number[]) => a.every((x, i) => Math.abs(x - b[i]) <= 1e-7);

/**
 * Makes the clip loop without a jump: the last key of every track takes the value of its first key
 * (bezier handles move with it; a rotation lands in the hemisphere of the key before it). Tracks of one
 * key, or already matching, stay.
 */
export function loopMatch(clip: Clip, targets?: ReadonlySet<string>): Clip {
  return editTracks(clip, targets, (keys) => {
    if (keys.length < 2) return null;
    const value = keys[0].value;
    const lastKey = keys[keys.length - 1];
    if (sameValue(value, lastKey.value)) return null;
    const moved = (h: readonly number[] | null) => h && h.map((x, i) => x + value[i] - lastKey.value[i]);
    return [
      ...keys.slice(0, -1),
      { ...lastKey, value, inHandle: moved(lastKey.inHandle), outHandle: moved(lastKey.outHandle) },
    ];
  });
}

/**
 * Sets the values of keys (addressed as in keyEdits.ts); bezier handles move with their key, so the curve
 * keeps its shape around it. Rotations are normalized and land in the hemisphere of the key before.
 */
export function setKeyValues(
  clip: Clip,
  edits: readonly { readonly ref: KeyRef; readonly value: readonly number[] }[],
): Clip {
  const byTrack = new Map<number, Map<number, readonly number[]>>();
  for (const { ref, value } of edits) {
    const track = clip.tracks[ref.track];
    const keys = track ? keyedTrack(track).keys : undefined;
    if (!keys || !(ref.key >= 0 && ref.key < keys.length))
      throw new KeyEditError('bad-key-ref', `clip "${clip.name}" has no key ${ref.key} in track ${ref.track}`);
    if (value.length !== keys[ref.key].value.length || !value.every(Number.isFinite))
      throw new KeyEditError('bad-value', `a ${track.path} key has ${keys[ref.key].value.length} finite numbers`);
    let v = value;
    if (track.path === 'rotation') {
      const length = Math.hypot(...value);
      if (!(length > 0)) throw new KeyEditError('bad-value', 'a rotation key must be a non-zero quaternion');
      v = value.map((x) => x / length);
    }
    if (!byTrack.has(ref.track)) byTrack.set(ref.track, new Map());
    byTrack.get(ref.track)!.set(ref.key, v);
  }
  return editTracks(clip, undefined, (keys, track) => {
    const picked = byTrack.get(clip.tracks.indexOf(track));
    if (!picked) return null;
    return keys.map((key, k) => {
      const value = picked.get(k);
      if (!value) return key;
      const moved = (h: readonly number[] | null) => h && h.map((x, i) => x + value[i] - key.value[i]);
      return { ...key, value, inHandle: moved(key.inHandle), outHandle: moved(key.outHandle) };
    });
  });
}

/** The value of one channel at a time (the channel's component count), or null where it has none. */
export type ChannelSampler = (target: string, path: TrackPath, time: number) => ArrayLike<number> | null;

export interface BakeOptions extends TimeRange {
  readonly fps: number;
  /** Only the tracks of these bones; every track by default. */
  readonly targets?: ReadonlySet<string>;
  /**
   * Where the values come from (e.g. a pose with constraints applied); the clip's own tracks by
   * default, which turns bezier and constant segments into a key per frame.
   */
  readonly sampler?: ChannelSampler;
  /** Channels to bake besides the clip's tracks (created where the clip has none). */
  readonly channels?: readonly { readonly target: string; readonly path: TrackPath }[];
}

/** Frames to bake at most: a 10-minute clip at 1000 fps. Beyond that the range or rate is a mistake. */
const MAX_BAKED_FRAMES = 600_000;

/**
 * A key per frame (at whole frames of `fps` inside the range) for every chosen channel, from `sampler`:
 * the keys inside the range are replaced, those outside stay. Baked keys are linear (constant in STEP
 * tracks, where a ramp would play something else).
 */
export function bakeClip(clip: Clip, options: BakeOptions): Clip {
  checkRange(options);
  checkFps(options.fps);
  const { start, end, fps, targets } = options;
  const firstFrame = Math.ceil(start * fps - 1e-6);
  const lastFrame = Math.floor(end * fps + 1e-6);
  if (lastFrame - firstFrame + 1 > MAX_BAKED_FRAMES)
    throw new KeyEditError('bad-value', `baking ${lastFrame - firstFrame + 1} frames is too many`);
  if (lastFrame < firstFrame) return clip;
  const frames = Array.from({ length: lastFrame - firstFrame + 1 }, (_, i) => Math.fround((firstFrame + i) / fps));
  const own = new Map<Track, TrackSampler>();
  const sampler: ChannelSampler =
    options.sampler ??
    ((target, path, time) => {
      const track = clip.tracks.find((t) => t.target === target && t.path === path);
      if (!track) return null;
      let s = own.get(track);
      if (!s) own.set(track, (s = new TrackSampler(track)));
      const out = new Float32Array(s.components);
      s.sample(time, out, 0);
      return out;
    });

  const baked = (target: string, path: TrackPath, interpolation: KeyInterpolation): Key[] | null => {
    const keys: Key[] = [];
    for (const time of frames) {
      const v = sampler(target, path, time);
      if (!v) return null;
      let value = Array.from(v);
      if (!value.every(Number.isFinite))
        throw new KeyEditError('bad-value', `${target}.${path} is not finite at ${time.toFixed(3)} s`);
      if (path === 'rotation') {
        const length = Math.hypot(...value);
        if (!(length > 0))
          throw new KeyEditError('bad-value', `${target}.rotation is not a rotation at ${time.toFixed(3)} s`);
        value = value.map((x) => x / length);
      }
      keys.push({ time, value, interpolation, inHandle: null, outHandle: null });
    }
    return keys;
  };
  const outside = (key: Key) =>
    key.time < frames[0] - KEY_MERGE_DISTANCE || key.time > frames[frames.length - 1] + KEY_MERGE_DISTANCE;

  const changed = new Map<number, readonly Key[]>();
  clip.tracks.forEach((track, i) => {
    if (targets && !targets.has(track.target)) return;
    const keys = baked(track.target, track.path, track.interpolation === 'STEP' ? 'constant' : 'linear');
    if (keys) changed.set(i, [...keyedTrack(track).keys.filter(outside), ...keys]);
  });
  const added = (options.channels ?? [])
    .filter(
      (c) =>
        (!targets || targets.has(c.target)) && !clip.tracks.some((t) => t.target === c.target && t.path === c.path),
    )
    .flatMap((c) => {
      const keys = baked(c.target, c.path, 'linear');
      return keys ? [{ target: c.target, path: c.path, keys }] : [];
    });
  if (changed.size === 0 && added.length === 0) return clip;
  return settled(clip, withTracks(clip, changed, added), clip.duration);
}
