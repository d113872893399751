// Key edits on a clip: pure functions, plain data in, a new clip out (the tracks not touched are shared).
// Keys are addressed by (track index in clip.tracks, key index in the track's keyed form); see keyedTrack.ts.
import type { Clip, Track, TrackPath } from '../clip.types';
import { lastKeyTime } from '../clip';
import { KeyEditError } from './errors';
import { keyedTrack, toGltfTrack, type Key, type KeyInterpolation, type KeyedTrack } from './keyedTrack';

export interface KeyRef {
  readonly track: number;
  readonly key: number;
}

/**
 * Keys closer than this (seconds) are one key: inserting or moving onto it replaces it. Far below a frame at
 * any frame rate, and far above the float32 step a hold key needs (see keyedTrack.ts).
 */
export const KEY_MERGE_DISTANCE = 1e-4;

export interface NewKey {
  readonly target: string;
  readonly path: TrackPath;
  readonly time: number;
  readonly value: readonly number[];
  /** Default: that of the key before (else after) it in the track, else linear. */
  readonly interpolation?: KeyInterpolation;
}

const WIDTH: Partial<Record<TrackPath, number>> = { translation: 3, rotation: 4, scale: 3 };

function checkTime(time: number): number {
  if (!Number.isFinite(time)) throw new KeyEditError('bad-value', `key time ${time} is not a number`);
  if (time < 0) throw new KeyEditError('negative-time', `a key cannot go before 0 s (${time.toFixed(3)} s)`);
  return Math.fround(time);
}

function normalizedQuat(q: readonly number[]): number[] {
  const length = Math.hypot(...q);
  if (!(length > 0)) throw new KeyEditError('bad-value', 'a rotation key must be a non-zero quaternion');
  return q.map((x) => x / length);
}

/** Each rotation key in the hemisphere of the one before (so that cubic and linear paths take the short way). */
function alignHemispheres(keys: Key[]): Key[] {
  for (let k = 1; k < keys.length; k++) {
    const a = keys[k - 1].value,
      b = keys[k].value;
    if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] >= 0) continue;
    const neg = (v: readonly number[] | null) => (v ? v.map((x) => -x) : null);
    const key = keys[k];
    keys[k] = { ...key, value: neg(key.value)!, inHandle: neg(key.inHandle), outHandle: neg(key.outHandle) };
  }
  return keys;
}

/** Keys sorted by time (callers have merged keys that collide), rotations hemisphere-aligned. */
function tidy(path: TrackPath, keys: Key[]): Key[] {
  const sorted = keys.slice().sort((a, b) => a.time - b.time);
  return path === 'rotation' ? alignHemispheres(sorted) : sorted;
}

/** Rebuilds the clip with some tracks replaced (null: removed, as a glTF track needs a key); duration = last key. */
export function withTracks(
  clip: Clip,
  changed: ReadonlyMap<number, readonly Key[] | null>,
  added: readonly KeyedTrack[] = [],
): Clip {
  const tracks: Track[] = [];
  clip.tracks.forEach((track, i) => {
    if (!changed.has(i)) return tracks.push(track);
    const keys = changed.get(i);
    if (keys && keys.length)
      tracks.push(toGltfTrack({ target: track.target, path: track.path, keys: tidy(track.path, [...keys]) }));
  });
  for (const keyed of added)
    if (keyed.keys.length) tracks.push(toGltfTrack({ ...keyed, keys: tidy(keyed.path, [...keyed.keys]) }));
  return { name: clip.name, duration: lastKeyTime(tracks), tracks };
}

/** Index of the clip's track for (target, path), or -1. */
export function findTrack(clip: Clip, target: string, path: TrackPath): number {
  return clip.tracks.findIndex((t) => t.target === target && t.path === path);
}

/** Puts a key into a key list: replacing one within KEY_MERGE_DISTANCE (keeping its time, and its interpolation unless given). */
function placeKey(keys: Key[], key: Omit<Key, 'interpolation'> & { interpolation?: KeyInterpolation }): Key[] {
  const same = keys.findIndex((k) => Math.abs(k.time - key.time) < KEY_MERGE_DISTANCE);
  const before = keys.filter((k) => k.time < key.time).pop();
  const after = keys.find((k) => k.time > key.time);
  const interpolation = key.interpolation ?? (same >= 0 ? keys[same] : (before ?? after))?.interpolation ?? 'linear';
  const placed: Key = { ...key, time: same >= 0 ? keys[same].time : key.time, interpolation };
  const rest = same >= 0 ? keys.filter((_, i) => i !== same) : keys;
  return [...rest, placed];
}

