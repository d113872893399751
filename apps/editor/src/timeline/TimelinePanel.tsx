// The timeline: clip management, transport (play, frame and key steps, loop, range, frame rate), keying
// (Insert keyframe menu, Auto key), key interpolation, and the dope sheet with its ruler and playhead.
import { clampTimelineHeight } from '../panels/panelLayout';
import { TimelineResizer } from '../panels/TimelineResizer';
import { useEffect, useRef, useState } from 'react';
import { keyedTrack, type KeyInterpolation } from '@bonework/skeleton';
import { renameClipCommand } from '../commands/clipCommands';
import { chooseAnimationFiles, MOTION_FILE_TYPES, openClipLibrary } from '../files/animationImport';
import type { KeyChannels } from '../commands/keyCommands';
import { NumberField } from '../panels/NumberField';
import { editorStore, useEditor } from '../store/store';
import {
  deleteActiveClip,
  duplicateActiveClip,
  insertKeyframe,
  jumpToEdge,
  jumpToKey,
  newClip,
  pickClip,
  selectedRefs,
  setSelectedInterpolation,
  setTime,
  stepFrame,
} from './actions';
import { DopeSheet } from './DopeSheet';
import { GraphEditor } from './GraphEditor';
import { KeyToolsMenu } from './KeyToolsMenu';
import { LayersMenu } from './LayersMenu';
import { CrossfadeMenu } from './CrossfadeMenu';
import { playRange } from './playback';
import { timelineStore, useTimeline } from './timelineStore';
import './timeline.css';

const CHANNELS: readonly { id: KeyChannels; label: string }[] = [
  { id: 'location', label: 'Location' },
  { id: 'rotation', label: 'Rotation' },
  { id: 'scale', label: 'Scale' },
  { id: 'all', label: 'Location, rotation & scale' },
];

function InsertMenu() {
  const open = useTimeline((t) => t.insertMenu);
  const first = useRef<HTMLButtonElement>(null);
  const close = () => timelineStore.getState().set({ insertMenu: false });
  useEffect(() => {
    if (open) first.current?.focus();
  }, [open]);
  return (
    <div className="insert-key">
      <button
        type="button"
        aria-haspopup="menu"
        aria-expanded={open}
        title="Insert keyframe (I)"
        onClick={() => timelineStore.getState().set({ insertMenu: !open })}
      >
        Insert keyframe
      </button>
      {open && (
        <div
          role="menu"
          aria-label="Insert keyframe"
          className="insert-menu"
          onKeyDown={(e) => {
            if (e.key === 'Escape') {
              e.preventDefault();
              e.stopPropagation();
              close();
            }
          }}
        >
          {CHANNELS.map((c, i) => (
            <button
              key={c.id}
              ref={i === 0 ? first : undefined}
              type="button"
              role="menuitem"
              onClick={() => {
                close();
                insertKeyframe(c.id);
              }}
            >
              {c.label}
            </button>
          ))}
        </div>
      )}
    </div>
  );
}

function ClipName({ index, name }: { index: number; name: string }) {
  const [text, setText] = useState(name);
  // A rename elsewhere (undo, another field) shows at once: state adjusted while rendering, not in an effect.
  const [shown, setShown] = useState(name);
  if (shown !== name) {
    setShown(name);
    setText(name);
  }
  const commit = () =>
    text.trim() && text !== name ? editorStore.getState().run(renameClipCommand(index, text)) : setText(name);
  return (
    <input
      className="rename clip-name"
      aria-label="Clip name"
      value={text}
      onChange={(e) => setText(e.currentTarget.value)}
      onBlur={commit}
      onKeyDown={(e) => {
        // Enter commits by leaving the field (onBlur), so that Space or I after naming reach the app again.
        if (e.key === 'Enter') e.currentTarget.blur();
        if (e.key === 'Escape') setText(name);
      }}
    />
  );
}

