// The auto-key hook of the document slice: every committed pose change also keys the changed bones at
// the playhead (when the Auto key toggle is on), in the same undo step.
import { autoKeyIn } from '../commands/keyCommands';
import type { EditState } from '../model/editState';
import type { Playback } from '../store/uiSlice';
import { timelineStore } from './timelineStore';

/** The state to record for an edit, and the playback to show when keying created the active clip. */
export function withAutoKey(
  before: EditState,
  after: EditState,
  playback: Playback,
): { edit: EditState; playback?: Playback } {
  if (!timelineStore.getState().autoKey || after === before) return { edit: after };
  const edit = autoKeyIn(before, after, playback.clip, playback.time);
  const created =
    edit.rig.clips.length > after.rig.clips.length && (playback.clip === null || !after.rig.clips[playback.clip]);
  return created ? { edit, playback: { ...playback, clip: edit.rig.clips.length - 1, playing: false } } : { edit };
}
