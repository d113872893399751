// Pose mode's tools as buttons (each names its shortcut): copy, paste, paste flipped, select mirror, clear
// location / rotation / scale of the selected bones, and Reset pose for every bone.
import { clipPosesBones, resetPoseCommand, type PoseChannel } from '../commands/poseCommands';
import { clearPoseChannel } from '../keyboard/clearPose';
import { copyPose, pastePose, selectMirror } from '../keyboard/poseTools';
import { editorStore, useEditor } from '../store/store';

const CLEARS: readonly { channel: PoseChannel; label: string; keys: string }[] = [
  { channel: 'translation', label: 'Clear location', keys: 'Alt+G' },
  { channel: 'rotation', label: 'Clear rotation', keys: 'Alt+R' },
  { channel: 'scale', label: 'Clear scale', keys: 'Alt+S' },
];

export function PoseTools() {
  const hasPose = useEditor((s) => Object.keys(s.edit.pose).length > 0);
  const clipPoses = useEditor((s) => clipPosesBones(s.edit, s.playback.clip));
  const hasSelection = useEditor((s) => s.selection.length > 0 || s.active !== null);
  const canPaste = useEditor((s) => s.poseClipboard !== null);
  const store = () => editorStore.getState();

  return (
    <div className="pose-tools" role="toolbar" aria-label="Pose tools">
      <div className="button-row">
        <button
          type="button"
          disabled={!hasSelection}
          title="Copy the selected bones' pose (Ctrl+C)"
          onClick={() => copyPose(store())}
        >
          Copy pose
        </button>
        <button
          type="button"
          disabled={!canPaste}
          title="Paste it onto the bones of the same names (Ctrl+V)"
          onClick={() => pastePose(store(), false)}
        >
          Paste pose
        </button>
        <button
          type="button"
          disabled={!canPaste}
          title="Paste it mirrored onto the .L/.R twins (Ctrl+Shift+V)"
          onClick={() => pastePose(store(), true)}
        >
          Paste flipped
        </button>
        <button
          type="button"
          disabled={!hasSelection}
          title="Select the .L/.R twins instead (Ctrl+Shift+M)"
          onClick={() => selectMirror(store())}
        >
          Select mirror
        </button>
      </div>
      <div className="button-row">
        {CLEARS.map(({ channel, label, keys }) => (
          <button
            key={channel}
            type="button"
            disabled={!hasSelection}
            title={`${label} of the selected bones' hand-made pose (${keys})`}
            onClick={() => clearPoseChannel(store(), channel)}
          >
            {label}
          </button>
        ))}
        <button
          type="button"
          disabled={!hasPose}
          title={
            hasPose
              ? 'Every bone back to the clip (or rest): drops the hand-made pose'
              : clipPoses
                ? 'No hand-made pose to reset; the clip poses the bones'
                : 'No hand-made pose to reset; every bone is at rest'
          }
          onClick={() => store().run(resetPoseCommand())}
        >
          Reset pose
        </button>
      </div>
    </div>
  );
}
