// The multi-file open: a URI in the .gltf may only name one of the files the user chose, never a path out of
// the folder (a chosen file with the same name does not count), and the message says what to do.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { isGltfError } from '@bonework/gltf-io';
import { importErrorMessage, importFileSet } from '../src/files/gltfFiles';

const DIR = fileURLToPath(new URL('../../../../shared/assets/gltf/CesiumMan/glTF/', import.meta.url));
const chosen = (name: string) => ({ name, bytes: new Uint8Array(readFileSync(DIR + name)) });

/** CesiumMan.gltf with its buffer URI replaced, opened with the .bin and the texture beside it. */
function cesiumManNaming(uri: string) {
  const json = JSON.parse(readFileSync(DIR + 'CesiumMan.gltf', 'utf8'));
  json.buffers[0].uri = uri;
  return {
    name: 'CesiumMan',
    files: [
      { name: 'CesiumMan.gltf', bytes: new TextEncoder().encode(JSON.stringify(json)) },
      chosen('CesiumMan_data.bin'),
      chosen('CesiumMan_img0.jpg'),
    ],
  };
}

describe('opening a .gltf with its files', () => {
  it('refuses a buffer URI that climbs out of the folder, naming it, with a hint', async () => {
    for (const uri of ['../CesiumMan_data.bin', '%2e%2e/CesiumMan_data.bin', 'x/../../CesiumMan_data.bin']) {
      const error = await importFileSet(cesiumManNaming(uri)).catch((e) => e);
      expect(isGltfError(error), uri).toBe(true);
      expect(error.code).toBe('outside-folder');
      expect(error.message).toContain(uri);
      const shown = await importErrorMessage(error, 'CesiumMan.gltf');
      expect(shown.hint).toMatch(/outside its own folder/);
    }
  });

  it('opens one that stays inside, however it is spelled', async () => {
    const { document } = await importFileSet(cesiumManNaming('./x/../CesiumMan_data.bin'));
    expect(document.skins[0].joints).toHaveLength(19);
  });
});
