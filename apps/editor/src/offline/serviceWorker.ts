// Offline use: the built app registers a service worker (vite-plugin-pwa with Workbox) that precaches the app,
// its on-demand chunks and workers, and the sample models, so that after one visit Bonework loads with the
// network off. A new version installs in the background and waits: the user is told and reloads when they
// choose, after the autosave is flushed, so it never replaces the app under their work.
import { registerSW } from 'virtual:pwa-register';
import { flushAutosave } from '../files/session';
import { editorStore } from '../store/store';

let activateWaiting: ((reloadPage?: boolean) => Promise<void>) | null = null;

/** Registers a little after start, so that the precache download does not compete with the first frame. */
export function registerOfflineApp(delayMs = 2000): void {
  if (import.meta.env.DEV || !('serviceWorker' in navigator)) return;
  setTimeout(() => {
    activateWaiting = registerSW({
      onNeedRefresh: () => editorStore.getState().setUpdateReady(true),
      // The new version took over (this tab's Reload, or another tab's): save this tab's work before reloading
      // into it; without this the plugin reloads every open tab at once, unsaved edits and all.
      onNeedReload: () => void flushAutosave().finally(() => window.location.reload()),
      onRegisterError: (error: unknown) => console.warn('Bonework: offline use is not available:', error),
    });
  }, delayMs);
}

/** Saves the session, then lets the waiting version take over and reloads the page into it. */
export async function reloadIntoUpdate(): Promise<void> {
  await flushAutosave();
  await activateWaiting?.(true);
}
