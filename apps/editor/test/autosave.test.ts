// The autosave's writes: all or nothing, and a failed one (storage full) is reported and tried again until it works.
import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { loadSession, RETRY_MS, saveSession, startAutosave, type SaveOutcome } from '../src/files/autosave';
import { readRecords, writeRecords } from '../src/files/sessionStorage';
import { editStateOf, emptyDocument } from '../src/model/editState';
import type { FileSet } from '../src/model/fileSet';
import { createEditorStore } from '../src/store/store';
import { renameBoneCommand } from '../src/commands/boneCommands';
import { makeRig } from './fixtures';

const files = (name: string): FileSet => ({ name, files: [{ name: `${name}.glb`, bytes: Uint8Array.of(1, 2, 3) }] });

/** Makes IndexedDB refuse the puts `refuse` picks, as a full quota does. */
function refusePuts(refuse: (key: unknown) => boolean): () => void {
  const put = IDBObjectStore.prototype.put;
  IDBObjectStore.prototype.put = function (this: IDBObjectStore, value: unknown, key?: IDBValidKey) {
    if (refuse(key)) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    return put.call(this, value, key);
  };
  return () => (IDBObjectStore.prototype.put = put);
}

describe('autosave writes', () => {
  let restore = () => {};
  afterEach(() => {
    restore();
    vi.unstubAllGlobals();
  });

  it('write the document and its files together or not at all', async () => {
    await saveSession({ edit: editStateOf(makeRig()), origin: files('A'), lastOpened: files('A'), dirty: false });
    restore = refusePuts((key) => key === 'document');
    const failed = saveSession({
      edit: editStateOf(emptyDocument('B')),
      origin: files('B'),
      lastOpened: files('B'),
      dirty: true,
    });
    await expect(failed).rejects.toMatchObject({ name: 'QuotaExceededError' });
    restore();
    // The files put before the refused document put was not committed: the session is still A, whole.
    const { session } = await loadSession();
    expect(session?.edit.rig.name).toBe('Fixture');
    expect(session?.origin?.name).toBe('A');
  });

  it('report storage full, and try again without another edit until a write succeeds', async () => {
    vi.stubGlobal('window', { addEventListener() {}, removeEventListener() {} });
    await writeRecords({}, ['document', 'files']);
    const store = createEditorStore();
    store.getState().load(makeRig(), null, files('Fixture'));
    const outcomes: SaveOutcome[] = [];
    const autosave = startAutosave(store, (o) => outcomes.push(o));
    restore = refusePuts(() => true);
    store.getState().run(renameBoneCommand('Hip', 'Pelvis'));
    await autosave.flush();
    expect(outcomes).toEqual([{ ok: false, full: true, message: 'QuotaExceededError: The quota has been exceeded.' }]);
    expect((await readRecords(['document'])).document).toBeUndefined();

    restore(); // space is back
    await new Promise((r) => setTimeout(r, RETRY_MS + 500));
    await autosave.flush();
    autosave.stop();
    expect(outcomes.slice(1)).toEqual([{ ok: true, at: expect.any(Number) }]);
    const { session } = await loadSession();
    expect(session?.edit.rig.skeleton.bones.map((b) => b.name)).toContain('Pelvis');
    // The files were written with it, though their first write had failed.
    expect(session?.origin?.name).toBe('Fixture');
  });
});
