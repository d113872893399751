// What the timeline's buttons and shortcuts do: playhead moves, keying, key selection edits, clips.
import {
  copyKeys,
  earliestMove,
  findTrack,
  keyedTrack,
  keyTimes,
  type Clip,
  type KeyInterpolation,
  type KeyRef,
} from '@bonework/skeleton';
import { createClipCommand, deleteClipCommand, duplicateClipCommand } from '../commands/clipCommands';
import {
  deleteKeysCommand,
  insertKeyframeCommand,
  moveKeysCommand,
  pasteKeysCommand,
  setInterpolationCommand,
  type KeyChannels,
} from '../commands/keyCommands';
import { editorStore } from '../store/store';
import { playRange, snapToFrame } from './playback';
import { sameKey, timelineStore, type KeyId } from './timelineStore';

/** The active clip and its index, or null (rest pose, or an index an undo took away). */
export function activeClip(): { index: number; clip: Clip } | null {
  const s = editorStore.getState();
  const index = s.playback.clip;
  const clip = index !== null ? s.edit.rig.clips[index] : undefined;
  return clip ? { index: index!, clip } : null;
}

export function setTime(time: number): void {
  editorStore.getState().setPlayback({ time: Math.max(0, time), playing: false });
}

/** One frame forward or back (from the nearest frame). */
export function stepFrame(direction: 1 | -1): void {
  const { fps } = timelineStore.getState();
  setTime(snapToFrame(editorStore.getState().playback.time, fps) + direction / fps);
}

export function jumpToEdge(edge: 'start' | 'end'): void {
  const range = playRange(activeClip()?.clip);
  setTime(edge === 'start' ? range.start : range.end);
}

/** To the previous or next key time of the active clip (as ↓/↑ in Blender). */
export function jumpToKey(direction: 1 | -1): void {
  const active = activeClip();
  if (!active) return;
  const now = editorStore.getState().playback.time;
  const times = keyTimes(active.clip);
  const eps = 1e-6;
  const target = direction > 0 ? times.find((t) => t > now + eps) : times.filter((t) => t < now - eps).pop();
  if (target !== undefined) setTime(target);
}

/** Keys the selected bones at the playhead; with no active clip, a new clip is made and becomes active. */
export function insertKeyframe(channels: KeyChannels): void {
  const s = editorStore.getState();
  const bones = s.selection.length ? s.selection : s.active ? [s.active] : [];
  if (bones.length === 0) return s.setStatus('Select the bones to key first');
  const active = activeClip();
  const count = s.edit.rig.clips.length;
  if (s.run(insertKeyframeCommand(active?.index ?? null, s.playback.time, bones, channels)) && !active) {
    const after = editorStore.getState();
    if (after.edit.rig.clips.length > count)
      after.setPlayback({ clip: after.edit.rig.clips.length - 1, playing: false });
  }
}

/** The selected keys of the active clip as references (keys no longer there are left out). */
export function selectedRefs(clip: Clip, selected: readonly KeyId[] = timelineStore.getState().selectedKeys): KeyRef[] {
  const refs: KeyRef[] = [];
  for (const id of selected) {
    const track = findTrack(clip, id.target, id.path);
    if (track < 0) continue;
    const key = keyedTrack(clip.tracks[track]).keys.findIndex((k) => k.time === id.time);
    if (key >= 0) refs.push({ track, key });
  }
  return refs;
}

export function deleteSelectedKeys(): void {
  const active = activeClip();
  if (!active) return;
  const refs = selectedRefs(active.clip);
  if (refs.length && editorStore.getState().run(deleteKeysCommand(active.index, refs)))
    timelineStore.getState().set({ selectedKeys: [] });
}

export function copySelectedKeys(): void {
  const active = activeClip();
  const refs = active ? selectedRefs(active.clip) : [];
  if (!active || refs.length === 0) return;
  timelineStore.getState().set({ clipboard: copyKeys(active.clip, refs) });
  editorStore.getState().setStatus(`Copied ${refs.length === 1 ? 'a key' : `${refs.length} keys`}`);
}