function checkValue(path: TrackPath, value: readonly number[], width: number | undefined): readonly number[] {
  if (width !== undefined && value.length !== width) {
    throw new KeyEditError('bad-value', `a ${path} key has ${width} numbers, not ${value.length}`);
  }
  if (value.length === 0 || !value.every(Number.isFinite))
    throw new KeyEditError('bad-value', `${path} key value is not finite`);
  return path === 'rotation' ? normalizedQuat(value) : value;
}

/** Inserts keys (creating tracks where missing); a key at the time of an existing one replaces its value. */
export function insertKeys(clip: Clip, keys: readonly NewKey[]): Clip {
  const changed = new Map<number, Key[]>();
  const added = new Map<string, { target: string; path: TrackPath; keys: Key[] }>();
  for (const key of keys) {
    const time = checkTime(key.time);
    const i = findTrack(clip, key.target, key.path);
    const existing = i >= 0 ? (changed.get(i) ?? [...keyedTrack(clip.tracks[i]).keys]) : null;
    const width = existing?.[0]?.value.length ?? WIDTH[key.path];
    const value = checkValue(key.path, key.value, width);
    const entry = { time, value, inHandle: null, outHandle: null, interpolation: key.interpolation };
    if (i >= 0) changed.set(i, placeKey(existing!, entry));
    else {
      const id = `${key.target}\u0000${key.path}`;
      const track = added.get(id) ?? { target: key.target, path: key.path, keys: [] };
      track.keys = placeKey(track.keys, entry);
      added.set(id, track);
    }
  }
  return withTracks(clip, changed, [...added.values()]);
}

export function insertKey(clip: Clip, key: NewKey): Clip {
  return insertKeys(clip, [key]);
}

function keysOf(clip: Clip, ref: KeyRef): readonly Key[] {
  const track = clip.tracks[ref.track];
  const keys = track ? keyedTrack(track).keys : undefined;
  if (!keys || !(ref.key >= 0 && ref.key < keys.length)) {
    throw new KeyEditError('bad-key-ref', `clip "${clip.name}" has no key ${ref.key} in track ${ref.track}`);
  }
  return keys;
}

/** The refs grouped by track: track → key indices. */
export function byTrack(clip: Clip, refs: readonly KeyRef[]): Map<number, Set<number>> {
  const groups = new Map<number, Set<number>>();
  for (const ref of refs) {
    keysOf(clip, ref);
    let set = groups.get(ref.track);
    if (!set) groups.set(ref.track, (set = new Set()));
    set.add(ref.key);
  }
  return groups;
}

/** Removes keys; a track left without keys is removed (glTF tracks need one). */
export function deleteKeys(clip: Clip, refs: readonly KeyRef[]): Clip {
  const changed = new Map<number, Key[] | null>();
  for (const [track, picked] of byTrack(clip, refs)) {
    changed.set(
      track,
      keyedTrack(clip.tracks[track]).keys.filter((_, k) => !picked.has(k)),
    );
  }
  return withTracks(clip, changed);
}

/**
 * Moves keys by `dt` seconds. Keys may pass over others (the track is re-sorted); a moved key that lands
 * within KEY_MERGE_DISTANCE of a key that did not move replaces it. Bezier handles move with their key
 * (they keep their values, so their slopes follow the new intervals). Throws `negative-time` when a key
 * would go before 0 s (the editor clamps dt first, see earliestMove).
 */
export function moveKeys(clip: Clip, refs: readonly KeyRef[], dt: number): Clip {
  if (dt === 0 || refs.length === 0) return clip;
  const changed = new Map<number, Key[]>();
  for (const [track, picked] of byTrack(clip, refs)) {
    const keys = keyedTrack(clip.tracks[track]).keys;
    const moved = keys.filter((_, k) => picked.has(k)).map((key) => ({ ...key, time: checkTime(key.time + dt) }));
    const stay = keys.filter(
      (key, k) => !picked.has(k) && !moved.some((m) => Math.abs(m.time - key.time) < KEY_MERGE_DISTANCE),
    );
    changed.set(track, [...stay, ...moved]);
  }
  return withTracks(clip, changed);
}

