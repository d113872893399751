// The autosaved session read back: every session the app writes is accepted as it was, every damaged one is
// refused with the field that is wrong, set aside in storage (never overwritten) and downloadable exactly.
import 'fake-indexeddb/auto';
import { describe, expect, it, beforeEach } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { SerializeError } from '@bonework/skeleton';
import { loadSession, saveSession, type SavedSession } from '../src/files/autosave';
import { readSessionRecords, recordFromJson, recordToJson, RECORD_VERSION } from '../src/files/sessionRecord';
import { listAside, readAside, readRecords, writeRecords } from '../src/files/sessionStorage';
import { importFileSet } from '../src/files/gltfFiles';
import { editStateOf, emptyDocument, type EditState } from '../src/model/editState';
import type { FileSet } from '../src/model/fileSet';
import { makeRig } from './fixtures';

const ASSETS = fileURLToPath(new URL('../../../../shared/assets/gltf/', import.meta.url));
const fileSet = (name: string, path: string): FileSet => ({
  name,
  files: [{ name: path.replace(/^.*\//, ''), bytes: new Uint8Array(readFileSync(ASSETS + path)) }],
});

/** The two records as saveSession writes them, through a structured clone as IndexedDB stores them. */
function stored(edit: EditState, origin: FileSet | null = null) {
  return structuredClone({
    document: { version: RECORD_VERSION, edit, dirty: true, savedAt: 1234 },
    files: { origin, lastOpened: origin },
  });
}

/** The document record with `change` applied to its (cloned) edit state. */
function damaged(change: (doc: { version: unknown; edit: any }) => void) {
  const { document, files } = stored({
    rig: makeRig(),
    pose: { Hip: { translation: [0, 1, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
  });
  change(document);
  return { document, files };
}

const problem = (records: { document: unknown; files: unknown }) => {
  try {
    readSessionRecords(records.document, records.files);
  } catch (error) {
    expect(error).toBeInstanceOf(SerializeError);
    return (error as SerializeError).message;
  }
  throw new Error('the record was accepted');
};

describe('reading an autosaved session back', () => {
  const models = [
    ['Fox', 'Fox/glTF-Binary/Fox.glb'],
    ['RiggedFigure', 'RiggedFigure/glTF-Binary/RiggedFigure.glb'],
    ['CesiumMan', 'CesiumMan/glTF-Binary/CesiumMan.glb'],
    ['SimpleMorph', 'SimpleMorph/glTF-Embedded/SimpleMorph.gltf'],
    ['RecursiveSkeletons', 'RecursiveSkeletons/glTF-Binary/RecursiveSkeletons.glb'],
    ['InterpolationTest', 'InterpolationTest/glTF-Binary/InterpolationTest.glb'],
  ] as const;
  it.each(models)('accepts the session of %s as it was saved', async (name, path) => {
    const set = fileSet(name, path);
    const { document } = await importFileSet(set);
    const edit = editStateOf(document);
    const records = stored(edit, set);
    const session = readSessionRecords(records.document, records.files)!;
    expect(session.edit).toEqual(edit);
    expect(session.origin).toEqual(set);
    expect(session.dirty).toBe(true);
    expect(session.savedAt).toBe(1234);
  });

  it('accepts a new empty document and a hand-set pose, and says when there is no session', () => {
    const records = stored({
      rig: emptyDocument(),
      pose: {},
    });
    expect(readSessionRecords(records.document, null)?.edit.rig.name).toBe('Untitled');
    expect(readSessionRecords(damaged(() => {}).document, undefined)?.edit.pose.Hip.translation).toEqual([0, 1, 0]);
    expect(readSessionRecords(undefined, undefined)).toBeNull();
  });

  it('refuses what is not a session, or is one of a newer Bonework, saying so', () => {
    expect(problem({ document: 'hello', files: undefined })).toBe(
      'not a Bonework session: the record is a string ("hello")',
    );
    expect(problem({ document: 'x'.repeat(10_000), files: undefined }).length).toBeLessThan(120);
    expect(problem(damaged((d) => (d.version = RECORD_VERSION + 1)))).toBe(
      `version: written by a newer Bonework (session version ${RECORD_VERSION + 1}; this one reads up to ${RECORD_VERSION})`,
    );
    expect(problem(damaged((d) => (d.version = '1')))).toMatch(/^version: expected an integer/);
  });

  it('names the field of a damaged document', () => {
    const cases: [(d: { edit: any }) => void, RegExp][] = [
      [(d) => (d.edit = null), /^edit: expected an object, got null$/],
      [
        (d) => (d.edit.rig.skeleton.bones[3].parent = 7),
        /^edit\.rig\.skeleton\.bones\[3\]\.parent: expected an integer in -1\.\.2/,
      ],
      [
        (d) => (d.edit.rig.skeleton.bones[2].name = 'Root'),
        /^edit\.rig\.skeleton\.bones\[2\]\.name: "Root" is the name/,
      ],
      [
        (d) => (d.edit.rig.skeleton.bones[1].rest.rotation = [0, 0, 1]),
        /bones\[1\]\.rest\.rotation: expected 4 numbers/,
      ],
      [(d) => (d.edit.rig.skins[0].joints[1] = 'Tail'), /^edit\.rig\.skins\[0\]\.joints\[1\]: "Tail" is not a bone/],
      [
        (d) => (d.edit.rig.skins[0].inverseBindMatrices = new Float32Array(3)),
        /inverseBindMatrices: expected 64 values/,
      ],
      [
        (d) => (d.edit.rig.meshes[0].primitives[0].positions = [0, 1, 2]),
        /primitives\[0\]\.positions: expected a Float32Array/,
      ],
      [
        (d) => (d.edit.rig.meshes[0].primitives[0].indices = Uint32Array.from([0, 1, 99])),
        /indices\[2\]: 99 is not a vertex/,
      ],
      [(d) => (d.edit.rig.meshes[0].primitives[0].skin.influences = 5), /skin\.influences: expected 4 or 8, got 5/],
      [
        (d) => (d.edit.rig.meshes[0].primitives[0].material = 4),
        /primitives\[0\]\.material: expected an integer in -1\.\./,
      ],
      [(d) => (d.edit.rig.instances[0].mesh = 2), /^edit\.rig\.instances\[0\]\.mesh: expected an integer in 0\.\.0/],
      [(d) => delete d.edit.rig.clips, /^edit\.rig\.clips: missing$/],
      [(d) => (d.edit.rig.scene = 3), /^edit\.rig\.scene: expected an integer in -1\.\.0/],
      [(d) => (d.edit.pose.Hip = null), /^edit\.pose\.Hip: expected an object, got null$/],
      [(d) => (d.edit.pose = undefined), /^edit\.pose: expected an object/],
    ];
    for (const [change, expected] of cases) expect(problem(damaged(change))).toMatch(expected);
    const badFiles = damaged(() => {});
    (badFiles.files as any).origin = { name: 'Fox', files: [{ name: 'Fox.glb', bytes: 'abc' }] };
    expect(problem(badFiles)).toBe('files.origin.files[0].bytes: expected a Uint8Array');
  });

  it('writes a record as JSON that reads back exactly, typed arrays included', async () => {
    const { document } = await importFileSet(fileSet('Fox', 'Fox/glTF-Binary/Fox.glb'));
    const record = stored(editStateOf(document));
    const back = recordFromJson(recordToJson(record));
    expect(back).toEqual(record);
    expect((back as typeof record).document.edit.rig.meshes[0].primitives[0].positions).toBeInstanceOf(Float32Array);
    const odd = { records: { document: 'hello', numbers: [NaN, -0, Infinity, -Infinity, 1.5] } };
    expect(recordFromJson(recordToJson(odd))).toEqual(odd);
    expect(Object.is((recordFromJson(recordToJson(odd)) as typeof odd).records.numbers[1], -0)).toBe(true);
  });
});

describe('a damaged session in storage', () => {
  beforeEach(async () => {
    await writeRecords({}, ['document', 'files', ...(await listAside())]);
  });
  const session = (): SavedSession => ({ edit: editStateOf(makeRig()), origin: null, lastOpened: null, dirty: true });

  it('restores a good session as it was saved', async () => {
    await saveSession(session());
    const { session: back, damaged } = await loadSession();
    expect(damaged).toBeNull();
    expect(back?.edit).toEqual(session().edit);
  });

  it('is set aside, not overwritten by the next save, and kept for download exactly as it was', async () => {
    const broken = damaged((d) => (d.edit.rig.skeleton.bones[3].parent = 7));
    await writeRecords(broken);
    const { session: none, damaged: report } = await loadSession();
    expect(none).toBeNull();
    expect(report?.problem).toMatch(/^edit\.rig\.skeleton\.bones\[3\]\.parent: /);
    // The app then starts with another document and autosaves it: the damaged session stays aside.
    await saveSession({ ...session(), edit: editStateOf(emptyDocument('Next')) });
    const aside = await readAside(report!.key!);
    expect(aside?.problem).toBe(report?.problem);
    expect(aside?.records).toEqual(broken);
    expect(recordFromJson(recordToJson(aside))).toEqual(aside);
    // And the next start restores what was saved since, without a word about the damaged one.
    const next = await loadSession();
    expect(next.damaged).toBeNull();
    expect(next.session?.edit.rig.name).toBe('Next');
  });

  it('sets aside a plain string and a record of a newer version alike, keeping the newest three', async () => {
    for (const document of ['hello', { ...stored(editStateOf(makeRig())).document, version: 99 }, 'a', 'b']) {
      await writeRecords({ document });
      const { damaged: report } = await loadSession();
      expect(report?.problem).toMatch(/^(not a Bonework session|version: written by a newer Bonework)/);
      expect((await readRecords(['document'])).document).toBeUndefined();
      await new Promise((r) => setTimeout(r, 2)); // distinct keys (ms)
    }
    const kept = await listAside();
    expect(kept).toHaveLength(3);
    expect((await readAside(kept[2]))?.records.document).toBe('b');
    expect((await readAside(kept[0]))?.records.document).toMatchObject({ version: 99 });
  });
});
