// Autosave writes what changed: meshes, images and clips are records of their own, written when they first
// appear; an edit that keeps them rewrites only the small document record, and the session restores exactly.
import 'fake-indexeddb/auto';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { loadSession, saveSession, type SavedSession } from '../src/files/autosave';
import { PART_PREFIX } from '../src/files/sessionParts';
import { RECORD_VERSION } from '../src/files/sessionRecord';
import { listAside, listKeys, readRecords, writeRecords } from '../src/files/sessionStorage';
import { renameBoneIn } from '../src/commands/boneCommands';
import { editStateOf, type EditState } from '../src/model/editState';
import { makeRig } from './fixtures';

/** Bytes of typed arrays in a value (what a put copies of the model's data). */
function typedBytes(value: unknown, seen = new Set<unknown>()): number {
  if (ArrayBuffer.isView(value)) return value.byteLength;
  if (typeof value !== 'object' || value === null || seen.has(value)) return 0;
  seen.add(value);
  return Object.values(value).reduce((n: number, v) => n + typedBytes(v, seen), 0);
}

/** Records every put until `stop()`: key and the typed-array bytes it carried. */
function watchPuts() {
  const puts: { key: unknown; bytes: number }[] = [];
  const put = IDBObjectStore.prototype.put;
  IDBObjectStore.prototype.put = function (this: IDBObjectStore, value: unknown, key?: IDBValidKey) {
    puts.push({ key, bytes: typedBytes(value) });
    return put.call(this, value, key);
  };
  return { puts, stop: () => (IDBObjectStore.prototype.put = put) };
}

const session = (edit: EditState): SavedSession => ({ edit, origin: null, lastOpened: null, dirty: true });

describe('autosave writes what changed', () => {
  let stop = () => {};
  beforeEach(async () => {
    const all = [...(await listKeys('')), ...(await listAside())];
    await writeRecords({}, all);
    await loadSession(); // this tab now knows what storage holds: nothing
  });
  afterEach(() => stop());

  it('a rename rewrites only the document record, without the mesh data; the session restores exactly', async () => {
    const first = editStateOf(makeRig());
    await saveSession(session(first));
    const renamed = renameBoneIn(first, 'Spine', 'Chest');
    const watch = watchPuts();
    stop = watch.stop;
    await saveSession(session(renamed), false); // the files did not change either
    watch.stop();
    // The clips that target the renamed bone are new objects: those, and the document; no mesh, no image.
    const changedClips = renamed.rig.clips.filter((clip, i) => clip !== first.rig.clips[i]);
    expect(renamed.rig.meshes[0]).toBe(first.rig.meshes[0]);
    expect(watch.puts.map((p) => p.key).slice(-1)).toEqual(['document']);
    expect(watch.puts).toHaveLength(changedClips.length + 1);
    const written = watch.puts.reduce((n, p) => n + p.bytes, 0);
    expect(written).toBe(typedBytes(renamed.rig.skins) + typedBytes(changedClips)); // no vertex data
    const { session: back, damaged } = await loadSession();
    expect(damaged).toBeNull();
    expect(back?.edit).toEqual(renamed);
  });

  it('a new mesh object is written once and the one it replaced is deleted', async () => {
    const first = editStateOf(makeRig());
    await saveSession(session(first));
    const before = await listKeys(PART_PREFIX);
    const mesh = first.rig.meshes[0];
    const primitive = mesh.primitives[0];
    const painted: EditState = {
      ...first,
      rig: {
        ...first.rig,
        meshes: [
          {
            ...mesh,
            primitives: [
              { ...primitive, skin: { ...primitive.skin!, weights: primitive.skin!.weights.map((w) => w) } },
            ],
          },
        ],
      },
    };
    const watch = watchPuts();
    stop = watch.stop;
    await saveSession(session(painted), false);
    watch.stop();
    expect(watch.puts.filter((p) => String(p.key).startsWith(PART_PREFIX))).toHaveLength(1);
    const after = await listKeys(PART_PREFIX);
    expect(after).toHaveLength(before.length); // one in, one out
    expect(after.filter((k) => !before.includes(k))).toHaveLength(1);
    expect((await loadSession()).session?.edit).toEqual(painted);
  });

  it('a session whose mesh record is missing is set aside, naming the mesh', async () => {
    await saveSession(session(editStateOf(makeRig())));
    const [part] = await listKeys(PART_PREFIX);
    const document = (await readRecords(['document'])).document as { edit: { rig: { meshes: { $part: string }[] } } };
    const missing = document.edit.rig.meshes[0].$part;
    await writeRecords({}, [missing]);
    const { session: none, damaged } = await loadSession();
    expect(none).toBeNull();
    expect(damaged?.problem).toMatch(/^edit\.rig\.meshes\[0\]: its record "part:/);
    expect(part).toBeDefined();
  });

  it('a part deleted behind its back (another tab) is written again, never referenced while gone', async () => {
    const first = editStateOf(makeRig());
    await saveSession(session(first));
    const document = (await readRecords(['document'])).document as { edit: { rig: { meshes: { $part: string }[] } } };
    await writeRecords({}, [document.edit.rig.meshes[0].$part]); // as a late write of another tab would
    const renamed = renameBoneIn(first, 'Spine', 'Chest');
    await saveSession(session(renamed), false);
    const { session: back, damaged } = await loadSession();
    expect(damaged).toBeNull();
    expect(back?.edit).toEqual(renamed);
  });

  it('still reads a version 1 record that holds everything inline', async () => {
    const edit = editStateOf(makeRig());
    expect(RECORD_VERSION).toBe(2);
    await writeRecords({ document: structuredClone({ version: 1, edit, dirty: false, savedAt: 5 }) });
    expect((await loadSession()).session?.edit).toEqual(edit);
  });
});
