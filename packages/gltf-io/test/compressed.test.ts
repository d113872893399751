// Compressed files from the wild: a sample compressed here by @gltf-transform/functions imports the same
// skinned positions as the original, within the compression's quantization.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { NodeIO, type Document } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { meshopt } from '@gltf-transform/functions';
import { MeshoptDecoder } from 'meshoptimizer/decoder';
import { MeshoptEncoder } from 'meshoptimizer/encoder';
import { exportGltf, importGltf, posePrimitives, type ImportResult } from '../src/index';
import { ASSETS } from './support/assets';

async function compressWithMeshopt(
  glb: Uint8Array,
  level: 'medium' | 'high',
  edit: (document: Document) => void = () => {},
): Promise<Uint8Array> {
  await Promise.all([MeshoptEncoder.ready, MeshoptDecoder.ready]);
  const io = new NodeIO()
    .registerExtensions(ALL_EXTENSIONS)
    .registerDependencies({ 'meshopt.encoder': MeshoptEncoder, 'meshopt.decoder': MeshoptDecoder });
  const document = await io.readBinary(glb);
  edit(document);
  await document.transform(meshopt({ encoder: MeshoptEncoder, level }));
  return io.writeBinary(document);
}

function jsonOf(glb: Uint8Array): { extensionsUsed?: string[] } {
  const length = new DataView(glb.buffer, glb.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + length)));
}

/** World-space skinned positions of every skinned primitive, rest pose and mid-clip. */
function poses({ document, source }: ImportResult, time: number): number[][] {
  return [null, 0].flatMap((clip) =>
    posePrimitives(document, source, { clip, time }).primitives.map((p) => p.positions),
  );
}

function diagonal(positions: number[]): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

/**
 * meshopt reorders vertices for the GPU cache, so positions are compared as point sets: every vertex has one
 * within `tolerance` on the other side, both ways, and the counts agree.
 */
function expectSamePositions(actual: number[][], expected: number[][], tolerance: number): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((positions, p) => {
    expect(positions.length).toBe(expected[p].length);
    expect(farthestFromNearest(positions, expected[p])).toBeLessThan(tolerance);
    expect(farthestFromNearest(expected[p], positions)).toBeLessThan(tolerance);
  });
}

/** The largest distance from a point of `from` to its nearest point in `to`. */
function farthestFromNearest(from: number[], to: number[]): number {
  let worst = 0;
  for (let i = 0; i < from.length; i += 3) {
    let nearest = Infinity;
    for (let j = 0; j < to.length && nearest > 0; j += 3) {
      nearest = Math.min(
        nearest,
        (from[i] - to[j]) ** 2 + (from[i + 1] - to[j + 1]) ** 2 + (from[i + 2] - to[j + 2]) ** 2,
      );
    }
    worst = Math.max(worst, nearest);
  }
  return Math.sqrt(worst);
}

describe('EXT_meshopt_compression', () => {
  it.each(['medium', 'high'] as const)(
    'CesiumMan compressed at level %s imports the same skinned positions within quantization',
    async (level) => {
      const original = new Uint8Array(readFileSync(`${ASSETS}CesiumMan/glTF-Binary/CesiumMan.glb`));
      const compressed = await compressWithMeshopt(original, level);
      expect(jsonOf(compressed).extensionsUsed).toContain('EXT_meshopt_compression');

      const expected = poses(await importGltf(original), 0.5);
      const imported = await importGltf(compressed);
      const actual = poses(imported, 0.5);
      // 14-bit positions (level medium) or 16-bit with filters (high): well inside a thousandth of the size.
      const tolerance = 1e-3 * diagonal(expected[0]);
      expectSamePositions(actual, expected, tolerance);

      // Export writes the file back compressed as it came, and it reads again the same.
      const exported = await exportGltf(imported.document, imported.source, { format: 'glb' });
      if (exported.format !== 'glb') throw new Error('asked for a GLB');
      expect(jsonOf(exported.glb).extensionsUsed).toContain('EXT_meshopt_compression');
      expectSamePositions(poses(await importGltf(exported.glb), 0.5), expected, tolerance);
    },
  );
});

