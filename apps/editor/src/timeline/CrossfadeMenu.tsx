// The timeline's Crossfade control: from the clip playing to another over a duration, previewed live in the
// viewport (timeline/crossfade.ts, by the core's Player). Only the preview changes: the playhead moves to the
// other clip and plays; the document is left as it is.
import { useState } from 'react';
import type { StoreApi } from 'zustand';
import { editorStore, useEditor, type EditorStore } from '../store/store';
import { timelineStore } from './timelineStore';

/** Starts a fade from the playing clip (where its playhead is) into `to`, from its start. */
export function startCrossfade(to: number, duration: number, store: StoreApi<EditorStore> = editorStore): boolean {
  const s = store.getState();
  const from = s.playback.clip;
  if (from === null || !s.edit.rig.clips[from]) {
    s.showError('Crossfade: choose the clip to fade from first');
    return false;
  }
  if (!s.edit.rig.clips[to] || to === from) {
    s.showError('Crossfade: choose another clip to fade to');
    return false;
  }
  if (!(duration > 0 && duration <= 60)) {
    s.showError(`Crossfade: a duration is more than 0 and at most 60 seconds, not ${duration}`);
    return false;
  }
  timelineStore.getState().set({ crossfade: { from, fromTime: s.playback.time, to, toTime: 0, duration } });
  s.setPlayback({ clip: to, time: 0, playing: true });
  return true;
}

export function CrossfadeMenu() {
  const clips = useEditor((s) => s.edit.rig.clips);
  const current = useEditor((s) => s.playback.clip);
  const [open, setOpen] = useState(false);
  const [to, setTo] = useState<number | null>(null);
  const [duration, setDuration] = useState('0.5');
  const others = clips.map((c, i) => ({ name: c.name || `clip ${i}`, i })).filter(({ i }) => i !== current);
  const target = to !== null && to !== current && clips[to] ? to : (others[0]?.i ?? null);
  return (
    <div className="insert-key">
      <button
        type="button"
        aria-expanded={open}
        aria-controls="crossfade"
        title="Fade from the playing clip into another, previewed in the viewport (the document is unchanged)"
        onClick={() => setOpen(!open)}
      >
        Crossfade
      </button>
      {open && (
        <div id="crossfade" role="group" aria-label="Crossfade" className="insert-menu clip-layers">
          {others.length === 0 ? (
            <p className="hint">Add a second clip to crossfade into.</p>
          ) : (
            <form
              className="clip-layer"
              noValidate // a bad duration gets the editor's own message (the banner), not the browser's bubble
              onSubmit={(e) => {
                e.preventDefault();
                if (target !== null) startCrossfade(target, Number(duration));
              }}
            >
              <select
                aria-label="Crossfade to"
                value={target ?? ''}
                onChange={(e) => setTo(Number(e.currentTarget.value))}
              >
                {others.map(({ name, i }) => (
                  <option key={i} value={i}>
                    {name}
                  </option>
                ))}
              </select>
              <label className="field small">
                <span>Over (s)</span>
                <input
                  type="number"
                  aria-label="Crossfade duration"
                  min={0.05}
                  max={60}
                  step={0.05}
                  value={duration}
                  onChange={(e) => setDuration(e.currentTarget.value)}
                />
              </label>
              <button type="submit" disabled={current === null}>
                Start crossfade
              </button>
            </form>
          )}
        </div>
      )}
    </div>
  );
}
