// Issue 3, broken files: each gives a typed GltfError whose message names the part; valid samples pass.
import { describe, expect, it } from 'vitest';
import { GltfError } from '../src/errors';
import { importGltf } from '../src/index';
import { preflight } from '../src/preflight';
import { BROKEN_CASES } from './fixtures/broken/cases';
import { loadSample, sampleNames } from './fixtures/broken/samples';

function errorOf(run: () => unknown): unknown {
  try {
    run();
  } catch (error) {
    return error;
  }
  return undefined;
}

describe('preflight rejects broken files with a typed error naming the part', () => {
  for (const c of BROKEN_CASES) {
    it(c.name, () => {
      const error = errorOf(() => preflight(c.make()));
      expect(error).toBeInstanceOf(GltfError);
      const gltfError = error as GltfError;
      expect(gltfError.code).toBe(c.code);
      expect(gltfError.message).toMatch(c.names);
      expect(gltfError.message).not.toContain('\n');
      expect(gltfError.message.startsWith(gltfError.path + ': ')).toBe(true);
    });
  }
});

describe('preflight accepts every sample model (no false positives)', () => {
  const names = sampleNames();
  it('INDEX.md lists all 25 sample files', () => {
    expect(names.length).toBe(25);
  });
  for (const name of names) {
    it(name, () => {
      const sample = loadSample(name);
      const { json, bin } = preflight(sample.bytes, sample.resources);
      expect((json as { asset: { version: string } }).asset.version).toBe('2.0');
      expect(bin === null).toBe(sample.kind === 'gltf');
    });
  }
  it('also accepts parsed JSON with its resources', () => {
    const sample = loadSample('SimpleSkin/glTF/SimpleSkin.gltf');
    const json = JSON.parse(new TextDecoder().decode(sample.bytes));
    expect(() => preflight({ json, resources: sample.resources })).not.toThrow();
    const lookup = (uri: string) => sample.resources.get(uri);
    expect(() => preflight({ json, resources: lookup })).not.toThrow();
  });
});

describe('importGltf rejects the same broken files with the same GltfError', () => {
  for (const c of BROKEN_CASES) {
    it(c.name, async () => {
      const error = await importGltf(c.make()).then(
        () => undefined,
        (e: unknown) => e,
      );
      expect(error).toBeInstanceOf(GltfError);
      expect((error as GltfError).code).toBe(c.code);
      expect((error as GltfError).message).toMatch(c.names);
    });
  }
});
