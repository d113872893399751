import { useEditor } from '../store/store';
import type { ViewOptions as Options } from '../store/uiSlice';

const TOGGLES: readonly [keyof Options, string][] = [
  ['bonesVisible', 'Bones'],
  ['xray', 'X-ray'],
  ['wireframe', 'Wireframe'],
  ['flatShading', 'Flat'],
  ['grid', 'Grid'],
];

/** The viewport header: overlays and shading. */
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
      <button type="button" onClick={() => requestFrame('all')} title="Frame everything (Home)">
        Frame all
      </button>
    </div>
  );
}
