// The autosave's storage: named records in one IndexedDB object store, read as they are (untrusted: the caller
// validates them) and written several at a time in one transaction, so that a crash between two records never
// leaves a half-written session. Records are plain data with typed arrays, stored by structured clone.
// Keys: 'document' and 'files' for the session, 'aside:<ms>' for sessions set aside because they could not be read.

const DB_NAME = 'bonework';
const STORE = 'session';
const ASIDE = 'aside:';
/** Sessions set aside are kept for download, the newest few only (each may hold a whole model). */
const ASIDE_KEPT = 3;

function openDb(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DB_NAME, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error ?? new Error('the autosave database did not open'));
  });
}

let db: Promise<IDBDatabase> | null = null;
const database = () => {
  db ??= openDb();
  db.catch(() => (db = null)); // a failed open is tried again next time
  return db;
};

function transaction<T>(mode: IDBTransactionMode, run: (store: IDBObjectStore) => T): Promise<T> {
  return database().then(
    (d) =>
      new Promise<T>((resolve, reject) => {
        const tx = d.transaction(STORE, mode);
        let result: T;
        try {
          result = run(tx.objectStore(STORE));
        } catch (error) {
          // A put that throws (a value that cannot be cloned, storage full) must not commit the puts before it.
          tx.abort();
          reject(error instanceof Error ? error : new Error(String(error)));
          return;
        }
        tx.oncomplete = () => resolve(result);
        tx.onerror = () => reject(tx.error ?? new Error('the autosave write failed'));
        tx.onabort = () => reject(tx.error ?? new DOMException('The write was aborted', 'AbortError'));
      }),
  );
}

const resultOf = <T>(request: IDBRequest<T>) => ({
  get value() {
    return request.result;
  },
});

/** The records under `keys`, as stored (undefined where there is none). */
export async function readRecords<K extends string>(keys: readonly K[]): Promise<Record<K, unknown>> {
  const requests = await transaction('readonly', (s) => keys.map((k) => resultOf(s.get(k))));
  return Object.fromEntries(keys.map((k, i) => [k, requests[i].value])) as Record<K, unknown>;
}

/** A write that needed records another writer had deleted (see writeRecords' `require`). */
export class MissingRecordsError extends Error {
  override readonly name = 'MissingRecordsError';
  constructor(readonly keys: readonly string[]) {
    super(`records ${keys.join(', ')} are no longer stored`);
  }
}

/**
 * Writes `put` and deletes `remove`, all or nothing. `require`: keys that must still be stored for the write to
 * make sense (records the new ones refer to); when one is gone the write is not made (MissingRecordsError).
 */
export async function writeRecords(
  put: Readonly<Record<string, unknown>>,
  remove: readonly string[] = [],
  require: readonly string[] = [],
): Promise<void> {
  let missing: string[] = [];
  let failure: unknown = null;
  const write = (s: IDBObjectStore) => {
    for (const key of remove) s.delete(key);
    for (const [key, value] of Object.entries(put)) s.put(value, key);
  };
  await transaction('readwrite', (s) => {
    if (require.length === 0) return write(s);
    // Checked in the same transaction as the write, so no other writer comes between.
    const keys = s.getAllKeys();
    keys.onsuccess = () => {
      const present = new Set(keys.result);
      missing = require.filter((key) => !present.has(key));
      try {
        if (missing.length > 0) s.transaction.abort();
        else write(s);
      } catch (error) {
        failure = error;
        s.transaction.abort();
      }
    };
  }).catch((error: unknown) => {
    throw failure ?? (missing.length > 0 ? new MissingRecordsError(missing) : error);
  });
}

/**
 * Moves the records under `keys` into one record set aside (with why), so that nothing writes over them, and drops
 * the oldest sessions set aside beyond the few kept. Returns its key.
 */
export async function setAside(keys: readonly string[], problem: string): Promise<string> {
  const records = await readRecords(keys);
  const key = `${ASIDE}${Date.now()}`;
  const aside = await listAside();
  const older = aside.slice(0, Math.max(0, aside.length - (ASIDE_KEPT - 1)));
  await writeRecords({ [key]: { problem, setAsideAt: Date.now(), records } }, [...keys, ...older]);
  return key;
}

/** The keys that start with `prefix`. */
export async function listKeys(prefix: string): Promise<string[]> {
  const keys = await transaction('readonly', (s) =>
    resultOf(s.getAllKeys(IDBKeyRange.bound(prefix, `${prefix}\uffff`))),
  );
  return keys.value as string[];
}

/** The keys of the sessions set aside, oldest first. */
export async function listAside(): Promise<string[]> {
  const keys = await listKeys(ASIDE);
  return keys.sort((a, b) => Number(a.slice(ASIDE.length)) - Number(b.slice(ASIDE.length)));
}

/** A record set aside: why, when, and the records as they were stored. */
export interface AsideRecord {
  readonly problem: string;
  readonly setAsideAt: number;
  readonly records: Readonly<Record<string, unknown>>;
}

export async function readAside(key: string): Promise<AsideRecord | undefined> {
  return (await readRecords([key]))[key] as AsideRecord | undefined;
}

/** Whether a failed write failed because the browser's storage for the site is full. */
export function isStorageFull(error: unknown): boolean {
  const name = (error as { name?: unknown } | null)?.name;
  return name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED';
}
