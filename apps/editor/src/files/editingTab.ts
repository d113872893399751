// One tab edits at a time. Every tab of the app shares one autosave; two tabs writing it in turn would each
// overwrite the other's work without a word. The tab that edits holds a Web Lock; another tab asks it over a
// BroadcastChannel to write what it has and let go, and steals the lock only if it does not answer.

const NAME = 'bonework-editing';

export interface EditingLock {
  /** Lets go of the lock (once everything is written). */
  release(): void;
}

/**
 * Asks to be the tab that edits: resolves the lock, or null when another tab keeps it for `waitMs`.
 * `steal` takes it whatever the holder does. `onLost` is called if another tab steals it later.
 * Without Web Locks (an insecure origin, an old browser) every tab edits, as before.
 */
export async function claimEditing(options: {
  waitMs: number;
  steal?: boolean;
  onLost(): void;
}): Promise<EditingLock | null> {
  const locks = typeof navigator !== 'undefined' ? navigator.locks : undefined;
  if (!locks) return { release() {} };
  // A free lock is taken at once, whatever the load (no timer races it); only a held one is waited for.
  if (options.steal) return request(locks, { steal: true }, options.onLost);
  const lock = await request(locks, { ifAvailable: true }, options.onLost);
  if (lock || options.waitMs <= 0) return lock;
  return request(locks, { signal: AbortSignal.timeout(options.waitMs) }, options.onLost);
}

function request(locks: LockManager, options: LockOptions, onLost: () => void): Promise<EditingLock | null> {
  return new Promise((resolve) => {
    let held = false;
    locks
      .request(NAME, options, (lock) => {
        if (!lock) return resolve(null);
        held = true;
        return new Promise<void>((release) => resolve({ release }));
      })
      .catch(() => {
        if (held)
          onLost(); // stolen by another tab
        else resolve(null); // timed out
      });
  });
}

const channel = typeof BroadcastChannel !== 'undefined' ? new BroadcastChannel(NAME) : null;

/** Asks the tab that edits to write everything and let go. */
export function askToLetGo(): void {
  channel?.postMessage({ type: 'let-go' });
}

/** Calls `handler` when another tab asks this one to let go. */
export function onAskedToLetGo(handler: () => void): () => void {
  const listener = (e: MessageEvent) => {
    if ((e.data as { type?: unknown } | null)?.type === 'let-go') handler();
  };
  channel?.addEventListener('message', listener);
  return () => channel?.removeEventListener('message', listener);
}
