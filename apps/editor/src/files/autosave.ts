// Autosave: the edited state and the files it was opened from, kept in the browser's storage so that a reload
// or a crash loses nothing. Nothing is lost silently either: a session that cannot be read back is set aside
// (and can be downloaded), and a write that fails is reported and tried again until it succeeds.
import type { StoreApi } from 'zustand';
import type { FileSet } from '../model/fileSet';
import type { EditorStore } from '../store/store';
import { problemOf, readSessionRecords, RECORD_VERSION, type FilesRecord, type SavedSession } from './sessionRecord';
import { PART_PREFIX, SessionParts } from './sessionParts';
import { isStorageFull, listKeys, MissingRecordsError, readRecords, setAside, writeRecords } from './sessionStorage';

export type { SavedSession } from './sessionRecord';

const DEBOUNCE_MS = 300;
/** After a failed write, how long until the next try (also without a new edit). */
export const RETRY_MS = 3000;

const SESSION_KEYS = ['document', 'files'] as const;

/** The meshes, images and clips in storage as this tab last read or wrote them: a save writes only new ones. */
let parts = new SessionParts();

/** A stored session that could not be read back, moved aside under `key`. */
export interface DamagedSession {
  /** The field and what is wrong with it, e.g. "edit: expected an object, got null". */
  readonly problem: string;
  /** Where it was set aside; null when even that failed, and then `records` holds it for the download. */
  readonly key: string | null;
  readonly records?: Readonly<Record<string, unknown>>;
}

/**
 * The autosaved session, checked. One that fails the check is set aside (nothing writes over it) and returned as
 * `damaged`, so that the app starts without it and says why.
 */
export async function loadSession(): Promise<{ session: SavedSession | null; damaged: DamagedSession | null }> {
  let records: Record<string, unknown>;
  let referenced: string[];
  let present: string[];
  try {
    // Every part in storage is this session's (orphans too: the next save deletes what it does not use).
    present = await listKeys(PART_PREFIX);
    parts = new SessionParts(present);
    records = await readRecords(SESSION_KEYS);
    referenced = SessionParts.referenced((records.document as { edit?: unknown } | null)?.edit);
    Object.assign(records, await readRecords(referenced));
  } catch {
    return { session: null, damaged: null }; // no storage at all: each write will say so
  }
  try {
    const document = records.document as { edit?: unknown } | undefined;
    const joined =
      typeof document === 'object' && document !== null && 'edit' in document
        ? { ...document, edit: parts.join(document.edit, records) }
        : document;
    return { session: readSessionRecords(joined, records.files), damaged: null };
  } catch (error) {
    const problem = problemOf(error);
    // Set aside with the parts it references; nothing else may write over them.
    const keys = [...SESSION_KEYS, ...referenced];
    parts = new SessionParts(present.filter((key) => !referenced.includes(key))); // orphans: the next save deletes them
    try {
      return { session: null, damaged: { problem, key: await setAside(keys, problem) } };
    } catch {
      // It could not be moved (the storage fails): the download is offered from memory.
      return { session: null, damaged: { problem, key: null, records } };
    }
  }
}

/**
 * Writes the document, and the files when `withFiles`, in one transaction; resolves with the time written.
 * Meshes, images and clips already in storage are not written again, and those the document no longer has
 * are deleted in the same transaction.
 */
export async function saveSession(session: SavedSession, withFiles = true): Promise<number> {
  const savedAt = Date.now();
  const split = parts.split(session.edit);
  const document = { version: RECORD_VERSION, edit: split.edit, dirty: session.dirty, savedAt };
  const files: FilesRecord = { origin: session.origin, lastOpened: session.lastOpened };
  const kept = split.keys.filter((key) => !(key in split.put));
  try {
    await writeRecords({ ...split.put, ...(withFiles ? { files } : {}), document }, split.remove, kept);
  } catch (error) {
    if (!(error instanceof MissingRecordsError)) throw error;
    // Another tab deleted parts this one thought stored (its write landed after the lock moved): write every
    // part again, under new keys, rather than a document that refers to records that are gone.
    parts = new SessionParts(await listKeys(PART_PREFIX));
    return saveSession(session, withFiles);
  }
  parts.committed(split);
  return savedAt;
}

export type SaveOutcome =
  | { readonly ok: true; readonly at: number }
  /** `full`: the browser's storage for the site is full. */
  | { readonly ok: false; readonly full: boolean; readonly message: string };

export interface Autosave {
  /** Resolves once everything pending is written (or has failed). */
  flush(): Promise<void>;
  stop(): void;
}

/**
 * Saves the session after every change of the document (debounced, and when the browser is idle, so that
 * dragging a field does not write on every step). A failed write is tried again every RETRY_MS until one succeeds.
 */
export function startAutosave(store: StoreApi<EditorStore>, report: (outcome: SaveOutcome) => void): Autosave {
  /** A change not yet handed to a write (waiting for the pause, for the idle time, or for a retry). */
  let pending = false;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let idle: number | null = null;
  let writing: Promise<void> = Promise.resolve();
  let stopped = false;
  /** The files as last written; until a write succeeds they are written again with every document. */
  let filesWritten: { origin: FileSet | null; lastOpened: FileSet | null } | null = null;
  const cancel = () => {
    if (timer) clearTimeout(timer);
    if (idle !== null) cancelIdleCallback(idle);
    timer = idle = null;
  };
  const write = () => {
    cancel();
    pending = false;
    writing = writing.then(async () => {
      if (stopped) return;
      const s = store.getState();
      const session: SavedSession = { edit: s.edit, origin: s.origin, lastOpened: s.lastOpened, dirty: s.isDirty() };
      const withFiles = filesWritten?.origin !== s.origin || filesWritten?.lastOpened !== s.lastOpened;
      try {
        const at = await saveSession(session, withFiles);
        filesWritten = { origin: session.origin, lastOpened: session.lastOpened };
        report({ ok: true, at });
      } catch (error) {
        report({ ok: false, full: isStorageFull(error), message: problemOf(error) });
        pending = true;
        if (!stopped && !timer && idle === null) timer = setTimeout(() => void write(), RETRY_MS);
      }
    });
    return writing;
  };
  const schedule = () => {
    cancel();
    pending = true;
    timer = setTimeout(() => {
      timer = null;
      if ('requestIdleCallback' in window) idle = requestIdleCallback(() => void write(), { timeout: 1000 });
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
    if (pending) void write();
  };
  window.addEventListener('pagehide', onHide);
  return {
    flush: async () => {
      if (pending) await write();
      await writing;
    },
    stop: () => {
      stopped = true;
      cancel();
      unsubscribe();
      window.removeEventListener('pagehide', onHide);
    },
  };
}
