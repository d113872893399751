// Issue 13 §4: what the Khronos validator calls an error is refused with Bonework's own one-line error, not
// imported silently and written out again. The validator is the oracle that each case really is an error.
import { describe, expect, it } from 'vitest';
import { exportGltf, GltfError, importGltf, validateWithKhronos } from '../src/index';
import { open, packGlb, writeComponent, type Opened } from './fixtures/broken/glb';

const RIGGED = 'RiggedSimple/glTF-Binary/RiggedSimple.glb';
// RiggedSimple: accessors[3] and [2] are the POSITION and NORMAL of meshes[0].primitives[0], VEC3 float.
const POSITION = 3;
const NORMAL = 2;

/** Appends bytes to the BIN chunk as a new bufferView and returns its index. */
function appendView(file: Opened, bytes: Uint8Array): number {
  const start = (file.bin!.length + 3) & ~3;
  const bin = new Uint8Array(start + bytes.length);
  bin.set(file.bin!);
  bin.set(bytes, start);
  file.bin = bin;
  file.json.buffers[0].byteLength = bin.length;
  file.json.bufferViews.push({ buffer: 0, byteOffset: start, byteLength: bytes.length });
  return file.json.bufferViews.length - 1;
}

async function refusal(file: Opened): Promise<GltfError> {
  const error = await importGltf(packGlb(file.json, file.bin)).then(
    () => null,
    (e: unknown) => e,
  );
  expect(error).toBeInstanceOf(GltfError);
  const gltfError = error as GltfError;
  expect(gltfError.message).not.toContain('\n');
  expect(gltfError.message.startsWith(`${gltfError.path}: `)).toBe(true);
  return gltfError;
}

async function khronosCodes(file: Opened): Promise<string> {
  const report = await validateWithKhronos(packGlb(file.json, file.bin));
  expect(report.errors).toBeGreaterThan(0);
  return report.messages.join('\n');
}

describe('errors the Khronos validator reports are refused on import', () => {
  it('a NaN position', async () => {
    const file = open(RIGGED);
    writeComponent(file, POSITION, 5, 1, NaN);
    expect(await khronosCodes(file)).toMatch(/^ACCESSOR_INVALID_FLOAT at \/accessors\/3/m);
    const error = await refusal(file);
    expect(error.code).toBe('invalid');
    expect(error.message).toMatch(/^accessors\[3\]: element 5 is NaN \([^)]*NaN[^)]*\); float values must be finite/);
  });

  it('an infinite normal', async () => {
    const file = open(RIGGED);
    writeComponent(file, NORMAL, 2, 0, -Infinity);
    expect(await khronosCodes(file)).toMatch(/^ACCESSOR_INVALID_FLOAT at \/accessors\/2/m);
    const error = await refusal(file);
    expect(error.message).toMatch(/^accessors\[2\]: element 2 is -Infinity \(-Infinity, /);
  });

  it('sparse indices that do not increase', async () => {
    const file = open(RIGGED);
    const indices = appendView(file, new Uint8Array(new Uint16Array([7, 3]).buffer));
    // Both substitutes are vertex 0's position, so the bounds stay true and only the order is wrong.
    const positions = file.json.accessors[POSITION];
    const view = file.json.bufferViews[positions.bufferView];
    const at = (view.byteOffset ?? 0) + positions.byteOffset;
    const vertex0 = file.bin!.slice(at, at + 12);
    const values = appendView(file, new Uint8Array([...vertex0, ...vertex0]));
    positions.sparse = {
      count: 2,
      indices: { bufferView: indices, componentType: 5123 },
      values: { bufferView: values },
    };
    expect(await khronosCodes(file)).toMatch(/^ACCESSOR_SPARSE_INDICES_NON_INCREASING at \/accessors\/3/m);
    const error = await refusal(file);
    expect(error.code).toBe('invalid');
    expect(error.message).toBe(
      'accessors[3].sparse.indices: element 1 is 3, not above element 0 (7); sparse indices must strictly increase',
    );
  });

  it('an all-zero inverse bind matrix', async () => {
    const file = open(RIGGED);
    const ibm = file.json.skins[0].inverseBindMatrices;
    const def = file.json.accessors[ibm];
    const start = (file.json.bufferViews[def.bufferView].byteOffset ?? 0) + (def.byteOffset ?? 0) + 64;
    file.bin!.fill(0, start, start + 64);
    delete def.min;
    delete def.max;
    expect(await khronosCodes(file)).toMatch(/ACCESSOR_INVALID_IBM/);
    const error = await refusal(file);
    expect(error.message).toBe('skins[0].inverseBindMatrices: matrix 1 is all zero, not the inverse of a bind pose');
  });

  it('the unedited sample still imports (no false positive)', async () => {
    const file = open(RIGGED);
    await expect(importGltf(packGlb(file.json, file.bin))).resolves.toBeTruthy();
  });
});

describe('export reports what it cannot keep', () => {
  it('an unknown extension is named when the export drops it; a known one is kept without a word', async () => {
    const file = open(RIGGED);
    file.json.extensionsUsed = ['VENDOR_wobble', 'KHR_materials_emissive_strength'];
    file.json.nodes[2].extensions = { VENDOR_wobble: { amount: 2 } };
    file.json.materials[0].extensions = { KHR_materials_emissive_strength: { emissiveStrength: 2 } };
    const { document, source } = await importGltf(packGlb(file.json, file.bin));
    const result = await exportGltf(document, source, { format: 'gltf' });
    expect(result.warnings).toEqual([
      'extension "VENDOR_wobble" is not one Bonework can read or write; the export leaves it out',
    ]);
    if (result.format !== 'gltf') throw new Error('expected .gltf files');
    const json = JSON.parse(new TextDecoder().decode(result.files.get('model.gltf')));
    expect(json.extensionsUsed).toEqual(['KHR_materials_emissive_strength']);
    expect(JSON.stringify(json)).not.toContain('VENDOR_wobble');
  });
});
