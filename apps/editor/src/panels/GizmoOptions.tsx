import { useGizmoOptions, type GizmoChoice, type GizmoOrientation } from '../viewport/gizmoOptions';

const MODES: readonly [GizmoChoice, string][] = [
  ['off', 'Off'],
  ['move', 'Move'],
  ['rotate', 'Rotate'],
  ['scale', 'Scale'],
];
const ORIENTATIONS: readonly [GizmoOrientation, string][] = [
  ['global', 'Global'],
  ['local', 'Local'],
  ['parent', 'Parent'],
];

/** The transform gizmo's choice (off, move, rotate, scale) and orientation, for Pose and Edit mode. */
export function GizmoOptions() {
  const mode = useGizmoOptions((s) => s.mode);
  const orientation = useGizmoOptions((s) => s.orientation);
  const setMode = useGizmoOptions((s) => s.setMode);
  const setOrientation = useGizmoOptions((s) => s.setOrientation);
  return (
    <div className="view-options" role="group" aria-label="Transform gizmo">
      <label className="field" title="A gizmo on the active bone in Pose and Edit mode: drag a handle">
        <span>Gizmo</span>
        <select aria-label="Gizmo" value={mode} onChange={(e) => setMode(e.currentTarget.value as GizmoChoice)}>
          {MODES.map(([value, label]) => (
            <option key={value} value={value}>
              {label}
            </option>
          ))}
        </select>
      </label>
      <label className="field" title="Global: the world's axes; Local: the bone's; Parent: its parent's">
        <span>Orientation</span>
        <select
          aria-label="Gizmo orientation"
          value={orientation}
          onChange={(e) => setOrientation(e.currentTarget.value as GizmoOrientation)}
        >
          {ORIENTATIONS.map(([value, label]) => (
            <option key={value} value={value}>
              {label}
            </option>
          ))}
        </select>
      </label>
    </div>
  );
}