/** The most negative dt moveKeys accepts for these keys (minus the earliest key's time). */
export function earliestMove(clip: Clip, refs: readonly KeyRef[]): number {
  let earliest = Infinity;
  for (const ref of refs) earliest = Math.min(earliest, keysOf(clip, ref)[ref.key].time);
  return Number.isFinite(earliest) ? -earliest : 0;
}

/** Sets the interpolation of keys (the segment leaving each key). */
export function setKeyInterpolation(clip: Clip, refs: readonly KeyRef[], interpolation: KeyInterpolation): Clip {
  const changed = new Map<number, Key[]>();
  for (const [track, picked] of byTrack(clip, refs)) {
    changed.set(
      track,
      keyedTrack(clip.tracks[track]).keys.map((key, k) => (picked.has(k) ? { ...key, interpolation } : key)),
    );
  }
  return withTracks(clip, changed);
}

/** Sets the bezier handles of one key (null: automatic). */
export function setKeyHandles(
  clip: Clip,
  ref: KeyRef,
  inHandle: readonly number[] | null,
  outHandle: readonly number[] | null,
): Clip {
  const keys = keysOf(clip, ref);
  const width = keys[ref.key].value.length;
  for (const h of [inHandle, outHandle]) {
    if (h && (h.length !== width || !h.every(Number.isFinite)))
      throw new KeyEditError('bad-value', `a handle has ${width} finite numbers`);
  }
  const next = keys.map((key, k) => (k === ref.key ? { ...key, inHandle, outHandle } : key));
  return withTracks(clip, new Map([[ref.track, next]]));
}

/** Copied keys, with times relative to the earliest of them: pasteKeys puts that one at the playhead. */
export interface KeyClipboard {
  readonly keys: readonly {
    readonly target: string;
    readonly path: TrackPath;
    readonly offset: number;
    readonly key: Key;
  }[];
}

export function copyKeys(clip: Clip, refs: readonly KeyRef[]): KeyClipboard {
  const picked = refs.map((ref) => ({ track: clip.tracks[ref.track], key: keysOf(clip, ref)[ref.key] }));
  const start = Math.min(...picked.map((p) => p.key.time));
  return {
    keys: picked.map(({ track, key }) => ({ target: track.target, path: track.path, offset: key.time - start, key })),
  };
}

/**
 * Pastes copied keys with the earliest at `time` (creating tracks as needed; a pasted key replaces one at
 * the same time). Values, interpolation and handles come along.
 */
export function pasteKeys(clip: Clip, clipboard: KeyClipboard, time: number): Clip {
  let next = insertKeys(
    clip,
    clipboard.keys.map(({ target, path, offset, key }) => ({
      target,
      path,
      time: time + offset,
      value: key.value,
      interpolation: key.interpolation,
    })),
  );
  // Handles are values beside the key: put them back on the pasted keys.
  const changed = new Map<number, Key[]>();
  for (const { target, path, offset, key } of clipboard.keys) {
    if (!key.inHandle && !key.outHandle) continue;
    const track = findTrack(next, target, path);
    const keys = changed.get(track) ?? [...keyedTrack(next.tracks[track]).keys];
    const at = Math.fround(time + offset);
    const k = keys.findIndex((x) => x.time === at);
    if (k >= 0) keys[k] = { ...keys[k], inHandle: key.inHandle, outHandle: key.outHandle };
    changed.set(track, keys);
  }
  if (changed.size) next = withTracks(next, changed);
  return next;
}

/** Times of every key of the clip (or of the given bones), sorted, without repeats: for jumping between keys. */
export function keyTimes(clip: Clip, targets?: ReadonlySet<string>): number[] {
  const times = new Set<number>();
  for (const track of clip.tracks) {
    if (targets && !targets.has(track.target)) continue;
    for (const key of keyedTrack(track).keys) times.add(key.time);
  }
  return [...times].sort((a, b) => a - b);
}
