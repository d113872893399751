// Weight transfer in the rigging panel: add a second model's meshes to the document (a jacket, a finer body),
// choose the bound mesh to copy from and the mesh to give weights to, Transfer weights (one undo step, in a
// worker with the bind's progress bar and Cancel).
import { useState } from 'react';
import { runTransfer } from '../bind/runBind';
import { useBind } from '../bind/bindState';
import { addMeshesCommand } from '../commands/transferCommands';
import { importErrorMessage, readFiles } from '../files/gltfFiles';
import { importInWorker } from '../files/importInWorker';
import { MODEL_FILE_TYPES } from '../panels/Toolbar';
import { editorStore, useEditor } from '../store/store';

/** "Add meshes from file…": another model's meshes into this document, unbound, as one undo step. */
async function addMeshesFrom(files: readonly File[]): Promise<void> {
  if (files.length === 0) return;
  const s = editorStore.getState();
  const main = files.find((f) => /\.(glb|gltf)$/i.test(f.name))?.name ?? files[0].name;
  try {
    const set = await readFiles(files, () => undefined);
    s.setStatus(`Reading ${main}…`);
    const { document } = await importInWorker(set).result;
    editorStore.getState().run(addMeshesCommand(document));
  } catch (error) {
    const { cause, hint } = await importErrorMessage(error, main);
    editorStore.getState().showError(cause, hint);
    editorStore.getState().setStatus(`Could not add meshes from ${main}: the document is as it was`);
  }
}

export function TransferWeights() {
  const rig = useEditor((s) => s.edit.rig);
  const busy = useBind((s) => s.progress !== null);
  const meshes = rig.instances.map((inst, i) => ({
    index: i,
    label: `${rig.meshes[inst.mesh]?.name || `mesh ${inst.mesh}`}${inst.skin >= 0 ? ' (bound)' : ''}`,
    bound: inst.skin >= 0,
  }));
  // The menus' choice, with the outliner selection it was made under.
  const [choice, setChoice] = useState({ source: -1, target: -1, under: '' });
  // Two meshes selected in the outliner choose the pair: from the bound one (both bound: the last clicked, as
  // Blender's transfer copies from the active object), onto the other; a menu choice made since wins.
  const picked = useEditor((s) => s.meshSelection).filter((i) => meshes[i]);
  const pickedKey = picked.join(',');
  let source: number, target: number;
  if (picked.length >= 2 && choice.under !== pickedKey) {
    const [a, b] = picked.slice(-2);
    source = meshes[b].bound || !meshes[a].bound ? b : a;
    target = source === a ? b : a;
  } else {
    // Defaults: from the bound mesh, onto the last mesh that is not it (an added one comes last).
    source = meshes[choice.source] ? choice.source : (meshes.find((m) => m.bound)?.index ?? -1);
    target = meshes[choice.target]
      ? choice.target
      : (meshes.filter((m) => m.index !== source && !m.bound).at(-1)?.index ??
        meshes.filter((m) => m.index !== source).at(-1)?.index ??
        -1);
  }
  const setSource = (i: number) => setChoice({ source: i, target, under: pickedKey });
  const setTarget = (i: number) => setChoice({ source, target: i, under: pickedKey });
  return (
    <section aria-label="Transfer weights" className="rig-bind">
      <h3>Transfer weights</h3>
      <label className="button file-button">
        Add meshes from file…
        <input
          type="file"
          multiple
          accept={MODEL_FILE_TYPES}
          aria-label="Add meshes from file"
          onChange={(e) => {
            const files = [...(e.currentTarget.files ?? [])];
            e.currentTarget.value = '';
            void addMeshesFrom(files);
          }}
        />
      </label>
      <label>
        From
        <select aria-label="Transfer from mesh" value={source} onChange={(e) => setSource(Number(e.target.value))}>
          {meshes.map((m) => (
            <option key={m.index} value={m.index}>
              {m.label}
            </option>
          ))}
        </select>
      </label>
      <label>
        To
        <select aria-label="Transfer to mesh" value={target} onChange={(e) => setTarget(Number(e.target.value))}>
          {meshes.map((m) => (
            <option key={m.index} value={m.index}>
              {m.label}
            </option>
          ))}
        </select>
      </label>
      <div className="button-row">
        <button
          type="button"
          title="Copy the weights of the first mesh onto the second (nearest surface point, then inpainting; one undo step)"
          disabled={busy || source < 0 || target < 0}
          onClick={() => void runTransfer(source, target)}
        >
          Transfer weights
        </button>
      </div>
    </section>
  );
}
