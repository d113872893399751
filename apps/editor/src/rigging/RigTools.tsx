// The rigging panel: Edit-mode tools (X-mirror, templates, snap, roll), the binds, and the pose tools in Pose
// mode (copy, paste, clear, Reset pose); and the bind's progress bar, which the Properties panel pins at its top.
import { useState } from 'react';
import { boneIndex, type TemplateKind } from '@bonework/skeleton';
import { addTemplateCommand, boneRoll, meshBounds, setRollCommand } from '../commands/rigCommands';
import { NumberField } from '../panels/NumberField';
import { PoseTools } from '../panels/PoseTools';
import { shownState } from '../store/documentSlice';
import { editorStore, useEditor } from '../store/store';
import { useBind } from '../bind/bindState';
import { cancelBind, runBind, runFit } from '../bind/runBind';
import type { WeightsMethod } from '../bind/bindProtocol';
import { rigOptions, rigOptionsStore, useRigOptions } from './rigOptions';
import { TransferWeights } from './TransferWeights';
import { snapToCentre } from './rigViewport';
import { FitMarkersPanel } from '../fit/FitMarkersPanel';

const TEMPLATES: readonly { kind: TemplateKind; label: string }[] = [
  { kind: 'humanoid', label: 'Humanoid' },
  { kind: 'quadruped', label: 'Quadruped' },
  { kind: 'chain', label: 'Simple chain' },
];

function addTemplate(kind: TemplateKind): void {
  const s = editorStore.getState();
  const bounds = meshBounds(s.edit.rig) ?? { min: [-0.5, 0, -0.5], max: [0.5, 1.8, 0.5] };
  s.run(addTemplateCommand(kind, bounds));
}

/**
 * The automatic skeleton fit: the template's bones placed inside the open document's meshes. The fingers per
 * hand are a choice of the panel (UI state), sent with the fit.
 */
function FitButtons() {
  const busy = useBind((s) => s.progress !== null);
  const hasMesh = useEditor((s) => s.edit.rig.meshes.length > 0);
  const [fingers, setFingers] = useState(0);
  const title = "Place the template's bones inside the mesh automatically (one undo step)";
  return (
    <div className="button-row">
      <button
        type="button"
        title={title}
        disabled={!hasMesh || busy}
        onClick={() => void runFit('humanoid', { fingers })}
      >
        Fit humanoid
      </button>
      <label title="Finger bones per hand for Fit humanoid, found from the hand's shape">
        <span className="visually-hidden">Fingers per hand</span>
        <select
          aria-label="Fingers per hand"
          value={fingers}
          onChange={(e) => setFingers(Number(e.currentTarget.value))}
        >
          <option value={0}>Mitten hands</option>
          {[1, 2, 3, 4, 5].map((n) => (
            <option key={n} value={n}>
              {n} finger{n > 1 ? 's' : ''}
            </option>
          ))}
        </select>
      </label>
      <button type="button" title={title} disabled={!hasMesh || busy} onClick={() => void runFit('quadruped')}>
        Fit quadruped
      </button>
      {hasMesh && <FitMarkersPanel fingers={fingers} />}
    </div>
  );
}

function BindControls() {
  const progress = useBind((s) => s.progress);
  const hasMesh = useEditor((s) => s.edit.rig.meshes.length > 0);
  const method = useRigOptions((s) => s.weightsMethod);
  return (
    <section aria-label="Bind" className="rig-bind">
      <h3>Bind</h3>
      <label title="Geodesic voxels bind messy meshes (clothes, separate eyes, touching limbs) without bleed">
        Weights method{' '}
        <select
          aria-label="Weights method"
          value={method}
          disabled={progress !== null}
          onChange={(e) => rigOptionsStore.getState().setWeightsMethod(e.target.value as WeightsMethod)}
        >
          <option value="automatic">Automatic (bone heat, voxels where it bleeds)</option>
          <option value="heat">Bone heat</option>
          <option value="voxel">Geodesic voxels</option>
        </select>
      </label>
      <div className="button-row">
        <button type="button" disabled={!hasMesh || progress !== null} onClick={() => void runBind('automatic')}>
          Automatic weights
        </button>
        <button type="button" disabled={!hasMesh || progress !== null} onClick={() => void runBind('nearest')}>
          Nearest bone (fast)
        </button>
        <button type="button" disabled={!hasMesh || progress !== null} onClick={() => void runBind('empty')}>
          Empty weights
        </button>
      </div>
    </section>
  );
}