function Interpolation({ clipIndex }: { clipIndex: number }) {
  const clip = useEditor((s) => s.edit.rig.clips[clipIndex]);
  const selected = useTimeline((t) => t.selectedKeys);
  const refs = clip ? selectedRefs(clip, selected) : [];
  const modes = new Set(refs.map((r) => keyedTrack(clip.tracks[r.track]).keys[r.key].interpolation));
  const value = modes.size === 1 ? [...modes][0] : '';
  return (
    <label className="field">
      <span>Interpolation</span>
      <select
        aria-label="Interpolation"
        title="The curve leaving each selected key (a track's last key follows the segment before it)"
        value={value}
        disabled={refs.length === 0}
        onChange={(e) => setSelectedInterpolation(e.currentTarget.value as KeyInterpolation)}
      >
        {value === '' && <option value="">{refs.length ? 'mixed' : '—'}</option>}
        <option value="constant">Constant</option>
        <option value="linear">Linear</option>
        <option value="bezier">Bezier</option>
      </select>
    </label>
  );
}

export function TimelinePanel() {
  const clips = useEditor((s) => s.edit.rig.clips);
  const playback = useEditor((s) => s.playback);
  const togglePlay = useEditor((s) => s.togglePlay);
  const { fps, loop, autoKey, range, view } = useTimeline((t) => t);
  const clip = playback.clip !== null ? clips[playback.clip] : undefined;
  const span = playRange(clip, { range });
  const frame = playback.time * fps;
  const t = timelineStore.getState();
  const keysShown = useEditor((s) => s.panelLayout.timeline);
  const timelineHeight = useEditor((s) => s.panelLayout.timelineHeight);
  const setLayout = useEditor((s) => s.setPanelLayout);

  return (
    <section
      className={`timeline panel${keysShown ? '' : ' keys-hidden'}`}
      aria-label="Timeline"
      style={keysShown ? { height: clampTimelineHeight(timelineHeight) } : undefined}
    >
      {keysShown && <TimelineResizer height={clampTimelineHeight(timelineHeight)} />}
      <div className="timeline-bar">
        <label className="field">
          <span>Clip</span>
          <select
            aria-label="Clip"
            value={clip ? playback.clip! : -1}
            onChange={(e) => pickClip(Number(e.currentTarget.value) < 0 ? null : Number(e.currentTarget.value))}
          >
            <option value={-1}>(rest pose)</option>
            {clips.map((c, i) => (
              <option key={i} value={i}>
                {c.name || `clip ${i}`}
              </option>
            ))}
          </select>
        </label>
        {clip && <ClipName index={playback.clip!} name={clip.name} />}
        <button type="button" onClick={newClip} title="A new, empty clip">
          Add clip
        </button>
        <button type="button" onClick={duplicateActiveClip} disabled={!clip} aria-label="Duplicate clip">
          Duplicate
        </button>
        <button type="button" onClick={deleteActiveClip} disabled={!clip}>
          Delete clip
        </button>
        <span className="separator" />
        <button type="button" aria-label="Jump to start" title="Jump to start" onClick={() => jumpToEdge('start')}>
          |◀
        </button>
        <button
          type="button"
          aria-label="Previous key"
          title="Previous key (↓)"
          onClick={() => jumpToKey(-1)}
          disabled={!clip}
        >
          ◆◀
        </button>
        <button type="button" aria-label="Previous frame" title="Previous frame (←)" onClick={() => stepFrame(-1)}>
          ◀
        </button>
        <button
          type="button"
          className="play"
          onClick={togglePlay}
          disabled={clips.length === 0}
          aria-label={playback.playing ? 'Pause' : 'Play'}
        >
          {playback.playing ? '❚❚' : '▶'}
        </button>
        <button type="button" aria-label="Next frame" title="Next frame (→)" onClick={() => stepFrame(1)}>
          ▶
        </button>
        <button type="button" aria-label="Next key" title="Next key (↑)" onClick={() => jumpToKey(1)} disabled={!clip}>
          ▶◆
        </button>
        <button type="button" aria-label="Jump to end" title="Jump to end" onClick={() => jumpToEdge('end')}>
          ▶|
        </button>
        <label className="check">
          <input type="checkbox" checked={loop} onChange={(e) => t.set({ loop: e.currentTarget.checked })} /> Loop
        </label>
        <span className="separator" />
        <label className="field small">
          <span>Frame</span>
          <NumberField label="Current frame" value={Math.round(frame)} step={1} onCommit={(f) => setTime(f / fps)} />
        </label>
        <label className="field small">
          <span>Start</span>
          <NumberField
            label="Start frame"
            value={Math.round(span.start * fps)}
            step={1}
            onCommit={(f) => t.set({ range: { start: Math.max(0, f / fps), end: Math.max(f / fps, span.end) } })}
          />
        </label>
        <label className="field small">
          <span>End</span>
          <NumberField
            label="End frame"
            value={Math.round(span.end * fps)}
            step={1}
            onCommit={(f) => t.set({ range: { start: Math.min(span.start, f / fps), end: Math.max(0, f / fps) } })}
          />
        </label>
        <label className="field small">
          <span>FPS</span>
          <NumberField
            label="Frames per second"
            value={fps}
            step={1}
            onCommit={(v) => v >= 1 && v <= 1000 && t.set({ fps: v })}
          />
        </label>
        <output className="time-readout" aria-label="Current time">
          {playback.time.toFixed(2)} s · frame {Math.round(frame)}
        </output>
        <button
          type="button"
          className="keys-toggle"
          aria-expanded={keysShown}
          aria-label={keysShown ? 'Hide keys' : 'Show keys'}
          title={
            keysShown ? 'Hide the keys (the viewport takes the room)' : 'Show the keys: dope sheet or graph editor'
          }
          onClick={() => setLayout({ timeline: !keysShown })}
        >
          <span aria-hidden="true">{keysShown ? '▾' : '▸'}</span>
        </button>
      </div>
      {keysShown && (
        <>
          <div className="timeline-bar">
            <InsertMenu />
            <label className="check">
              <input type="checkbox" checked={autoKey} onChange={(e) => t.set({ autoKey: e.currentTarget.checked })} />{' '}
              Auto key
            </label>
            {clip && <Interpolation clipIndex={playback.clip!} />}
            <KeyToolsMenu />
            <LayersMenu />
            <CrossfadeMenu />
            <button
              type="button"
              title="Starter clips (walk, run, idle, jump, wave…), previewed and retargeted onto this skeleton"
              onClick={() => void openClipLibrary()}
            >
              Library…
            </button>
            <label
              className="button file-button"
              title="Clips of a .glb, .gltf, .bvh or .fbx, retargeted onto this skeleton"
            >
              Import animations…
              <input
                type="file"
                multiple
                accept={MOTION_FILE_TYPES}
                aria-label="Import animations"
                onChange={(e) => {
                  const files = [...(e.currentTarget.files ?? [])];
                  e.currentTarget.value = ''; // the same file can be chosen again
                  void chooseAnimationFiles(files);
                }}
              />
            </label>
            <span className="separator" />
            <button type="button" aria-pressed={view === 'dopesheet'} onClick={() => t.set({ view: 'dopesheet' })}>
              Dope sheet
            </button>
            <button
              type="button"
              aria-pressed={view === 'graph'}
              title="The selected bones' curves"
              onClick={() => t.set({ view: 'graph' })}
            >
              Graph editor
            </button>
            <span className="hint">
              I insert key · ←/→ frame · ↓/↑ key · X delete · Ctrl+C/V copy/paste keys (dope sheet focused)
            </span>
          </div>
          {view === 'graph' ? <GraphEditor /> : <DopeSheet />}
        </>
      )}
    </section>
  );
}
