// The IK chains of the document (Pose and Edit mode): each chain's IK/FK switch, pin and removal; a new chain
// from the active bone (its tip) and a length; Bake IK over a frame range of the active clip.
import { useState } from 'react';
import { boneIndex } from '@bonework/skeleton';
import {
  addIkChainCommand,
  bakeIkCommand,
  removeIkChainCommand,
  setIkModeCommand,
  setIkPinCommand,
} from '../commands/ikCommands';
import { shownState } from '../store/documentSlice';
import { editorStore, useEditor } from '../store/store';
import { useTimeline } from '../timeline/timelineStore';

export function IkPanel() {
  const mode = useEditor((s) => s.mode);
  const rig = useEditor((s) => shownState(s).rig);
  const active = useEditor((s) => s.active);
  const clip = useEditor((s) => s.playback.clip);
  const fps = useTimeline((s) => s.fps);
  const [length, setLength] = useState(2);
  const [range, setRange] = useState({ from: 0, to: 24 });
  if (mode !== 'pose' && mode !== 'edit') return null;
  const chains = rig.ikChains ?? [];
  const run = editorStore.getState().run;
  const time = () => editorStore.getState().playback.time;
  const tip = active && boneIndex(rig.skeleton, active) >= 0 ? active : null;
  const clipName = clip !== null ? rig.clips[clip]?.name : undefined;
  const pinned = chains.some((c) => c.pin && c.ik);

  return (
    <section className="ik-panel" aria-label="IK chains">
      <h3>IK chains</h3>
      {chains.length === 0 && <p className="hint">No IK chains. Select a hand or foot and add one.</p>}
      {mode === 'pose' && chains.length > 0 && (
        <p className="hint">Drag a green handle (hand, foot) or a violet one (its pole); Alt+drag poses by FK.</p>
      )}
      <ul className="ik-chains">
        {chains.map((c) => (
          <li key={c.tip}>
            <span>
              {c.tip} ({c.length} {c.length === 1 ? 'bone' : 'bones'})
            </span>
            <label className="checkbox" title="Posed by IK (its handle drags it); off: by FK, a bone at a time">
              <input
                type="checkbox"
                aria-label={`IK for ${c.tip}`}
                checked={c.ik}
                onChange={(e) => run(setIkModeCommand(c.tip, e.currentTarget.checked))}
              />
              IK
            </label>
            <label className="checkbox" title="Hold the tip where it is while the body moves">
              <input
                type="checkbox"
                aria-label={`Pin ${c.tip}`}
                checked={c.pin !== null}
                onChange={(e) => run(setIkPinCommand(c.tip, e.currentTarget.checked, clip, time()))}
              />
              Pin
            </label>
            <button
              type="button"
              aria-label={`Remove IK chain ${c.tip}`}
              onClick={() => run(removeIkChainCommand(c.tip))}
            >
              Remove
            </button>
          </li>
        ))}
      </ul>
      <div className="ik-new">
        <label>
          Chain length
          <input
            type="number"
            min={1}
            step={1}
            value={length}
            aria-label="IK chain length"
            onChange={(e) => setLength(Math.max(1, Math.floor(Number(e.currentTarget.value) || 1)))}
          />
        </label>
        <button
          type="button"
          disabled={!tip}
          title={tip ? `A chain ending at "${tip}"` : 'Select the tip bone (a hand, a foot) first'}
          onClick={() => tip && run(addIkChainCommand(tip, length))}
        >
          Add IK chain
        </button>
      </div>
      {mode === 'pose' && (
        <div className="ik-bake">
          <label>
            From frame
            <input
              type="number"
              min={0}
              value={range.from}
              aria-label="Bake IK from frame"
              onChange={(e) => setRange({ ...range, from: Math.max(0, Number(e.currentTarget.value) || 0) })}
            />
          </label>
          <label>
            To frame
            <input
              type="number"
              min={0}
              value={range.to}
              aria-label="Bake IK to frame"
              onChange={(e) => setRange({ ...range, to: Math.max(0, Number(e.currentTarget.value) || 0) })}
            />
          </label>
          <button
            type="button"
            disabled={clip === null || !pinned}
            title={
              clip === null
                ? 'Bake IK keys into the active clip: make or choose one first'
                : !pinned
                  ? 'Pin a hand or foot first'
                  : `A rotation key per frame for the pinned chains, into "${clipName}"`
            }
            onClick={() => clip !== null && run(bakeIkCommand(clip, range.from / fps, range.to / fps, fps))}
          >
            Bake IK
          </button>
        </div>
      )}
    </section>
  );
}