const TASK_NAMES = { bind: 'Binding', fit: 'Fitting', transfer: 'Transferring' } as const;

/**
 * The bind in progress with its Cancel button. Pinned to the top of the Properties panel (see styles.css), so
 * it stays in sight however far the panel is scrolled.
 */
export function BindProgressBar() {
  const progress = useBind((s) => s.progress);
  if (!progress) return null;
  const name = TASK_NAMES[progress.task ?? 'bind'];
  return (
    <div className="bind-progress" role="group" aria-label={`${name} in progress`}>
      <span>{name}</span>
      <progress aria-label={name} max={progress.total} value={progress.done} />
      <span>
        {progress.task === 'fit'
          ? `${progress.done} %`
          : `${Math.floor(progress.done)} / ${progress.total} ${progress.task === 'transfer' ? 'joints' : 'bones'}`}
      </span>
      <button type="button" onClick={cancelBind}>
        Cancel
      </button>
    </div>
  );
}

export function RigTools() {
  const mode = useEditor((s) => s.mode);
  const skeleton = useEditor((s) => shownState(s).rig.skeleton);
  const active = useEditor((s) => s.active);
  const mirror = useRigOptions((s) => s.mirror);
  const setMirror = useRigOptions((s) => s.setMirror);
  const withChildren = useRigOptions((s) => s.withChildren ?? false);
  const setWithChildren = useRigOptions((s) => s.setWithChildren);
  const bone = active && boneIndex(skeleton, active) >= 0 ? active : null;
  const run = editorStore.getState().run;

  return (
    <section className="rig-tools" aria-label="Rigging">
      {/* Only a mode with rigging tools gets the heading: an empty "Rigging" above "Bind" says nothing. */}
      {(mode === 'edit' || mode === 'pose') && <h3>Rigging</h3>}
      {mode === 'edit' && (
        <>
          <p className="hint">
            Click on the mesh to add a bone in the middle of the limb; with a bone selected, the click (or E) extrudes a
            child. G/R move and rotate joints.
          </p>
          <label className="checkbox">
            <input type="checkbox" checked={mirror} onChange={(e) => setMirror(e.currentTarget.checked)} />
            X-mirror
          </label>
          <label className="checkbox" title="G on a joint moves its children with it (off: the children stay put)">
            <input type="checkbox" checked={withChildren} onChange={(e) => setWithChildren(e.currentTarget.checked)} />
            Move children too
          </label>
          <label>
            <span className="visually-hidden">Add template…</span>
            <select
              aria-label="Add template…"
              value=""
              onChange={(e) => {
                const kind = e.currentTarget.value as TemplateKind;
                if (TEMPLATES.some((t) => t.kind === kind)) addTemplate(kind);
              }}
            >
              <option value="">Add template…</option>
              {TEMPLATES.map((t) => (
                <option key={t.kind} value={t.kind}>
                  {t.label}
                </option>
              ))}
            </select>
          </label>
          <FitButtons />
          {bone && (
            <div className="vector-row">
              <span className="vector-label">Roll °</span>
              <NumberField
                label="Roll"
                value={boneRoll(skeleton, bone)}
                step={1}
                onCommit={(deg) => run(setRollCommand(bone, deg, rigOptions()))}
              />
              <button type="button" onClick={() => snapToCentre()}>
                Snap to centre
              </button>
            </div>
          )}
        </>
      )}
      {mode === 'pose' && <PoseTools />}
      <BindControls />
      <TransferWeights />
    </section>
  );
}
