// Alt+G / Alt+R / Alt+S in Pose mode: clear the location, rotation or scale of the selected bones' hand-made pose.
// When nothing hand-made is there to clear, the status bar says why (the clip sets it, or it is at rest).
import {
  CHANNEL_NAME,
  clearPoseChannelCommand,
  handPosedIn,
  nothingToClearMessage,
  type PoseChannel,
} from '../commands/poseCommands';
import type { EditorStore } from '../store/store';

/** Clears `channel` of the selected bones' hand-made pose as one undo step, or says why it changes nothing. */
export function clearPoseChannel(s: EditorStore, channel: PoseChannel): void {
  const name = CHANNEL_NAME[channel];
  if (s.mode !== 'pose') return s.setStatus(`Clear ${name} works in Pose mode: choose the Pose tab`);
  const bones = s.selection.length ? s.selection : s.active ? [s.active] : [];
  if (bones.length === 0) return s.setStatus('Select a bone first (click it in the outliner or the viewport)');
  const { clip, time } = s.playback;
  if (handPosedIn(s.edit, bones, channel, clip, time).length === 0)
    return s.setStatus(nothingToClearMessage(s.edit, bones, channel, clip));
  s.run(clearPoseChannelCommand(bones, channel, clip, time));
}
