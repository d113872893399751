import type { ViewSide } from '@bonework/renderer';
import { useEditor } from '../store/store';
import type { ViewOptions as Options } from '../store/uiSlice';
import { viewportBridge } from '../viewport/viewportBridge';

const TOGGLES: readonly [keyof Options, string][] = [
  ['bonesVisible', 'Bones'],
  ['xray', 'X-ray'],
  ['wireframe', 'Wireframe'],
  ['flatShading', 'Flat'],
  ['grid', 'Grid'],
];

/** Blender's numpad views: the button, and the side a Ctrl+click looks from. */
const VIEWS: readonly [ViewSide, ViewSide, string, string][] = [
  ['front', 'back', 'Front', 'Numpad 1'],
  ['right', 'left', 'Side', 'Numpad 3'],
  ['top', 'bottom', 'Top', 'Numpad 7'],
];

/** The viewport header: overlays and shading, the views. */
export function ViewOptions() {
  const view = useEditor((s) => s.view);
  const setView = useEditor((s) => s.setView);
  const requestFrame = useEditor((s) => s.requestFrame);
  return (
    <div className="view-options" role="group" aria-label="View options">
      {TOGGLES.map(([key, label]) => (
        <label key={key} className="toggle">
          <input
            type="checkbox"
            checked={view[key] as boolean}
            onChange={(e) => setView({ [key]: e.currentTarget.checked })}
          />
          {label}
        </label>
      ))}
      <label className="field">
        <span>Skinning</span>
        <select
          aria-label="Skinning"
          value={view.skinning}
          onChange={(e) => setView({ skinning: e.currentTarget.value as Options['skinning'] })}
        >
          <option value="linear">Linear</option>
          <option value="dual-quaternion">Dual quaternion</option>
        </select>
      </label>
      <label className="field">
        <span>Bone size</span>
        <input
          type="range"
          aria-label="Bone size"
          min={0.25}
          max={3}
          step={0.05}
          value={view.boneSize}
          onChange={(e) => setView({ boneSize: Number(e.currentTarget.value) })}
        />
      </label>
      <span className="view-buttons" role="group" aria-label="Views">
        {VIEWS.map(([side, opposite, label, keys]) => (
          <button
            key={side}
            type="button"
            aria-label={`${label} view`}
            title={`${label} view, orthographic (${keys}; Ctrl+click or Ctrl+${keys}: the opposite side)`}
            onClick={(e) => viewportBridge.viewFrom(e.ctrlKey || e.metaKey ? opposite : side)}
          >
            {label}
          </button>
        ))}
        <button
          type="button"
          aria-label="Orthographic"
          aria-pressed={view.orthographic}
          title="Perspective / orthographic (Numpad 5)"
          onClick={() => viewportBridge.toggleProjection()}
        >
          {view.orthographic ? 'Ortho' : 'Persp'}
        </button>
        <button type="button" onClick={() => requestFrame('selected')} title="Frame the selection (F, Numpad .)">
          Frame selected
        </button>
        <button type="button" onClick={() => requestFrame('all')} title="Frame everything (Home)">
          Frame all
        </button>
      </span>
    </div>
  );
}
