// Handle edits on a clip (the graph editor's V menu, T menu's easings, handle drags): pure functions, a
// new clip out, tracks not touched shared. The handle maths is tangents.ts'; this file finds the keys.
import type { Clip } from '../clip.types';
import { KeyEditError } from './errors';
import { byTrack, withTracks, type KeyRef } from './keyEdits';
import { keyedTrack, type Key } from './keyedTrack';
import {
  draggedSlopes,
  easeKeys,
  handlesFromSlopes,
  slopesOf,
  vectorSlopes,
  withHandleType,
  type Easing,
  type HandleType,
} from './tangents';

/**
 * Sets the handles of keys to a type (computed from their neighbours now). Handles matter on bezier sides
 * only: a key with none is left as it is, and a clip with no such key comes back as it was.
 */
export function setHandleType(clip: Clip, refs: readonly KeyRef[], type: HandleType): Clip {
  const changed = new Map<number, Key[]>();
  for (const [track, picked] of byTrack(clip, refs)) {
    const keys = keyedTrack(clip.tracks[track]).keys;
    const curved = (k: number) => keys[k].interpolation === 'bezier' || keys[k - 1]?.interpolation === 'bezier';
    if (![...picked].some(curved)) continue;
    changed.set(
      track,
      keys.map((key, k) => (picked.has(k) && curved(k) ? withHandleType(keys, k, type) : key)),
    );
  }
  return changed.size ? withTracks(clip, changed) : clip;
}

/** Eases the segments leaving the keys (see easeKeys); a last key has no segment and is left as it is. */
export function easeSegments(clip: Clip, refs: readonly KeyRef[], easing: Easing): Clip {
  const changed = new Map<number, Key[]>();
  for (const [track, picked] of byTrack(clip, refs)) {
    const keys = keyedTrack(clip.tracks[track]).keys;
    if ([...picked].some((k) => k + 1 < keys.length)) changed.set(track, easeKeys(keys, picked, easing));
  }
  return changed.size ? withTracks(clip, changed) : clip;
}

/**
 * Segment k → k + 1 as bezier with the same slopes at its ends as it had (a linear one: vector handles, a
 * constant one: flat), so that dragging one handle changes only that end.
 */
function asBezier(keys: Key[], k: number): void {
  const a = keys[k],
    b = keys[k + 1];
  if (!b || a.interpolation === 'bezier') return;
  const line = a.interpolation === 'linear';
  const flat = a.value.map(() => 0);
  const outSlope = line ? vectorSlopes(keys, k).out : flat;
  const inSlope = line ? vectorSlopes(keys, k + 1).in : flat;
  keys[k] = {
    ...a,
    interpolation: 'bezier',
    ...handlesFromSlopes(keys, k, { in: slopesOf(keys, k).in, out: outSlope }),
  };
  keys[k + 1] = { ...b, ...handlesFromSlopes(keys, k + 1, { in: inSlope, out: slopesOf(keys, k + 1).out }) };
}

/**
 * A handle drag: the `side` handle of one key takes `slope` (per second, the whole key value), and the
 * other side turns with it unless `free`. The segment on the dragged side becomes bezier.
 */
export function dragHandle(clip: Clip, ref: KeyRef, side: 'in' | 'out', slope: readonly number[], free: boolean): Clip {
  byTrack(clip, [ref]);
  const keys = [...keyedTrack(clip.tracks[ref.track]).keys];
  const k = ref.key;
  if (slope.length !== keys[k].value.length || !slope.every(Number.isFinite))
    throw new KeyEditError('bad-value', `a handle slope has ${keys[k].value.length} finite numbers`);
  const segment = side === 'in' ? k - 1 : k;
  if (segment < 0 || segment + 1 >= keys.length)
    throw new KeyEditError('bad-key-ref', `key ${k} has no ${side} handle (no key on that side)`);
  asBezier(keys, segment);
  keys[k] = { ...keys[k], ...handlesFromSlopes(keys, k, draggedSlopes(keys, k, side, slope, free)) };
  return withTracks(clip, new Map([[ref.track, keys]]));
}
