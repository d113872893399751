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
  /** When it was written (ms since epoch); null in records written before this was kept. */
  readonly savedAt?: number | null;
}

function openDb(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DB_NAME, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error ?? new Error('the autosave database did not open'));
  });
}

let db: Promise<IDBDatabase> | null = null;
const database = () => (db ??= openDb());

function transaction<T>(
  mode: IDBTransactionMode,
  run: (store: IDBObjectStore) => IDBRequest<T> | void,
): Promise<T | undefined> {
  return database().then(
    (d) =>
      new Promise((resolve, reject) => {
        const tx = d.transaction(STORE, mode);
        const request = run(tx.objectStore(STORE));
        tx.oncomplete = () => resolve(request ? request.result : undefined);
        tx.onerror = () => reject(tx.error ?? new Error('the autosave transaction failed'));
        tx.onabort = () => reject(tx.error ?? new Error('the autosave transaction was aborted'));
      }),
  );
}

// Two records: the document (rewritten after every edit) and the files it came from (rewritten only when
// another file is opened, so that editing a large model does not copy its file bytes again and again).
/** Bumped when EditState changes shape: an older record is ignored rather than misread. */
const RECORD_VERSION = 1;

interface DocumentRecord {
  readonly version: number;
  readonly edit: EditState;
  readonly dirty: boolean;
  readonly savedAt?: number;
}
interface FilesRecord {
  readonly origin: FileSet | null;
  readonly lastOpened: FileSet | null;
}

export async function loadSession(): Promise<SavedSession | null> {
  try {
    const doc = await transaction<DocumentRecord>('readonly', (s) => s.get('document') as IDBRequest<DocumentRecord>);
    if (!doc || doc.version !== RECORD_VERSION) return null;
    const files = await transaction<FilesRecord>('readonly', (s) => s.get('files') as IDBRequest<FilesRecord>);
    return {
      edit: doc.edit,
      dirty: doc.dirty,
      origin: files?.origin ?? null,
      lastOpened: files?.lastOpened ?? null,
      savedAt: doc.savedAt ?? null,
    };
  } catch {
    return null;
  }
}

/** Writes the document, and the files when `withFiles`, in one transaction; resolves with the time written. */
export async function saveSession(session: SavedSession, withFiles = true): Promise<number> {
  const savedAt = Date.now();
  await transaction('readwrite', (s) => {
    if (withFiles) s.put({ origin: session.origin, lastOpened: session.lastOpened } satisfies FilesRecord, 'files');
    s.put(
      { version: RECORD_VERSION, edit: session.edit, dirty: session.dirty, savedAt } satisfies DocumentRecord,
      'document',
    );
  });
  return savedAt;
}

/**
 * Saves the session after every change of the document (debounced, and when the browser is idle, so that
 * dragging a field does not write on every step). Resolves `flush()` once everything pending is written.
 * `onSaved` gets the time written, or null when the write failed.
 */
export function startAutosave(
  store: StoreApi<EditorStore>,
  onSaved: (savedAt: number | null) => void,
): { flush(): Promise<void>; stop(): void } {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let writing: Promise<void> = Promise.resolve();
  let filesWritten: { origin: FileSet | null; lastOpened: FileSet | null } | null = null;
  const write = () => {
    timer = null;
    const s = store.getState();
    const session: SavedSession = { edit: s.edit, origin: s.origin, lastOpened: s.lastOpened, dirty: s.isDirty() };
    const withFiles = filesWritten?.origin !== s.origin || filesWritten?.lastOpened !== s.lastOpened;
    filesWritten = { origin: s.origin, lastOpened: s.lastOpened };
    writing = writing.then(() => saveSession(session, withFiles).then(onSaved, () => onSaved(null)));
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
    if (
      s.edit !== prev.edit ||
      s.origin !== prev.origin ||
      s.lastOpened !== prev.lastOpened ||
      s.savedRevision !== prev.savedRevision
    )
      schedule();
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
