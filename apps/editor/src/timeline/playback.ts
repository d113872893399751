// Playback time: the play range, looping or stopping at its end, and frame steps.
import type { Clip, RigDocument } from '@bonework/skeleton';
import { timelineStore, type TimelineState } from './timelineStore';

/** Seconds shown when a clip has no length yet (a new clip). */
export const EMPTY_CLIP_SPAN = 2;

/** The play range: the one set, else 0 to the clip's end (EMPTY_CLIP_SPAN for an empty clip). */
export function playRange(
  clip: Clip | undefined,
  t: Pick<TimelineState, 'range'> = timelineStore.getState(),
): { start: number; end: number } {
  if (t.range) return t.range;
  const end = clip && clip.duration > 0 ? clip.duration : EMPTY_CLIP_SPAN;
  return { start: 0, end };
}

/** The next playback time after `dt` seconds: wraps to the start with loop on, else stops at the end. */
export function advancePlayback(
  clip: Clip | undefined,
  time: number,
  dt: number,
  t: Pick<TimelineState, 'range' | 'loop'> = timelineStore.getState(),
): { time: number; playing: boolean } {
  const { start, end } = playRange(clip, t);
  const span = end - start;
  if (!(span > 0)) return { time: start, playing: false };
  let next = time + dt;
  if (next < start) next = start;
  if (next <= end) return { time: next, playing: true };
  if (!t.loop) return { time: end, playing: false };
  return { time: start + ((next - start) % span), playing: true };
}

/** Time snapped to the nearest frame. */
export const snapToFrame = (time: number, fps: number) => Math.round(time * fps) / fps;

/** True when two documents differ in their clips alone (a key edit): the viewport keeps its GPU copy then. */
export function onlyClipsChanged(a: RigDocument | null, b: RigDocument): boolean {
  if (!a || a === b) return false;
  return (Object.keys(b) as (keyof RigDocument)[]).every((field) => field === 'clips' || a[field] === b[field]);
}
