// The timeline's clip layers: other clips played over the active one at once (override or additive, a weight,
// optionally on the selected bones only), previewed live in the viewport; "Bake layers" makes them one new clip,
// which is what export writes (glTF has no layers). The list is view state; only the bake is an edit (one undo step).
import { useState } from 'react';
import type { LayerMode, RuntimeLayer } from '@bonework/skeleton';
import { editorStore, useEditor } from '../store/store';
import { bakeLayersCommand } from './layers';
import { timelineStore, useTimeline } from './timelineStore';

const MODES: readonly [LayerMode, string][] = [
  ['additive', 'Additive'],
  ['override', 'Override'],
];

function setLayer(index: number, patch: Partial<RuntimeLayer>): void {
  const layers = timelineStore.getState().layers.slice();
  layers[index] = { ...layers[index], ...patch };
  timelineStore.getState().set({ layers });
}

export function LayersMenu() {
  const clips = useEditor((s) => s.edit.rig.clips);
  const base = useEditor((s) => s.playback.clip);
  const layers = useTimeline((t) => t.layers);
  const [open, setOpen] = useState(false);
  const add = () => {
    // The first clip that is not the base: a layer of the clip over itself is rarely meant.
    const clip = clips.findIndex((_, i) => i !== base);
    timelineStore
      .getState()
      .set({ layers: [...layers, { clip: clip >= 0 ? clip : 0, mode: 'additive', weight: 1, mask: null }] });
  };
  const bake = () => {
    if (base === null) return;
    const s = editorStore.getState();
    const before = s.edit.rig.clips.length;
    const ran = s.run(bakeLayersCommand(base, layers, timelineStore.getState().fps));
    if (ran && editorStore.getState().edit.rig.clips.length > before) {
      // The baked clip plays alone: the layers it holds are switched off, so they are not added twice.
      timelineStore.getState().set({ layers: [] });
      editorStore.getState().setPlayback({ clip: before });
    }
  };
  return (
    <div className="insert-key">
      <button
        type="button"
        aria-expanded={open}
        aria-controls="clip-layers"
        title="Clips played over the active clip at once, with weights"
        onClick={() => setOpen(!open)}
      >
        Layers{layers.length ? ` (${layers.length})` : ''}
      </button>
      {open && (
        <div id="clip-layers" role="group" aria-label="Clip layers" className="insert-menu clip-layers">
          {layers.length === 0 && <p className="hint">No layers: the active clip plays alone.</p>}
          {layers.map((layer, i) => (
            <div key={i} className="clip-layer" role="group" aria-label={`Layer ${i + 1}`}>
              <select
                aria-label={`Layer ${i + 1} clip`}
                value={layer.clip}
                onChange={(e) => setLayer(i, { clip: Number(e.currentTarget.value) })}
              >
                {clips.map((c, k) => (
                  <option key={k} value={k}>
                    {c.name || `clip ${k}`}
                  </option>
                ))}
              </select>
              <select
                aria-label={`Layer ${i + 1} mode`}
                value={layer.mode}
                onChange={(e) => setLayer(i, { mode: e.currentTarget.value as LayerMode })}
              >
                {MODES.map(([value, label]) => (
                  <option key={value} value={value}>
                    {label}
                  </option>
                ))}
              </select>
              <input
                type="range"
                aria-label={`Layer ${i + 1} weight`}
                min={0}
                max={1}
                step={0.05}
                value={layer.weight}
                onChange={(e) => setLayer(i, { weight: Number(e.currentTarget.value) })}
              />
              <output aria-label={`Layer ${i + 1} weight value`}>{layer.weight.toFixed(2)}</output>
              <label className="check" title="Only the bones selected now take this layer (e.g. the upper body)">
                <input
                  type="checkbox"
                  checked={!!layer.mask}
                  onChange={(e) => {
                    const selection = editorStore.getState().selection;
                    setLayer(i, { mask: e.currentTarget.checked && selection.length ? [...selection] : null });
                  }}
                />
                Selected bones only{layer.mask ? ` (${layer.mask.length})` : ''}
              </label>
              <button
                type="button"
                aria-label={`Remove layer ${i + 1}`}
                onClick={() => timelineStore.getState().set({ layers: layers.filter((_, k) => k !== i) })}
              >
                ✕
              </button>
            </div>
          ))}
          <div className="clip-layer">
            <button type="button" onClick={add} disabled={clips.length === 0}>
              Add layer
            </button>
            <button
              type="button"
              onClick={bake}
              disabled={base === null || layers.length === 0}
              title="The active clip with its layers as one new clip (one undo step): what export writes"
            >
              Bake layers
            </button>
          </div>
        </div>
      )}
    </div>
  );
}
