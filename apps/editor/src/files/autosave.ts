// Autosave: the edited state and the files it was opened from, in IndexedDB, so that a reload or a crash
// loses nothing. The document is plain data with typed arrays, which IndexedDB stores by structured clone.
import type { StoreApi } from 'zustand';
import type { EditState } from '../model/editState';
import type { FileSet } from '../model/fileSet';
import type { EditorStore } from '../store/store';

const DB_NAME = 'bonework';
const STORE = 'session';
const DEBOUNCE_MS = 300;

export interface SavedSession {
  readonly edit: EditState;
  /** The files the document was opened from (for export and "Revert to saved"), null for a new document. */
  readonly origin: FileSet | null;
  /** What "Revert to saved" reopens. */
  readonly lastOpened: FileSet | null;
  /** Whether it had changes not yet exported when it was saved. */
  readonly dirty: boolean;
}

function openDb(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DB_NAME, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
}

let db: Promise<IDBDatabase> | null = null;
const database = () => (db ??= openDb());

function transaction<T>(mode: IDBTransactionMode, run: (store: IDBObjectStore) => IDBRequest<T> | void): Promise<T | undefined> {
  return database().then(
    (d) =>
      new Promise((resolve, reject) => {
        const tx = d.transaction(STORE, mode);
        const request = run(tx.objectStore(STORE));
        tx.oncomplete = () => resolve(request ? request.result : undefined);
        tx.onerror = () => reject(tx.error);
        tx.onabort = () => reject(tx.error);
      }),
  );
}

export async function loadSession(): Promise<SavedSession | null> {
  try {
    const session = await transaction<SavedSession>('readonly', (s) => s.get('current') as IDBRequest<SavedSession>);
    return session ?? null;
  } catch {
    return null;
  }
}

export function saveSession(session: SavedSession): Promise<unknown> {
  return transaction('readwrite', (s) => s.put(session, 'current'));
}

/**
 * Saves the session after every change of the document (debounced, and when the browser is idle, so that
 * dragging a field does not write on every step). Resolves `flush()` once everything pending is written.
 */
export function startAutosave(store: StoreApi<EditorStore>, onSaved: (ok: boolean) => void): { flush(): Promise<void>; stop(): void } {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let writing: Promise<void> = Promise.resolve();
  const write = () => {
    timer = null;
    const s = store.getState();
    const session: SavedSession = { edit: s.edit, origin: s.origin, lastOpened: s.lastOpened, dirty: s.isDirty() };
    writing = writing.then(() => saveSession(session).then(() => onSaved(true), () => onSaved(false)));
    return writing;
  };
  const schedule = () => {
    if (timer) clearTimeout(timer);
    timer = setTimeout(() => {
      if ('requestIdleCallback' in window) requestIdleCallback(() => void write(), { timeout: 1000 });
      else void write();
    }, DEBOUNCE_MS);
  };
  const unsubscribe = store.subscribe((s, prev) => {
    if (s.edit !== prev.edit || s.origin !== prev.origin || s.lastOpened !== prev.lastOpened || s.savedRevision !== prev.savedRevision) schedule();
  });
  // Write what is pending when the page goes away.
  const onHide = () => {
    if (timer) {
      clearTimeout(timer);
      void write();
    }
  };
  window.addEventListener('pagehide', onHide);
  return {
    flush: async () => {
      if (timer) {
        clearTimeout(timer);
        await write();
      }
      await writing;
    },
    stop: () => {
      unsubscribe();
      window.removeEventListener('pagehide', onHide);
    },
  };
}
