// A .gltf whose texture file is missing or broken still opens: the texture is left out, with a warning naming it.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { exportGltf, GltfError, importGltf, validateWithKhronos } from '../src/index';
import { convertDocument } from '../src/import/convert';
import { checkInput, documentOf } from '../src/read';
import { preflight } from '../src/preflight';
import { ASSETS } from './support/assets';

const GLTF = join(ASSETS, 'CesiumMan/glTF/CesiumMan.gltf');
const IMAGE = 'CesiumMan_img0.jpg';

function cesiumMan(edit: (files: Map<string, Uint8Array>) => void) {
  const files = new Map<string, Uint8Array>();
  for (const name of ['CesiumMan_data.bin', IMAGE])
    files.set(name, new Uint8Array(readFileSync(join(dirname(GLTF), name))));
  edit(files);
  return { json: readFileSync(GLTF, 'utf8'), resources: files };
}

describe('a missing texture file', () => {
  const input = cesiumMan((files) => files.delete(IMAGE));

  it('imports the model without it and warns, naming the file', async () => {
    const { document, warnings } = await importGltf(input);
    expect(document.skins.length).toBe(1);
    expect(document.meshes[0].primitives[0].vertexCount).toBeGreaterThan(0);
    expect(document.images[0].data.length).toBe(0);
    expect(warnings).toContain(
      `images[0]: file "${IMAGE}" is missing; the model is shown without this texture and exported without it`,
    );
  });

  it('reads the same through glTF-Transform as directly', async () => {
    const direct = await importGltf(input);
    const viaTransform = convertDocument(await documentOf(checkInput(input)), 'model');
    expect(viaTransform.document.images).toEqual(direct.document.images);
    expect(viaTransform.document.materials).toEqual(direct.document.materials);
  });

  it('exports a valid file that leaves the image out', async () => {
    const { document, source } = await importGltf(input);
    const result = await exportGltf(document, source, { format: 'glb' });
    expect(result.warnings.some((w) => /has no data \(its file was missing\); left out/.test(w))).toBe(true);
    const glb = (result as { glb: Uint8Array }).glb;
    const report = await validateWithKhronos(glb);
    expect(report.errors).toBe(0);
    const back = await importGltf(glb);
    expect(back.document.images).toEqual([]);
    expect(back.document.materials[0].baseColorTexture).toBe(-1);
  });

  it('is still an error for a missing .bin, and for the strict preflight', () => {
    expect(() => checkInput(cesiumMan((files) => files.delete('CesiumMan_data.bin')))).toThrow(GltfError);
    expect(() => preflight({ json: JSON.parse(input.json), resources: input.resources })).toThrow(
      /images\[0\]\.uri: external file "CesiumMan_img0\.jpg" is missing/,
    );
  });
});

/** A GLB of CesiumMan whose BIN chunk holds the buffer but whose image stays an external file. */
function cesiumManGlbWithExternalImage(): Uint8Array {
  const json = JSON.parse(readFileSync(GLTF, 'utf8'));
  const bin = new Uint8Array(readFileSync(join(dirname(GLTF), 'CesiumMan_data.bin')));
  delete json.buffers[0].uri;
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = Math.ceil(text.length / 4) * 4,
    binLength = Math.ceil(bin.length / 4) * 4;
  const glb = new Uint8Array(12 + 8 + jsonLength + 8 + binLength);
  const view = new DataView(glb.buffer);
  view.setUint32(0, 0x46546c67, true); // "glTF"
  view.setUint32(4, 2, true);
  view.setUint32(8, glb.length, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true); // "JSON"
  glb.fill(0x20, 20, 20 + jsonLength);
  glb.set(text, 20);
  view.setUint32(20 + jsonLength, binLength, true);
  view.setUint32(24 + jsonLength, 0x004e4942, true); // "BIN"
  glb.set(bin, 28 + jsonLength);
  return glb;
}

describe('a GLB whose texture is an external file that was not given', () => {
  it('imports without the texture and warns, as a .gltf does', async () => {
    const { document, warnings } = await importGltf(cesiumManGlbWithExternalImage());
    expect(document.skins.length).toBe(1);
    expect(document.images[0].data.length).toBe(0);
    expect(warnings).toContain(
      `images[0]: file "${IMAGE}" is missing; the model is shown without this texture and exported without it`,
    );
  });
});

describe('a texture whose bytes are not an image', () => {
  it('imports, and warns without showing its bytes', async () => {
    const input = cesiumMan((files) => files.set(IMAGE, new TextEncoder().encode('<html>Not found</html>')));
    const { document, warnings } = await importGltf(input);
    expect(document.images.length).toBe(1);
    expect(warnings).toContain(
      'images[0]: is not a JPEG image (22 bytes without its signature); the model is shown without this texture',
    );
  });

  it('says nothing about a good texture', async () => {
    const { warnings } = await importGltf(cesiumMan(() => undefined));
    expect(warnings.filter((w) => w.startsWith('images'))).toEqual([]);
  });
});
