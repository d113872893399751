// The view bar's onion skin and motion path switches; the ghosts' counts, spacing, colours and bones-only mode
// show while the onion skin is on. View state only: none of it is in the document or its history.
import { MAX_GHOSTS_PER_SIDE } from '../viewport/onionSkin';
import { useEditor } from '../store/store';
import type { OnionSkinOptions as Options } from '../store/uiSlice';
import { NumberField } from './NumberField';

const COUNTS: readonly [keyof Options, string, string][] = [
  ['before', 'Before', 'Ghosts before'],
  ['after', 'After', 'Ghosts after'],
  ['step', 'Step', 'Frames between ghosts'],
];

export function OnionSkinOptions() {
  const onion = useEditor((s) => s.view.onionSkin);
  const motionPaths = useEditor((s) => s.view.motionPaths);
  const setView = useEditor((s) => s.setView);
  const set = (patch: Partial<Options>) => setView({ onionSkin: { ...onion, ...patch } });
  return (
    <>
      <label className="toggle" title="Ghosts of the model at frames before and after the playhead">
        <input type="checkbox" checked={onion.enabled} onChange={(e) => set({ enabled: e.currentTarget.checked })} />
        Onion skin
      </label>
      {onion.enabled && (
        <span className="view-buttons onion-options" role="group" aria-label="Onion skin options">
          {COUNTS.map(([key, short, label]) => (
            <label key={key} className="field small">
              <span>{short}</span>
              <NumberField
                label={label}
                value={onion[key] as number}
                step={1}
                onCommit={(v) => {
                  const min = key === 'step' ? 1 : 0;
                  const max = key === 'step' ? 1000 : MAX_GHOSTS_PER_SIDE;
                  set({ [key]: Math.min(max, Math.max(min, Math.round(v))) });
                }}
              />
            </label>
          ))}
          <input
            type="color"
            aria-label="Colour before"
            title="Ghosts before the playhead"
            value={onion.beforeColor}
            onChange={(e) => set({ beforeColor: e.currentTarget.value })}
          />
          <input
            type="color"
            aria-label="Colour after"
            title="Ghosts after the playhead"
            value={onion.afterColor}
            onChange={(e) => set({ afterColor: e.currentTarget.value })}
          />
          <label className="toggle" title="Ghost bones instead of ghost meshes (cheaper on big meshes)">
            <input
              type="checkbox"
              checked={onion.bonesOnly}
              onChange={(e) => set({ bonesOnly: e.currentTarget.checked })}
            />
            Bones only
          </label>
        </span>
      )}
      <label className="toggle" title="The paths of the selected bones over the clip: a dot per frame, keys larger">
        <input
          type="checkbox"
          checked={motionPaths}
          onChange={(e) => setView({ motionPaths: e.currentTarget.checked })}
        />
        Motion paths
      </label>
    </>
  );
}
