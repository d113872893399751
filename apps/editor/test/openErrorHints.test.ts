// Issue 13 §4: the hint for a file that names a network URI speaks of the kind of file the user opened.
import { describe, expect, it } from 'vitest';
import { importFileSet, importErrorMessage } from '../src/files/gltfFiles';

/** A minimal glTF whose one buffer is on the web. */
const json = {
  asset: { version: '2.0' },
  buffers: [{ uri: 'https://example.com/model.bin', byteLength: 12 }],
};

/** A GLB around `json` (no BIN chunk). */
function glbOf(value: unknown): Uint8Array {
  const text = new TextEncoder().encode(JSON.stringify(value));
  const padded = (text.length + 3) & ~3;
  const out = new Uint8Array(20 + padded).fill(0x20, 20);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, out.length, true);
  view.setUint32(12, padded, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(text, 20);
  return out;
}

describe('a network URI', () => {
  it('in a .glb: the hint speaks of the .glb, not of a .gltf and files beside it', async () => {
    const error = await importFileSet({ name: 'web', files: [{ name: 'web.glb', bytes: glbOf(json) }] }).catch(
      (e: unknown) => e,
    );
    expect((error as { code?: string }).code).toBe('network-uri');
    const { cause, hint } = await importErrorMessage(error, 'web.glb');
    expect(cause).toMatch(/^web\.glb: buffers\[0\]/);
    expect(hint).toMatch(/\.glb/);
    expect(hint).not.toMatch(/\.gltf/);
  });

  it('in a .gltf: the hint says to save the file next to the .gltf', async () => {
    const bytes = new TextEncoder().encode(JSON.stringify(json));
    const error = await importFileSet({ name: 'web', files: [{ name: 'web.gltf', bytes }] }).catch((e: unknown) => e);
    expect((error as { code?: string }).code).toBe('network-uri');
    const { hint } = await importErrorMessage(error, 'web.gltf');
    expect(hint).toMatch(/next to the \.gltf/);
  });
});
