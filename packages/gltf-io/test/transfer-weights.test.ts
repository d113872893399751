// Issue 19 §2: weight transfer. A Khronos character's mesh is transferred onto a re-triangulated copy of itself
// (every triangle split in four at its edge midpoints) and both are played through the clip by three.js, the
// skinning oracle: the copy must deform within 0.2 % of the character's height of where the original's surface
// goes. Then `rig transfer-weights` through a real process, and its refusals.
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import {
  edits,
  emptyWeights,
  limitInfluences,
  type RigDocument,
  type SkinWeights,
  type Transform,
} from '@bonework/skeleton';
import { exportGltf, validateWithKhronos, type GltfSource } from '../src/index';
import { importGltfFile } from '../src/node';
import { sampleFile } from './support/assets';
import { loadThree, threePose } from './support/three-oracle';

const BIN = fileURLToPath(new URL('../bin/rig.mjs', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'bonework-transfer-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

function rig(...argv: string[]) {
  const run = spawnSync(process.execPath, [BIN, 'transfer-weights', ...argv], { encoding: 'utf8', timeout: 120_000 });
  return { code: run.status, out: run.stdout, err: run.stderr };
}

/** The re-triangulated copy: every triangle split in four; vertex k ≥ n sits at the middle of edges[k − n]. */
function subdivide(positions: Float32Array, indices: Uint32Array) {
  const n = positions.length / 3;
  const edges: [number, number][] = [];
  const middle = new Map<string, number>();
  const mid = (a: number, b: number) => {
    const key = a < b ? `${a},${b}` : `${b},${a}`;
    let m = middle.get(key);
    if (m === undefined) {
      m = n + edges.push([a, b]) - 1;
      middle.set(key, m);
    }
    return m;
  };
  const tris: number[] = [];
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
    const ab = mid(a, b),
      bc = mid(b, c),
      ca = mid(c, a);
    tris.push(a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca);
  }
  const out = new Float32Array(3 * (n + edges.length));
  out.set(positions);
  edges.forEach(([a, b], k) => {
    for (let i = 0; i < 3; i++) out[3 * (n + k) + i] = (positions[3 * a + i] + positions[3 * b + i]) / 2;
  });
  return { positions: out, indices: Uint32Array.from(tris), edges, n };
}

/** The bound mesh of `doc` at rest, in world space, as one surface (its primitives concatenated). */
function restSurface(doc: RigDocument, instance: number) {
  const primitives = edits.restShape(doc, instance);
  const count = primitives.reduce((s, p) => s + p.vertexCount, 0);
  const positions = new Float32Array(3 * count);
  const indices: number[] = [];
  const weights: SkinWeights = {
    influences: 4,
    joints: new Uint16Array(4 * count),
    weights: new Float32Array(4 * count),
  };
  let base = 0;
  for (const p of primitives) {
    positions.set(p.positions, 3 * base);
    if (p.skin?.influences !== 4) throw new Error('the test characters have 4 influences');
    weights.joints.set(p.skin.joints, 4 * base);
    weights.weights.set(p.skin.weights, 4 * base);
    const corners = p.indices ?? Uint32Array.from({ length: p.vertexCount }, (_, i) => i);
    for (const i of corners) indices.push(base + i);
    base += p.vertexCount;
  }
  return { positions, indices: Uint32Array.from(indices), weights };
}

const IDENTITY = { translation: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } as Transform;

/** A file of one unbound mesh, named Copy, on a root node of its own. */
async function writeCopy(path: string, positions: Float32Array, indices: Uint32Array): Promise<void> {
  const doc: RigDocument = {
    name: 'copy',
    skeleton: { bones: [{ name: 'Copy', parent: -1, rest: IDENTITY }] },
    skins: [],
    meshes: [
      {
        name: 'Copy',
        morphWeights: [],
        primitives: [
          {
            vertexCount: positions.length / 3,
            positions,
            normals: null,
            uvs: null,
            indices,
            skin: null,
            morphTargets: [],
            material: -1,
          },
        ],
      },
    ],
    instances: [{ node: 'Copy', mesh: 0, skin: -1, morphWeights: null }],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Copy'] }],
    scene: 0,
  };
  const result = await exportGltf(doc, null, { format: 'glb', basename: 'copy' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  writeFileSync(path, result.glb);
}

/**
 * The closed form the transfer must reproduce: every copy vertex with the original's weights at its point
 * (a corner its own vertex's, an edge's middle the mean of the edge's two), then, as a 4-influence file holds
 * them, the strongest 4 (skin.limitInfluences).
 */
function referenceWeights(source: SkinWeights, copy: ReturnType<typeof subdivide>): SkinWeights {
  const count = copy.positions.length / 3;
  const joints = new Uint16Array(8 * count);
  const weights = new Float32Array(8 * count);
  for (let v = 0; v < count; v++) {
    const merged = new Map<number, number>();
    const corners = v < copy.n ? [v] : copy.edges[v - copy.n];
    for (const c of corners)
      for (let k = 0; k < source.influences; k++) {
        const w = source.weights[source.influences * c + k];
        if (w > 0)
          merged.set(
            source.joints[source.influences * c + k],
            (merged.get(source.joints[source.influences * c + k]) ?? 0) + w / corners.length,
          );
      }
    [...merged].forEach(([j, w], k) => {
      joints[8 * v + k] = j;
      weights[8 * v + k] = w;
    });
  }
  return limitInfluences({ influences: 8, joints, weights }, 4);
}

/** The document with the weights of instance's (one-primitive) mesh replaced. */
function withWeights(doc: RigDocument, instance: number, skin: SkinWeights): RigDocument {
  const m = doc.instances[instance].mesh;
  const meshes = doc.meshes.slice();
  meshes[m] = { ...meshes[m], primitives: [{ ...meshes[m].primitives[0], skin }] };
  return { ...doc, meshes };
}

async function writeGlb(doc: RigDocument, source: GltfSource | null, path: string): Promise<void> {
  const result = await exportGltf(doc, source, { format: 'glb', basename: 'out' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  writeFileSync(path, result.glb);
}

/**
 * Over the first clip, in three.js: the largest distance between the copy as `file` deforms it and as
 * `reference` does (the same rig, the closed-form weights), and between the copy's corners and the original's
 * vertices, as shares of the character's rest height.
 */
async function deviation(file: string, reference: string, sourceVertices: number, copyVertices: number) {
  const [ours, theirs] = [await loadThree(file), await loadThree(reference)];
  const clip = ours.gltf.animations[0];
  expect(clip).toBeDefined();
  let copyWorst = 0,
    cornerWorst = 0,
    height = 0;
  const frames = 24;
  for (let f = 0; f <= frames; f++) {
    const time = (clip.duration * f) / frames;
    const posed = threePose(ours, clip, time);
    const mine = posed.find((p) => p.positions.length === 3 * copyVertices)!;
    const original = posed.find((p) => p.positions.length === 3 * sourceVertices)!;
    const expected = threePose(theirs, theirs.gltf.animations[0], time).find(
      (p) => p.positions.length === 3 * copyVertices,
    )!;
    if (f === 0) {
      const ys = Array.from({ length: sourceVertices }, (_, v) => original.positions[3 * v + 1]);
      height = Math.max(...ys) - Math.min(...ys);
    }
    const d = (a: Float32Array, b: Float32Array, v: number) =>
      Math.hypot(a[3 * v] - b[3 * v], a[3 * v + 1] - b[3 * v + 1], a[3 * v + 2] - b[3 * v + 2]);
    for (let v = 0; v < copyVertices; v++) copyWorst = Math.max(copyWorst, d(mine.positions, expected.positions, v));
    for (let v = 0; v < sourceVertices; v++)
      cornerWorst = Math.max(cornerWorst, d(mine.positions, original.positions, v));
  }
  expect(height).toBeGreaterThan(0);
  return { copy: copyWorst / height, corners: cornerWorst / height };
}

describe('weight transfer onto a re-triangulated copy', { timeout: 240_000 }, () => {
  for (const model of ['CesiumMan', 'RiggedFigure']) {
    it(`${model}: the copy deforms within 0.2 % of the height of the original over the clip`, async () => {
      const { document, source } = await importGltfFile(sampleFile(model).path);
      const from = document.instances.findIndex((i) => i.skin >= 0);
      const surface = restSurface(document, from);
      const copy = subdivide(surface.positions, surface.indices);
      const file = join(work, `${model}-copy.glb`);
      await writeCopy(file, copy.positions, copy.indices);
      const added = edits.addMeshes(document, (await importGltfFile(file)).document);
      const doc = edits.transferWeights(added.doc, from, added.instances[0]);
      const out = join(work, `${model}-transferred.glb`);
      const result = await exportGltf(doc, source, { format: 'glb', basename: `${model}-transferred` });
      if (result.format !== 'glb') throw new Error('expected a GLB');
      writeFileSync(out, result.glb);
      const reference = join(work, `${model}-reference.glb`);
      await writeGlb(withWeights(doc, added.instances[0], referenceWeights(surface.weights, copy)), null, reference);
      const measured = await deviation(out, reference, surface.positions.length / 3, copy.positions.length / 3);
      expect(measured.copy).toBeLessThan(0.002);
      expect(measured.corners).toBeLessThan(0.002);
      // The measure can fail: the copy following one joint rigidly deforms far from the original.
      const rigid = join(work, `${model}-rigid.glb`);
      await writeGlb(withWeights(doc, added.instances[0], emptyWeights(copy.positions.length / 3)), null, rigid);
      expect(
        (await deviation(rigid, reference, surface.positions.length / 3, copy.positions.length / 3)).copy,
      ).toBeGreaterThan(0.01);
    });
  }
});

describe('rig transfer-weights', { timeout: 240_000 }, () => {
  const cesium = sampleFile('CesiumMan').path;

  it("writes SOURCE with TARGET's mesh bound to SOURCE's skeleton, valid for the Khronos validator", async () => {
    const { document } = await importGltfFile(cesium);
    const from = document.instances.findIndex((i) => i.skin >= 0);
    const surface = restSurface(document, from);
    const copy = subdivide(surface.positions, surface.indices);
    const target = join(work, 'cli-copy.glb'),
      out = join(work, 'cli-out.glb');
    await writeCopy(target, copy.positions, copy.indices);
    const run = rig(cesium, target, out);
    expect(run.err).toBe('');
    expect(run.code).toBe(0);
    expect(run.out).toMatch(/transferred weights from ".*" to 1 mesh\(es\), \d+ vertices/);
    const report = await validateWithKhronos(new Uint8Array(readFileSync(out)));
    expect(report.errors, report.messages.join('\n')).toBe(0);
    const written = (await importGltfFile(out)).document;
    const copied = written.instances.find((i) => written.meshes[i.mesh].name === 'Copy')!;
    expect(copied.skin).toBeGreaterThanOrEqual(0);
    expect([...written.skins[copied.skin].joints].sort()).toEqual([...document.skins[0].joints].sort());
    const reference = join(work, 'cli-reference.glb');
    await writeGlb(
      withWeights(written, written.instances.indexOf(copied), referenceWeights(surface.weights, copy)),
      null,
      reference,
    );
    const measured = await deviation(out, reference, surface.positions.length / 3, copy.positions.length / 3);
    expect(measured.copy).toBeLessThan(0.002);
  });

  it('refuses a SOURCE with no bound mesh and a TARGET with no mesh, writing nothing', async () => {
    const unbound = join(work, 'unbound.glb');
    const { document } = await importGltfFile(cesium);
    const surface = restSurface(
      document,
      document.instances.findIndex((i) => i.skin >= 0),
    );
    await writeCopy(unbound, surface.positions, surface.indices);
    const out = join(work, 'never.glb');
    const a = rig(unbound, unbound, out);
    expect(a.code).toBe(1);
    expect(a.err).toMatch(/SOURCE unbound\.glb has no bound mesh/);
    const empty = join(work, 'empty.glb');
    const nothing = await exportGltf(
      { ...document, meshes: [], instances: [], skins: [], materials: [], images: [], clips: [] },
      null,
      { format: 'glb', basename: 'empty' },
    );
    if (nothing.format !== 'glb') throw new Error('expected a GLB');
    writeFileSync(empty, nothing.glb);
    const b = rig(cesium, empty, out);
    expect(b.code).toBe(1);
    expect(b.err).toMatch(/TARGET empty\.glb has no mesh/);
    expect(rig(cesium, join(work, 'missing.glb'), out).code).toBe(1);
    expect(rig(cesium, unbound, out, '--max-angle', 'x').code).toBe(2);
    expect(existsSync(out)).toBe(false);
  });
});
