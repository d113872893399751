// Clip commands: create, rename, duplicate and delete clips, each one undo step. Which clip is active
// is view state (ui.playback.clip), like the selection.
import { createClip, edits, type Clip } from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';

/** `base`, or `base.001`, `base.002`… as Blender names copies: the first not taken. */
export function uniqueClipName(clips: readonly Clip[], base: string): string {
  const taken = new Set(clips.map((c) => c.name));
  if (!taken.has(base)) return base;
  const stem = base.replace(/\.\d{3}$/, '');
  for (let i = 1; ; i++) {
    const name = `${stem}.${String(i).padStart(3, '0')}`;
    if (!taken.has(name)) return name;
  }
}

function withClips(state: EditState, clips: readonly Clip[]): EditState {
  return { ...state, rig: { ...state.rig, clips } };
}

/** Appends an empty clip (named uniquely). */
export function createClipIn(state: EditState, name = 'Clip'): EditState {
  return withClips(state, [...state.rig.clips, createClip(uniqueClipName(state.rig.clips, name.trim() || 'Clip'), [])]);
}

export const createClipCommand = (name = 'Clip'): Command => ({
  label: `New clip "${name}"`,
  apply: (s) => createClipIn(s, name),
});

export const renameClipCommand = (index: number, name: string): Command => ({
  label: `Rename clip to "${name}"`,
  apply: (s) => {
    const clip = s.rig.clips[index];
    const wanted = name.trim();
    if (!clip || !wanted || wanted === clip.name) return s;
    const others = s.rig.clips.filter((_, i) => i !== index);
    const clips = s.rig.clips.slice();
    clips[index] = { ...clip, name: uniqueClipName(others, wanted) };
    return withClips(s, clips);
  },
});

/** Inserts a copy right after the clip (tracks are immutable, so the copy shares them). */
export const duplicateClipCommand = (index: number): Command => ({
  label: 'Duplicate clip',
  apply: (s) => {
    const clip = s.rig.clips[index];
    if (!clip) return s;
    const clips = s.rig.clips.slice();
    clips.splice(index + 1, 0, { ...clip, name: uniqueClipName(s.rig.clips, clip.name) });
    return withClips(s, clips);
  },
});

export const deleteClipCommand = (index: number): Command => ({
  label: 'Delete clip',
  apply: (s) => {
    if (!s.rig.clips[index]) return s;
    const rig = edits.deleteClip(s.rig, index);
    if (!s.layers) return { ...s, rig };
    // Clip layers name clips by index: the deleted clip's layers go, and the later clips' move down with them.
    const layers = s.layers
      .filter((l) => l.clip !== index)
      .map((l) => (l.clip > index ? { ...l, clip: l.clip - 1 } : l));
    return { ...s, rig, layers };
  },
});
