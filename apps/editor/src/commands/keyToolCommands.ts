// Key tools on the active clip (simplify, clean, snap, scale, reverse, loop-match, bake), each one undo
// step; a tool that changes nothing records none. The tools are packages/skeleton's (authoring/keyTools.ts).
// `targets` limits a tool to some bones' tracks; without it the whole clip.
import {
  bakeClip,
  cleanClip,
  loopMatch,
  reverseKeys,
  scaleKeys,
  simplifyClip,
  moveKeys,
  setKeyValues,
  snapKeysToFrames,
  type KeyRef,
  type SimplifyResult,
  type SimplifyTolerance,
  type TimeRange,
} from '@bonework/skeleton';
import type { Command } from './command';
import { onClip } from './keyCommands';

type Targets = ReadonlySet<string> | undefined;

/** "the clip", or the bones the tool is limited to. */
function scope(targets: Targets): string {
  if (!targets) return 'clip';
  return targets.size === 1 ? `"${[...targets][0]}"` : `${targets.size} bones`;
}

const seconds = (t: number) => `${t.toFixed(2)} s`;

/** Simplify within the tolerance; `report` receives how many keys remain and the largest error. */
export const simplifyKeysCommand = (
  clip: number,
  tolerance: SimplifyTolerance,
  targets?: Targets,
  report?: (result: SimplifyResult) => void,
): Command =>
  onClip(clip, `Simplify keys of ${scope(targets)} (${tolerance.rotation ?? 0.5}°)`, (c) => {
    const result = simplifyClip(c, { tolerance, targets });
    report?.(result);
    return result.clip;
  });

export const cleanKeysCommand = (clip: number, targets?: Targets): Command =>
  onClip(clip, `Clean keys of ${scope(targets)}`, (c) => cleanClip(c, targets));

export const snapKeysCommand = (clip: number, fps: number, targets?: Targets): Command =>
  onClip(clip, `Snap keys of ${scope(targets)} to frames (${fps} fps)`, (c) => snapKeysToFrames(c, fps, targets));

export const scaleKeysCommand = (clip: number, factor: number, pivot: number, targets?: Targets): Command =>
  onClip(clip, `Scale keys of ${scope(targets)} by ${factor} around ${seconds(pivot)}`, (c) =>
    scaleKeys(c, factor, pivot, targets),
  );

export const reverseKeysCommand = (clip: number, range: TimeRange, targets?: Targets): Command =>
  onClip(clip, `Reverse keys of ${scope(targets)} from ${seconds(range.start)} to ${seconds(range.end)}`, (c) =>
    reverseKeys(c, range, targets),
  );

export const loopMatchCommand = (clip: number, targets?: Targets): Command =>
  onClip(clip, `Loop-match keys of ${scope(targets)}`, (c) => loopMatch(c, targets));

export const bakeRangeCommand = (clip: number, range: TimeRange, fps: number, targets?: Targets): Command =>
  onClip(clip, `Bake ${scope(targets)} from ${seconds(range.start)} to ${seconds(range.end)} at ${fps} fps`, (c) =>
    bakeClip(c, { ...range, fps, targets }),
  );

/** The graph editor's drag: a key's new value and a move in time, as one undo step. */
export const editKeyCommand = (clip: number, ref: KeyRef, value: readonly number[] | null, dt: number): Command =>
  onClip(clip, `Edit key${dt ? ` (${dt >= 0 ? '+' : ''}${dt.toFixed(2)} s)` : ''}`, (c) => {
    const valued = value ? setKeyValues(c, [{ ref, value }]) : c;
    return dt ? moveKeys(valued, [ref], dt) : valued;
  });
