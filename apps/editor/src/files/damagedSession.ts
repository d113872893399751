// A stored session that failed its check on start: the alert that says so, and its download.
import { editorStore } from '../store/store';
import type { DamagedSession } from './autosave';
import { recordToJson } from './sessionRecord';
import { readAside } from './sessionStorage';
import { downloadBlob } from './download';

/** The records of a session that could not even be set aside, kept here for the download. */
let unsaved: Readonly<Record<string, unknown>> | undefined;

export function showDamagedSession(damaged: DamagedSession): void {
  unsaved = damaged.key === null ? damaged.records : undefined;
  editorStore.getState().setDamagedSession({ problem: damaged.problem, key: damaged.key });
}

/** Downloads the session set aside as JSON (typed arrays as base64), for the user to keep or report. */
export async function downloadDamagedSession(): Promise<void> {
  const notice = editorStore.getState().damagedSession;
  if (!notice) return;
  try {
    const record = notice.key ? await readAside(notice.key) : { problem: notice.problem, records: unsaved };
    if (!record) throw new Error('it is no longer in the browser storage');
    const name = `bonework-autosave-set-aside-${new Date().toISOString().slice(0, 19).replace(/[:T]/g, '-')}.json`;
    downloadBlob(name, recordToJson(record), 'application/json');
    editorStore.getState().setStatus(`Downloaded the session set aside (${name})`);
  } catch (error) {
    editorStore.getState().showError(`Could not download the session set aside: ${(error as Error).message}`);
  }
}
