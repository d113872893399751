// Timeline view state: frame rate, play range, loop, auto key, expanded rows, selected keys, the key
// clipboard. Like ui state it is never in the history; it lives in its own small store so that the
// timeline does not widen the editor's shared slices.
import { createStore, useStore } from 'zustand';
import type { KeyClipboard, TrackPath } from '@bonework/skeleton';
import type { Crossfade } from './crossfade';

/** A key named by what it is rather than by indices, so that a selection survives edits that renumber keys. */
export interface KeyId {
  readonly target: string;
  readonly path: TrackPath;
  readonly time: number;
}

export interface TimelineState {
  readonly fps: number;
  /** Play range in seconds; null = from 0 to the end of the clip. */
  readonly range: { readonly start: number; readonly end: number } | null;
  readonly loop: boolean;
  readonly autoKey: boolean;
  /** Bones whose rows show translation, rotation and scale separately. */
  readonly expanded: readonly string[];
  readonly selectedKeys: readonly KeyId[];
  readonly clipboard: KeyClipboard | null;
  /** The Insert keyframe menu is open. */
  readonly insertMenu: boolean;
  /** The dope sheet, or the graph editor (the selected bones' curves) in its place. */
  readonly view: 'dopesheet' | 'graph';
  /** The graph editor draws each curve scaled to −1..1 (Blender's Normalize); the keys keep their values. */
  readonly graphNormalized: boolean;
  /** A crossfade previewed from one clip into the playing one (crossfade.ts); null when none runs. */
  readonly crossfade: Crossfade | null;
  set(patch: Partial<Omit<TimelineState, 'set'>>): void;
}

export const timelineStore = createStore<TimelineState>()((set) => ({
  fps: 24,
  range: null,
  loop: true,
  autoKey: false,
  expanded: [],
  selectedKeys: [],
  clipboard: null,
  insertMenu: false,
  view: 'dopesheet',
  graphNormalized: false,
  crossfade: null,
  set: (patch) => set(patch),
}));

export function useTimeline<T>(selector: (s: TimelineState) => T): T {
  return useStore(timelineStore, selector);
}

export const sameKey = (a: KeyId, b: KeyId) => a.target === b.target && a.path === b.path && a.time === b.time;
