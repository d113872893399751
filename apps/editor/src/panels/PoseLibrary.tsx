// The pose library (Pose mode): save the shown pose of the selected bones (or of every bone) under a name;
// apply a saved pose to the selection (or to every bone it has), optionally flipped onto the .L/.R twins and
// blended from the pose shown; delete one. Each is one undo step; a refusal shows in the error banner.
// Saving takes a thumbnail from the viewport (the pose as it is drawn), shown in the list beside the name.
import { useState } from 'react';
import type { LibraryPose } from '@bonework/skeleton';
import { applyPoseCommand, deletePoseCommand, savePoseCommand } from '../commands/poseLibraryCommands';
import { shownState } from '../store/documentSlice';
import { editorStore, useEditor } from '../store/store';
import { viewportBridge } from '../viewport/viewportBridge';
import { THUMBNAIL_SIZE } from '../viewport/thumbnail';

/** One empty list, so that the selector's answer stays the same object without a library. */
const NONE: readonly LibraryPose[] = [];

export function PoseLibrary() {
  const mode = useEditor((s) => s.mode);
  const library = useEditor((s) => shownState(s).rig.poseLibrary ?? NONE);
  const [name, setName] = useState('');
  const [blend, setBlend] = useState(100);
  const [flipped, setFlipped] = useState(false);
  if (mode !== 'pose') return null;
  const store = () => editorStore.getState();
  const selected = () => {
    const s = store();
    return s.selection.length ? s.selection : s.active ? [s.active] : [];
  };

  const save = () => {
    const s = store();
    const bones = selected().length ? selected() : s.edit.rig.skeleton.bones.map((b) => b.name);
    const thumbnail = viewportBridge.thumbnail();
    if (s.run(savePoseCommand(name, bones, s.playback.clip, s.playback.time, thumbnail))) setName('');
  };
  const apply = (pose: string) => {
    const s = store();
    const bones = selected();
    s.run(
      applyPoseCommand(pose, s.playback.clip, s.playback.time, {
        bones: bones.length ? new Set(bones) : undefined,
        flipped,
        factor: blend / 100,
      }),
    );
  };

  return (
    <section className="pose-library" aria-label="Pose library">
      <h3>Pose library</h3>
      <form
        className="button-row"
        onSubmit={(e) => {
          e.preventDefault();
          save();
        }}
      >
        <input
          type="text"
          aria-label="Pose name"
          placeholder="Pose name"
          value={name}
          onChange={(e) => setName(e.currentTarget.value)}
        />
        <button
          type="submit"
          disabled={!name.trim()}
          title="Save the selected bones' pose (all bones when none is selected)"
        >
          Save pose
        </button>
      </form>
      {library.length === 0 ? (
        <p className="hint">No saved poses yet.</p>
      ) : (
        <>
          <label className="field small">
            <span>Blend {blend} %</span>
            <input
              type="range"
              aria-label="Blend"
              min={0}
              max={100}
              value={blend}
              onChange={(e) => setBlend(Number(e.currentTarget.value))}
            />
          </label>
          <label>
            <input type="checkbox" checked={flipped} onChange={(e) => setFlipped(e.currentTarget.checked)} /> Flipped
            (onto the .L/.R twins)
          </label>
          <ul className="pose-library-list">
            {library.map((pose) => (
              <li key={pose.name}>
                {pose.thumbnail ? (
                  <img
                    className="pose-thumbnail"
                    src={pose.thumbnail}
                    alt={`Thumbnail of pose ${pose.name}`}
                    width={THUMBNAIL_SIZE / 2}
                    height={THUMBNAIL_SIZE / 2}
                  />
                ) : (
                  <span className="pose-thumbnail" aria-hidden="true" />
                )}
                <span>{pose.name}</span>
                <button
                  type="button"
                  aria-label={`Apply pose ${pose.name}`}
                  title="Onto the selected bones (every bone of the pose when none is selected)"
                  onClick={() => apply(pose.name)}
                >
                  Apply
                </button>
                <button
                  type="button"
                  aria-label={`Delete pose ${pose.name}`}
                  onClick={() => store().run(deletePoseCommand(pose.name))}
                >
                  Delete
                </button>
              </li>
            ))}
          </ul>
        </>
      )}
    </section>
  );
}
