import { useEffect, useState } from 'react';
import { openFiles } from './files/fileActions';
import { AutosaveProblemAlert, DamagedSessionAlert, OtherTabDialog } from './panels/AutosaveAlerts';
import { StorageWarningBanner, UpdateReadyBanner } from './panels/OfflineBanners';
import { handleShortcut } from './keyboard/shortcuts';
import {
  ConfirmDialog,
  ErrorBanner,
  ImportAnimationsDialog,
  LoadingProgress,
  PanelDialogs,
  WarningBanner,
} from './panels/Dialogs';
import { Outliner } from './panels/Outliner';
import { HiddenPanelStrip } from './panels/PanelToggle';
import { Properties } from './panels/Properties';
import { StatusBar } from './panels/StatusBar';
import { Timeline } from './panels/Timeline';
import { Toolbar } from './panels/Toolbar';
import { ViewOptions } from './panels/ViewOptions';
import { GizmoOptions } from './panels/GizmoOptions';
import { OnionSkinOptions } from './panels/OnionSkinOptions';
import { editorStore, useEditor } from './store/store';
import { Viewport } from './viewport/Viewport';

/** Drag-and-drop of files anywhere on the window: a .glb, or a .gltf with its .bin and images. */
function useFileDrop(): boolean {
  const [over, setOver] = useState(false);
  useEffect(() => {
    let depth = 0;
    const hasFiles = (e: DragEvent) => e.dataTransfer?.types.includes('Files') ?? false;
    const enter = (e: DragEvent) => {
      if (!hasFiles(e)) return;
      depth++;
      setOver(true);
    };
    const leave = (e: DragEvent) => {
      if (!hasFiles(e)) return;
      depth = Math.max(0, depth - 1);
      if (depth === 0) setOver(false);
    };
    const overHandler = (e: DragEvent) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      e.dataTransfer!.dropEffect = 'copy';
    };
    const drop = (e: DragEvent) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      depth = 0;
      setOver(false);
      if (editorStore.getState().editingTab !== 'here') return; // another tab edits
      void openFiles([...(e.dataTransfer?.files ?? [])]);
    };
    window.addEventListener('dragenter', enter);
    window.addEventListener('dragleave', leave);
    window.addEventListener('dragover', overHandler);
    window.addEventListener('drop', drop);
    return () => {
      window.removeEventListener('dragenter', enter);
      window.removeEventListener('dragleave', leave);
      window.removeEventListener('dragover', overHandler);
      window.removeEventListener('drop', drop);
    };
  }, []);
  return over;
}

export function App() {
  const dropping = useFileDrop();
  // While another tab edits, nothing here can be reached (not even by Tab): only the dialog that says so.
  const elsewhere = useEditor((s) => s.editingTab !== 'here');
  const layout = useEditor((s) => s.panelLayout);
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      if (editorStore.getState().editingTab !== 'here') return; // another tab edits
      if (handleShortcut(e)) e.preventDefault();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);

  return (
    <>
      <div className="app" inert={elsewhere}>
        <h1 className="visually-hidden">Bonework</h1>
        <Toolbar />
        <div className="banners">
          <DamagedSessionAlert />
          <AutosaveProblemAlert />
          <StorageWarningBanner />
          <UpdateReadyBanner />
          <ErrorBanner />
          <WarningBanner />
        </div>
        <main
          className={`workspace${layout.outliner ? '' : ' no-outliner'}${layout.properties ? '' : ' no-properties'}`}
        >
          {layout.outliner ? <Outliner /> : <HiddenPanelStrip panel="outliner" />}
          <div className="center" id="viewport-panel" role="tabpanel" aria-label="Viewport area">
            <ViewOptions />
            {/* One row for the transform gizmo and the animation aids: every row of bars is height the view loses. */}
            <div className="view-options-row">
              <GizmoOptions />
              <div className="view-options" role="group" aria-label="Animation aids">
                <OnionSkinOptions />
              </div>
            </div>
            <Viewport />
          </div>
          {layout.properties ? <Properties /> : <HiddenPanelStrip panel="properties" />}
        </main>
        <Timeline />
        <StatusBar />
        <LoadingProgress />
        {dropping && (
          <div className="drop-overlay" aria-hidden="true">
            Drop a .glb, or a .gltf with its .bin and images
          </div>
        )}
        <ConfirmDialog />
        <PanelDialogs />
        <ImportAnimationsDialog />
      </div>
      <OtherTabDialog />
    </>
  );
}
