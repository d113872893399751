import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { startAutosave } from './files/autosave';
import { startSession } from './files/fileActions';
import { editorStore } from './store/store';
import './styles.css';

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);

// Restore the autosaved session (or open the sample), then keep saving after every edit.
void startSession().then(() => {
  const autosave = startAutosave(editorStore, (at) =>
    editorStore.getState().setAutosave(at === null ? { state: 'failed', at: null } : { state: 'saved', at }),
  );
  // For tests and the benchmark: wait until everything pending is in IndexedDB.
  (window as unknown as { bonework: unknown }).bonework = { store: editorStore, flushAutosave: autosave.flush };
});
