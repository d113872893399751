import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { isGltfError } from '@bonework/gltf-io';
import {
  exportFiles,
  importErrorMessage,
  importFileSet,
  modelFileOf,
  NoModelError,
  noModelAmong,
  otherModelFiles,
} from '../src/files/gltfFiles';
import { openFiles } from '../src/files/fileActions';
import { editorStore } from '../src/store/store';
import { makeRig } from './fixtures';
import { ERROR_HINTS, NO_MODEL_HINT, warningTexts } from '../src/files/messages';
import { documentNameOf, type FileSet } from '../src/model/fileSet';

const ASSETS = fileURLToPath(new URL('../../../../shared/assets/gltf/', import.meta.url));
const file = (path: string) => ({
  name: path.replace(/^.*\//, ''),
  bytes: new Uint8Array(readFileSync(ASSETS + path)),
});

describe('file sets', () => {
  it('names the document after the .glb or .gltf among the files', () => {
    expect(documentNameOf(['CesiumMan_data.bin', 'CesiumMan.gltf', 'img.jpg'])).toBe('CesiumMan');
    expect(documentNameOf(['dir/Fox.glb'])).toBe('Fox');
    expect(documentNameOf([])).toBe('Untitled');
  });

  it('imports a .gltf with its .bin and texture given as separate files', async () => {
    const set: FileSet = {
      name: 'CesiumMan',
      files: [
        file('CesiumMan/glTF/CesiumMan_img0.jpg'),
        file('CesiumMan/glTF/CesiumMan.gltf'),
        file('CesiumMan/glTF/CesiumMan_data.bin'),
      ],
    };
    const { document } = await importFileSet(set);
    expect(document.name).toBe('CesiumMan');
    expect(document.skins[0].joints).toHaveLength(19);
    expect(document.images).toHaveLength(1);
  });

  it('a .gltf without its .bin fails with a GltfError; no model file at all with NoModelError', async () => {
    const error = await importFileSet({ name: 'CesiumMan', files: [file('CesiumMan/glTF/CesiumMan.gltf')] }).catch(
      (e) => e,
    );
    expect(isGltfError(error)).toBe(true);
    await expect(importFileSet({ name: 'x', files: [file('CesiumMan/glTF/CesiumMan_data.bin')] })).rejects.toThrow(
      NoModelError,
    );
  });

  it('exports a self-contained .gltf (data: URIs) that imports again', async () => {
    const set: FileSet = {
      name: 'RiggedSimple',
      files: [file('RiggedSimple/glTF/RiggedSimple.gltf'), file('RiggedSimple/glTF/RiggedSimple0.bin')],
    };
    const { document, source } = await importFileSet(set);
    const { files } = await exportFiles(document, source, 'gltf');
    expect(files.map((f) => f.name)).toEqual(['RiggedSimple.gltf']);
    const json = JSON.parse(new TextDecoder().decode(files[0].bytes));
    expect(json.buffers.every((b: { uri: string }) => b.uri.startsWith('data:application/octet-stream;base64,'))).toBe(
      true,
    );
    const again = await importFileSet({ name: 'RiggedSimple', files });
    expect(again.document.skeleton.bones.map((b) => b.name)).toEqual(document.skeleton.bones.map((b) => b.name));
    expect(Array.from(again.document.meshes[0].primitives[0].positions)).toEqual(
      Array.from(document.meshes[0].primitives[0].positions),
    );
  });

  it('exports a GLB named after the document', async () => {
    const { document, source } = await importFileSet({ name: 'Fox', files: [file('Fox/glTF-Binary/Fox.glb')] });
    const { files } = await exportFiles({ ...document, name: 'My fox: v2' }, source, 'glb');
    expect(files[0].name).toBe('My fox_ v2.glb');
    expect(new TextDecoder().decode(files[0].bytes.subarray(0, 4))).toBe('glTF');
  });
});

describe('messages for files that do not open, or open with warnings', () => {
  it('a .gltf whose texture is missing opens without it, and the warning names the file and what to do', async () => {
    const { document, warnings } = await importFileSet({
      name: 'CesiumMan',
      files: [file('CesiumMan/glTF/CesiumMan.gltf'), file('CesiumMan/glTF/CesiumMan_data.bin')],
    });
    expect(document.skins).toHaveLength(1);
    const shown = warningTexts(warnings);
    expect(shown).toHaveLength(1);
    expect(shown[0]).toMatch(
      /^images\[0\]: file "CesiumMan_img0\.jpg" is missing; .*\. To see the texture, open the model again together with CesiumMan_img0\.jpg\.$/,
    );
  });

  it('keeps the exact cause and adds the hint for its kind of error', async () => {
    const error = await importFileSet({
      name: 'x',
      files: [{ name: 'x.glb', bytes: new TextEncoder().encode('PK\u0003\u0004 not a glb') }],
    }).catch((e) => e);
    expect(isGltfError(error)).toBe(true);
    const shown = await importErrorMessage(error, 'x.glb');
    expect(shown.cause).toBe(`x.glb: ${error.message}`);
    expect(shown.hint).toBe(ERROR_HINTS[error.code as keyof typeof ERROR_HINTS]);
    expect(shown.hint.length).toBeGreaterThan(20);

    const missingBin = await importFileSet({ name: 'CesiumMan', files: [file('CesiumMan/glTF/CesiumMan.gltf')] }).catch(
      (e) => e,
    );
    expect((await importErrorMessage(missingBin, 'CesiumMan.gltf')).hint).toMatch(/together with the files it names/);
    const none = await importFileSet({ name: 'x', files: [file('CesiumMan/glTF/CesiumMan_data.bin')] }).catch((e) => e);
    expect(await importErrorMessage(none, 'x')).toEqual({ cause: none.message, hint: NO_MODEL_HINT });
  });
});

describe('several model files chosen at once', () => {
  it('opens the first .glb (else .gltf) and names the ones left out', () => {
    const bytes = new Uint8Array(0);
    const set: FileSet = { name: 'A', files: ['A.gltf', 'A.bin', 'B.gltf', 'C.glb'].map((name) => ({ name, bytes })) };
    expect(modelFileOf(set)?.name).toBe('C.glb');
    expect(otherModelFiles(set)).toEqual(['A.gltf', 'B.gltf']);
    expect(
      otherModelFiles({
        name: 'A',
        files: [
          { name: 'A.gltf', bytes },
          { name: 'A.bin', bytes },
        ],
      }),
    ).toEqual([]);
  });
});

describe('opening files with no model among them', () => {
  it('is known from the names alone', () => {
    expect(noModelAmong(['notes.txt'])?.message).toBe('No .glb or .gltf file among "notes.txt"');
    expect(noModelAmong(['A.bin', 'A.GLTF'])).toBeNull();
  });

  it('says so without first asking to discard unsaved changes (nothing would be opened)', async () => {
    const store = editorStore;
    store.getState().load(makeRig(), null, null);
    store.getState().run({ label: 'Edit', apply: (s) => ({ ...s, pose: { ...s.pose } }) });
    expect(store.getState().isDirty()).toBe(true);
    const before = store.getState().edit;
    const opened = openFiles([new File(['a note'], 'notes.txt')]);
    expect(store.getState().confirmation).toBeNull();
    expect(await opened).toBe(false);
    expect(store.getState().confirmation).toBeNull();
    expect(store.getState().error).toBe('No .glb or .gltf file among "notes.txt"');
    expect(store.getState().edit).toBe(before);
  });
});
