import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import './i18n/i18n'; // the catalogue and the language, before anything renders
import { App } from './App';
import { flushAutosave, startEditor } from './files/session';
import { registerOfflineApp } from './offline/serviceWorker';
import { editorStore } from './store/store';
import { viewportBridge } from './viewport/viewportBridge';
import './styles.css';

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);

// Claim the autosave (one tab edits), restore the autosaved session (or open the sample), then keep saving.
void startEditor().then(() => {
  // For tests and the benchmark: wait until everything pending is in IndexedDB; read the viewport (its camera, the
  // pose drawn).
  (window as unknown as { bonework: unknown }).bonework = {
    store: editorStore,
    flushAutosave,
    viewport: viewportBridge,
  };
  registerOfflineApp();
});
