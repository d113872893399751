// The autosave is the only storage: ask the browser to keep it (persist) once the first save is written, and
// warn before the site's quota fills, while there is still room to export.
import { editorStore } from '../store/store';

/** A warning when less than this share of the quota is left, or less than this many bytes. */
const LOW_SHARE = 0.1;
const LOW_BYTES = 64 * 2 ** 20;
const CHECK_EVERY_MS = 30_000;

let persistAsked = false;
let lastCheck = -Infinity;

/** Called after each successful autosave write; checks at most every 30 s. */
export async function watchStorage(now = Date.now()): Promise<void> {
  const storage = navigator.storage as StorageManager | undefined;
  if (!storage?.estimate) return;
  if (!persistAsked && storage.persist) {
    persistAsked = true;
    await storage.persist().catch(() => false);
  }
  if (now - lastCheck < CHECK_EVERY_MS) return;
  lastCheck = now;
  const { usage = 0, quota = 0 }: StorageEstimate = await storage.estimate().catch(() => ({}));
  editorStore.getState().setStorageWarning(storageLow(usage, quota) ? { usage, quota } : null);
}

export function storageLow(usage: number, quota: number): boolean {
  if (!(quota > 0)) return false;
  const left = quota - usage;
  return left < LOW_SHARE * quota || left < LOW_BYTES;
}
