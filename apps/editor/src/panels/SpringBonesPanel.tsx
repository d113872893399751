// Spring bones (Pose and Edit mode): the chains marked to swing after the pose (hair, tails), each with VRM's
// settings and an Unmark button; a new chain from the active bone down. Only the VRM export writes them
// (VRMC_springBone); every export keeps them in extras so that Bonework reopens them.
import { boneIndex } from '@bonework/skeleton';
import {
  markSpringChainCommand,
  setSpringSettingCommand,
  unmarkSpringChainCommand,
  type SpringNumber,
} from '../commands/springCommands';
import { shownState } from '../store/documentSlice';
import { editorStore, useEditor } from '../store/store';
import { NumberField } from './NumberField';

const FIELDS: { key: SpringNumber; label: string; step: number; title: string }[] = [
  { key: 'stiffness', label: 'Stiffness', step: 0.1, title: 'How strongly each bone swings back toward its pose' },
  { key: 'gravityPower', label: 'Gravity', step: 0.1, title: 'How strongly gravity pulls the chain down' },
  { key: 'dragForce', label: 'Drag', step: 0.05, title: 'How quickly the swing dies down (0 to 1)' },
  { key: 'hitRadius', label: 'Radius', step: 0.01, title: 'The size of each joint against colliders, in metres' },
];

export function SpringBonesPanel() {
  const mode = useEditor((s) => s.mode);
  const rig = useEditor((s) => shownState(s).rig);
  const active = useEditor((s) => s.active);
  if (mode !== 'pose' && mode !== 'edit') return null;
  const chains = rig.springChains ?? [];
  const run = editorStore.getState().run;
  const root = active && boneIndex(rig.skeleton, active) >= 0 ? active : null;

  return (
    <section className="spring-panel" aria-label="Spring bones">
      <h3>Spring bones</h3>
      {chains.length === 0 && (
        <p className="hint">No spring chains. Select the first bone of a hair strand or tail and mark it.</p>
      )}
      <ul className="spring-chains">
        {chains.map((c) => (
          <li key={c.name}>
            <span>
              {c.name} ({c.bones.length} bones, to {c.bones[c.bones.length - 1]})
            </span>
            {FIELDS.map((f) => (
              <label key={f.key} title={f.title}>
                {f.label}
                <NumberField
                  label={`${f.label} of spring chain ${c.name}`}
                  value={c[f.key]}
                  step={f.step}
                  onCommit={(value) => run(setSpringSettingCommand(c.name, f.key, value))}
                />
              </label>
            ))}
            <button
              type="button"
              aria-label={`Unmark spring chain ${c.name}`}
              onClick={() => run(unmarkSpringChainCommand(c.name))}
            >
              Unmark
            </button>
          </li>
        ))}
      </ul>
      <button
        type="button"
        disabled={!root}
        title={root ? `"${root}" and the bones below it, down to the end` : 'Select the first bone of the chain first'}
        onClick={() => root && run(markSpringChainCommand(root))}
      >
        Mark spring chain
      </button>
    </section>
  );
}