describe('broken EXT_meshopt_compression files', () => {
  /** CesiumMan compressed, its JSON edited, written back into the GLB. */
  async function brokenMeshopt(edit: (json: any) => void): Promise<Uint8Array> {
    const glb = await compressWithMeshopt(
      new Uint8Array(readFileSync(`${ASSETS}CesiumMan/glTF-Binary/CesiumMan.glb`)),
      'medium',
    );
    const view = new DataView(glb.buffer, glb.byteOffset);
    const length = view.getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + length)));
    edit(json);
    const text = new TextEncoder().encode(JSON.stringify(json));
    const padded = Math.ceil(text.length / 4) * 4;
    const rest = glb.subarray(20 + length);
    const out = new Uint8Array(20 + padded + rest.length).fill(0x20, 20, 20 + padded);
    out.set(glb.subarray(0, 20));
    out.set(text, 20);
    out.set(rest, 20 + padded);
    new DataView(out.buffer).setUint32(8, out.length, true);
    new DataView(out.buffer).setUint32(12, padded, true);
    return out;
  }
  const compressedView = (json: any) => json.bufferViews.findIndex((v: any) => v.extensions?.EXT_meshopt_compression);

  it('a compressed view that decodes to more bytes than the view holds', async () => {
    const glb = await brokenMeshopt(
      (json) => (json.bufferViews[compressedView(json)].extensions.EXT_meshopt_compression.count += 1),
    );
    await expect(importGltf(glb)).rejects.toThrow(
      /^bufferViews\[\d+\]\.extensions\.EXT_meshopt_compression: decodes \d+ × \d+ bytes, but bufferViews\[\d+\] is \d+ bytes$/,
    );
  });

  it('compressed bytes past the end of their buffer', async () => {
    const glb = await brokenMeshopt(
      (json) => (json.bufferViews[compressedView(json)].extensions.EXT_meshopt_compression.byteOffset = 1e9),
    );
    await expect(importGltf(glb)).rejects.toThrow(
      /EXT_meshopt_compression: reads \d+ bytes past the end of buffers\[\d+\]/,
    );
  });

  it('a fallback buffer claiming far more decoded bytes than the file can back', async () => {
    const glb = await brokenMeshopt((json) => {
      const v = compressedView(json);
      const ext = json.bufferViews[v].extensions.EXT_meshopt_compression;
      json.buffers[json.bufferViews[v].buffer].byteLength = 2 ** 40;
      ext.count = 2 ** 36;
      json.bufferViews[v].byteLength = ext.count * ext.byteStride;
    });
    await expect(importGltf(glb)).rejects.toThrow(/absurd|far beyond/);
  });

  it('corrupt compressed bytes are a GltfError, not a crash', async () => {
    const glb = await brokenMeshopt((json) => {
      const ext = json.bufferViews[compressedView(json)].extensions.EXT_meshopt_compression;
      ext.byteLength = Math.max(1, ext.byteLength >> 1);
    });
    await expect(importGltf(glb)).rejects.toMatchObject({ name: 'GltfError' });
  });

  it('value checks read the decoded data: a joint index past the skin is refused', async () => {
    const original = new Uint8Array(readFileSync(`${ASSETS}CesiumMan/glTF-Binary/CesiumMan.glb`));
    const glb = await compressWithMeshopt(original, 'medium', (document) => {
      const skin = document.getRoot().listSkins()[0];
      skin.removeJoint(skin.listJoints().at(-1)!);
    });
    await expect(importGltf(glb)).rejects.toThrow(
      /^meshes\[0\]\.primitives\[0\]\.attributes\.JOINTS_0: vertex \d+ names joint \d+ but skins\[0\] has \d+ joints$/,
    );
  });
});
