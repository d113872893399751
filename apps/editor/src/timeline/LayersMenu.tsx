// The timeline's clip layers: other clips played over the active one at once (override or additive, a weight,
// optionally on the selected bones only), previewed live in the viewport; "Bake layers" makes them one new clip,
// which is what export writes (glTF has no layers). The list is the user's work (EditState.layers): every change
// is one undo step (a weight drag is a draft until it is let go) and it is autosaved.
import { useEffect, useRef, useState } from 'react';
import type { LayerMode, RuntimeLayer } from '@bonework/skeleton';
import { shownState } from '../store/documentSlice';
import { editorStore, useEditor } from '../store/store';
import { bakeLayersCommand, layersOf, setLayersCommand } from './layers';
import { timelineStore } from './timelineStore';

const MODES: readonly [LayerMode, string][] = [
  ['additive', 'Additive'],
  ['override', 'Override'],
];

/** The layers with layer `index` changed. */
function patched(index: number, patch: Partial<RuntimeLayer>): RuntimeLayer[] {
  const layers = layersOf(editorStore.getState().edit).slice();
  layers[index] = { ...layers[index], ...patch };
  return layers;
}

const setLayer = (index: number, label: string, patch: Partial<RuntimeLayer>) =>
  editorStore.getState().run(setLayersCommand(label, patched(index, patch)));

/** The weight while it is dragged: shown live as a draft, one undo step when let go. */
const dragWeight = (index: number, weight: number) => {
  const s = editorStore.getState();
  s.setDraft(`Layer ${index + 1} weight`, { ...s.edit, layers: patched(index, { weight }) });
};
const commitWeight = () => editorStore.getState().commitDraft();

/**
 * A layer's weight: each move is a draft drawn live; the native `change` (the slider let go, a key step, a
 * value typed in) makes it one undo step. React's onChange is the `input` event, so that one is listened to here.
 */
function WeightSlider({ index, weight }: { index: number; weight: number }) {
  const ref = useRef<HTMLInputElement>(null);
  useEffect(() => {
    const el = ref.current!;
    el.addEventListener('change', commitWeight);
    return () => el.removeEventListener('change', commitWeight);
  }, []);
  return (
    <input
      ref={ref}
      type="range"
      aria-label={`Layer ${index + 1} weight`}
      min={0}
      max={1}
      step={0.05}
      value={weight}
      onChange={(e) => dragWeight(index, Number(e.currentTarget.value))}
      onBlur={commitWeight}
    />
  );
}

export function LayersMenu() {
  const clips = useEditor((s) => s.edit.rig.clips);
  const base = useEditor((s) => s.playback.clip);
  const layers = useEditor((s) => layersOf(shownState(s)));
  const [open, setOpen] = useState(false);
  const add = () => {
    // The first clip that is not the base: a layer of the clip over itself is rarely meant.
    const clip = clips.findIndex((_, i) => i !== base);
    const layer: RuntimeLayer = { clip: clip >= 0 ? clip : 0, mode: 'additive', weight: 1, mask: null };
    editorStore.getState().run(setLayersCommand('Add layer', [...layers, layer]));
  };
  const bake = () => {
    if (base === null) return;
    const s = editorStore.getState();
    const before = s.edit.rig.clips.length;
    const ran = s.run(bakeLayersCommand(base, layers, timelineStore.getState().fps));
    // The baked clip plays alone (the bake cleared the layers it holds in the same step).
    if (ran && editorStore.getState().edit.rig.clips.length > before)
      editorStore.getState().setPlayback({ clip: before });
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
                onChange={(e) => setLayer(i, `Layer ${i + 1} clip`, { clip: Number(e.currentTarget.value) })}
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
                onChange={(e) => setLayer(i, `Layer ${i + 1} mode`, { mode: e.currentTarget.value as LayerMode })}
              >
                {MODES.map(([value, label]) => (
                  <option key={value} value={value}>
                    {label}
                  </option>
                ))}
              </select>
              <WeightSlider index={i} weight={layer.weight} />
              <output aria-label={`Layer ${i + 1} weight value`}>{layer.weight.toFixed(2)}</output>
              <label className="check" title="Only the bones selected now take this layer (e.g. the upper body)">
                <input
                  type="checkbox"
                  checked={!!layer.mask}
                  onChange={(e) => {
                    const selection = editorStore.getState().selection;
                    const mask = e.currentTarget.checked && selection.length ? [...selection] : null;
                    setLayer(i, `Layer ${i + 1} bone mask`, { mask });
                  }}
                />
                Selected bones only{layer.mask ? ` (${layer.mask.length})` : ''}
              </label>
              <button
                type="button"
                aria-label={`Remove layer ${i + 1}`}
                onClick={() =>
                  editorStore.getState().run(
                    setLayersCommand(
                      `Remove layer ${i + 1}`,
                      layers.filter((_, k) => k !== i),
                    ),
                  )
                }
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
