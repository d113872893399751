// Pose mode's Copy pose (Ctrl+C), Paste pose (Ctrl+V), Paste flipped (Ctrl+Shift+V) and Select mirror
// (Ctrl+Shift+M), for the shortcuts and the Pose tools buttons alike. Each says in the status bar what it did,
// or why it did nothing.
import { copyPoseOf, mirrorSelection, pasteReach, pastePoseCommand, pastePoseIn } from '../commands/poseClipboard';
import type { EditorStore } from '../store/store';

const named = (bones: readonly string[]) => (bones.length === 1 ? `"${bones[0]}"` : `${bones.length} bones`);

function selectedBones(s: EditorStore): readonly string[] {
  return s.selection.length ? s.selection : s.active ? [s.active] : [];
}

/** Copies the shown pose of the selected bones (relative to their rest) to the pose clipboard. */
export function copyPose(s: EditorStore): void {
  if (s.mode !== 'pose') return s.setStatus('Copy pose works in Pose mode: choose the Pose tab');
  const bones = selectedBones(s);
  if (bones.length === 0)
    return s.setStatus('Select the bones to copy first (click them in the outliner or the viewport)');
  s.setPoseClipboard(copyPoseOf(s.edit, bones, s.playback.clip, s.playback.time));
  s.setStatus(`Copied the pose of ${named(bones)}`);
}

/** Pastes the pose clipboard onto the bones of the same names, or flipped onto their .L/.R twins: one undo step. */
export function pastePose(s: EditorStore, flipped: boolean): void {
  const what = flipped ? 'Paste flipped' : 'Paste pose';
  if (s.mode !== 'pose') return s.setStatus(`${what} works in Pose mode: choose the Pose tab`);
  const clipboard = s.poseClipboard;
  if (!clipboard) return s.setStatus('Nothing to paste: copy a pose first (Ctrl+C)');
  const reach = pasteReach(s.edit.rig.skeleton, clipboard, flipped);
  if (reach.length === 0) return s.setStatus(`${what}: no bone of this rig has the copied bones' names`);
  const { clip, time } = s.playback;
  if (pastePoseIn(s.edit, clipboard, flipped, clip, time) === s.edit)
    return s.setStatus(
      `${what} changes nothing: ${named(reach)} already ${reach.length === 1 ? 'has' : 'have'} that pose`,
    );
  s.run(pastePoseCommand(clipboard, flipped, clip, time, reach));
}

/** Selects the .L/.R twins of the selected bones instead of them (Blender's Select Mirror). */
export function selectMirror(s: EditorStore): void {
  const bones = selectedBones(s);
  if (bones.length === 0) return s.setStatus('Select a bone first (click it in the outliner or the viewport)');
  const { selection, active } = mirrorSelection(s.edit.rig.skeleton, bones, s.active);
  s.select(selection, active);
  s.setStatus(`Selected ${named(selection)}`);
}
