import { useRef } from 'react';
import { exportDocument, newDocument, openFiles, openSample, revertToSaved, SAMPLES } from '../files/fileActions';
import { MODES } from '../store/uiSlice';
import { useEditor } from '../store/store';

/** What the file inputs accept: a .glb, or a .gltf with its .bin and images. */
export const MODEL_FILE_TYPES =
  '.glb,.gltf,.fbx,.bin,.png,.jpg,.jpeg,.webp,.ktx2,model/gltf-binary,model/gltf+json,image/*';

export function Toolbar() {
  const mode = useEditor((s) => s.mode);
  const setMode = useEditor((s) => s.setMode);
  const canUndo = useEditor((s) => s.history.past.length > 0);
  const canRedo = useEditor((s) => s.history.future.length > 0);
  const undoLabel = useEditor((s) => s.history.past[s.history.past.length - 1]?.label);
  const redoLabel = useEditor((s) => s.history.future[0]?.label);
  const undo = useEditor((s) => s.undo);
  const redo = useEditor((s) => s.redo);
  const canRevert = useEditor((s) => s.lastOpened !== null);
  const openPanel = useEditor((s) => s.openPanel);
  const openInput = useRef<HTMLInputElement>(null);

  const onFiles = (input: HTMLInputElement) => {
    const files = [...(input.files ?? [])];
    input.value = ''; // the same file can be chosen again
    void openFiles(files);
  };

  return (
    <header className="toolbar" role="toolbar" aria-label="Main toolbar">
      <span className="brand" aria-hidden="true">
        ⟡ Bonework
      </span>
      <div className="toolbar-group" role="group" aria-label="File">
        <button type="button" onClick={() => void newDocument()}>
          New
        </button>
        <button type="button" onClick={() => openInput.current?.click()}>
          Open…
        </button>
        <input
          ref={openInput}
          type="file"
          multiple
          accept={MODEL_FILE_TYPES}
          hidden
          aria-label="Open file"
          onChange={(e) => onFiles(e.currentTarget)}
        />
        <label className="button file-button">
          Import
          <input
            type="file"
            multiple
            accept={MODEL_FILE_TYPES}
            aria-label="Import"
            onChange={(e) => onFiles(e.currentTarget)}
          />
        </label>
        <select
          aria-label="Open sample"
          value=""
          onChange={(e) => {
            const kind = e.currentTarget.value as keyof typeof SAMPLES;
            if (kind in SAMPLES) void openSample(kind);
          }}
        >
          <option value="">Samples…</option>
          {(Object.keys(SAMPLES) as (keyof typeof SAMPLES)[]).map((k) => (
            <option key={k} value={k}>
              {SAMPLES[k].label}
            </option>
          ))}
        </select>
        <button type="button" onClick={() => void revertToSaved()} disabled={!canRevert}>
          Revert to saved
        </button>
        <button
          type="button"
          onClick={() => openPanel('export')}
          title="Export for an engine: glTF, Godot, Unity, Unreal, VRM"
        >
          Export…
        </button>
        <button type="button" onClick={() => void exportDocument('glb')}>
          Export GLB
        </button>
        <button type="button" onClick={() => void exportDocument('gltf')}>
          Export glTF
        </button>
      </div>
      <div className="toolbar-group" role="group" aria-label="History">
        <button
          type="button"
          onClick={undo}
          disabled={!canUndo}
          title={undoLabel ? `Undo ${undoLabel} (Ctrl+Z)` : 'Undo (Ctrl+Z)'}
        >
          Undo
        </button>
        <button
          type="button"
          onClick={redo}
          disabled={!canRedo}
          title={redoLabel ? `Redo ${redoLabel} (Ctrl+Shift+Z)` : 'Redo (Ctrl+Shift+Z)'}
        >
          Redo
        </button>
      </div>
      <div className="mode-tabs" role="tablist" aria-label="Mode">
        {MODES.map((m) => (
          <button
            key={m.id}
            type="button"
            role="tab"
            aria-selected={mode === m.id}
            aria-controls="viewport-panel"
            tabIndex={mode === m.id ? 0 : -1}
            className={mode === m.id ? 'active' : ''}
            onClick={() => setMode(m.id)}
            onKeyDown={(e) => {
              if (e.key !== 'ArrowRight' && e.key !== 'ArrowLeft') return;
              const i = MODES.findIndex((x) => x.id === mode);
              const next = MODES[(i + (e.key === 'ArrowRight' ? 1 : MODES.length - 1)) % MODES.length];
              setMode(next.id);
              (e.currentTarget.parentElement?.querySelector(`[data-mode="${next.id}"]`) as HTMLElement | null)?.focus();
            }}
            data-mode={m.id}
          >
            {m.label}
          </button>
        ))}
      </div>
      <div className="toolbar-group end" role="group" aria-label="Help">
        <button type="button" onClick={() => openPanel('shortcuts')} title="Keyboard shortcuts (?)">
          Shortcuts
        </button>
        <button type="button" onClick={() => openPanel('about')}>
          About
        </button>
      </div>
    </header>
  );
}
