// What the import worker sends must survive structured clone, and export must still write into the original file.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { renameBone } from '@bonework/skeleton';
import { exportFiles, importFileSet, sourceOf } from '../src/files/gltfFiles';
import { failureOf, transferablesOf, type SourceMapping } from '../src/files/importProtocol';
import { errorOf } from '../src/files/importInWorker';
import { importErrorMessage } from '../src/files/gltfFiles';
import { isGltfError } from '@bonework/gltf-io';
import type { FileSet } from '../src/model/fileSet';

const ASSETS = fileURLToPath(new URL('../../../../shared/assets/gltf/', import.meta.url));
const file = (path: string) => ({
  name: path.replace(/^.*\//, ''),
  bytes: new Uint8Array(readFileSync(ASSETS + path)),
});

/** The worker's side: import, then the reply as it arrives on the page (arrays moved, not copied). */
async function throughWorker(set: FileSet) {
  // The worker reads its own copy of the files (the page keeps the set), as importInWorker sends it.
  const copy = { name: set.name, files: set.files.map((f) => ({ name: f.name, bytes: f.bytes.slice() })) };
  const { document, source, warnings } = await importFileSet(copy);
  const { nodeOfBone, nodeNames, primitiveOf, channelsOf, animationNames } = source;
  const mapping: SourceMapping = { nodeOfBone, nodeNames, primitiveOf, channelsOf, animationNames };
  const transfer = transferablesOf(document);
  const sent = document.meshes[0].primitives[0].positions;
  const received = structuredClone({ document, mapping, warnings }, { transfer });
  return { ...received, transfer, sent };
}

describe('the import worker reply', () => {
  it('moves every array of the model once (a buffer listed twice would fail the transfer)', async () => {
    const { document, transfer, sent } = await throughWorker({ name: 'Fox', files: [file('Fox/glTF-Binary/Fox.glb')] });
    expect(transfer.length).toBeGreaterThan(5);
    expect(new Set(transfer).size).toBe(transfer.length);
    expect(sent.byteLength).toBe(0); // moved: the worker's copy is gone
    expect(document.meshes[0].primitives[0].positions.length).toBe(3 * document.meshes[0].primitives[0].vertexCount);
    expect(document.clips.length).toBeGreaterThan(0);
  });

  it('rebuilds a source that writes an edit back into the original file, as the direct import does', async () => {
    const set: FileSet = {
      name: 'CesiumMan',
      files: ['CesiumMan.gltf', 'CesiumMan_data.bin', 'CesiumMan_img0.jpg'].map((n) => file(`CesiumMan/glTF/${n}`)),
    };
    const { document, mapping } = await throughWorker(set);
    const source = sourceOf(set, document, mapping);
    const edited = { ...document, skeleton: renameBone(document.skeleton, document.skeleton.bones[1].name, 'Renamed') };
    const ours = await exportFiles(edited, source, 'glb');

    const direct = await importFileSet(set);
    const theirs = await exportFiles(
      {
        ...direct.document,
        skeleton: renameBone(direct.document.skeleton, direct.document.skeleton.bones[1].name, 'Renamed'),
      },
      direct.source,
      'glb',
    );
    expect(ours.warnings).toEqual(theirs.warnings);
    expect(Buffer.from(ours.files[0].bytes).equals(Buffer.from(theirs.files[0].bytes))).toBe(true);
    // Written back, not rebuilt: the texture and material of the file are in it.
    const json = new TextDecoder().decode(
      ours.files[0].bytes.subarray(20, 20 + new DataView(ours.files[0].bytes.buffer).getUint32(12, true)),
    );
    expect(json).toContain('"Renamed"');
    expect(JSON.parse(json).images).toHaveLength(1);
  });

  it('a refused file gives the page the same GltfError: code, path, message and hint', async () => {
    const set: FileSet = { name: 'CesiumMan', files: [file('CesiumMan/glTF/CesiumMan.gltf')] }; // its .bin is missing
    const thrown = await importFileSet(set).catch((e) => e);
    expect(isGltfError(thrown)).toBe(true);
    const received = await errorOf(structuredClone(failureOf(thrown)));
    expect(isGltfError(received)).toBe(true);
    expect(received).toMatchObject({ code: thrown.code, path: thrown.path, message: thrown.message });
    expect(await importErrorMessage(received, 'CesiumMan.gltf')).toEqual(
      await importErrorMessage(thrown, 'CesiumMan.gltf'),
    );
    const other = await errorOf(structuredClone(failureOf(new RangeError('Maximum call stack size exceeded'))));
    expect(other).toMatchObject({ name: 'RangeError', message: 'Maximum call stack size exceeded' });
  });
});