/** Pastes the copied keys with the earliest at the playhead, and selects them. */
export function pasteCopiedKeys(): void {
  const active = activeClip();
  const board = timelineStore.getState().clipboard;
  if (!active || !board) return;
  const time = editorStore.getState().playback.time;
  if (editorStore.getState().run(pasteKeysCommand(active.index, board, time))) {
    timelineStore.getState().set({
      selectedKeys: board.keys.map(({ target, path, offset }) => ({ target, path, time: Math.fround(time + offset) })),
    });
  }
}

/** Moves the selected keys by dt seconds (clamped so none goes before 0) and keeps them selected. */
export function moveSelectedKeys(dt: number): void {
  const active = activeClip();
  if (!active) return;
  const refs = selectedRefs(active.clip);
  if (refs.length === 0) return;
  const shift = Math.max(dt, earliestMove(active.clip, refs));
  if (shift === 0) return;
  if (editorStore.getState().run(moveKeysCommand(active.index, refs, shift))) {
    const { selectedKeys } = timelineStore.getState();
    timelineStore
      .getState()
      .set({ selectedKeys: selectedKeys.map((k) => ({ ...k, time: Math.fround(k.time + shift) })) });
  }
}

export function setSelectedInterpolation(mode: KeyInterpolation): void {
  const active = activeClip();
  const refs = active ? selectedRefs(active.clip) : [];
  if (active && refs.length) editorStore.getState().run(setInterpolationCommand(active.index, refs, mode));
}

export function selectKeys(ids: readonly KeyId[], extend: boolean): void {
  const { selectedKeys, set } = timelineStore.getState();
  if (!extend) return set({ selectedKeys: ids });
  const allIn = ids.every((id) => selectedKeys.some((k) => sameKey(k, id)));
  set({
    selectedKeys: allIn
      ? selectedKeys.filter((k) => !ids.some((id) => sameKey(k, id)))
      : [...selectedKeys, ...ids.filter((id) => !selectedKeys.some((k) => sameKey(k, id)))],
  });
}

export function newClip(): void {
  const s = editorStore.getState();
  if (s.run(createClipCommand('Clip'))) {
    s.setPlayback({ clip: editorStore.getState().edit.rig.clips.length - 1, time: 0, playing: false });
    timelineStore.getState().set({ selectedKeys: [] });
  }
}

export function duplicateActiveClip(): void {
  const active = activeClip();
  if (active && editorStore.getState().run(duplicateClipCommand(active.index)))
    editorStore.getState().setPlayback({ clip: active.index + 1 });
}

export function deleteActiveClip(): void {
  const active = activeClip();
  if (!active || !editorStore.getState().run(deleteClipCommand(active.index))) return;
  const left = editorStore.getState().edit.rig.clips.length;
  editorStore.getState().setPlayback({ clip: left ? Math.min(active.index, left - 1) : null, playing: false });
  timelineStore.getState().set({ selectedKeys: [] });
}

export function pickClip(index: number | null): void {
  editorStore.getState().setPlayback({ clip: index, time: 0, playing: false });
  timelineStore.getState().set({ selectedKeys: [], range: null });
}

/** Asks the panel to open the Insert keyframe menu (I). */
export function openInsertMenu(): void {
  timelineStore.getState().set({ insertMenu: true });
}

/** ←/→ step a frame, ↑/↓ jump to the next/previous key (as in Blender); not inside the outliner tree or a field. */
export function timelineArrow(key: string, target: EventTarget | null): boolean {
  if (
    target instanceof HTMLElement &&
    (target.closest('[role="tree"]') || target instanceof HTMLInputElement || target instanceof HTMLSelectElement)
  )
    return false;
  if (key === 'ArrowLeft' || key === 'ArrowRight') stepFrame(key === 'ArrowRight' ? 1 : -1);
  else if (key === 'ArrowUp' || key === 'ArrowDown') jumpToKey(key === 'ArrowUp' ? 1 : -1);
  else return false;
  return true;
}
