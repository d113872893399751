// Open → export → open keeps what Bonework does not edit (issue 21 §3): the parts glTF-Transform's reader
// and writer default, and the file's influence count; three generations of `rig convert` settle after the first.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { exportGltf, importGltf, posePrimitives, type ExportResult } from '../src/index';
import { runRig } from '../src/cli/rig';
import { readJson, sampleFiles } from './support/assets';
import { accessor, buildGlb, triangle } from './support/build';

const work = mkdtempSync(join(tmpdir(), 'bonework-round-trip-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

type Json = { [key: string]: any };

/** The JSON chunk of an exported GLB. */
function jsonOf(result: ExportResult): Json {
  if (result.format !== 'glb') throw new Error('expected a GLB');
  const view = new DataView(result.glb.buffer, result.glb.byteOffset);
  return JSON.parse(new TextDecoder().decode(result.glb.subarray(20, 20 + view.getUint32(12, true))));
}

/** Export as read, or after `edit`, and return the written JSON. */
async function roundTrip(json: Json, edit = (doc: Awaited<ReturnType<typeof importGltf>>['document']) => doc) {
  const { document, source } = await importGltf({ json });
  return jsonOf(await exportGltf(edit(document), source, { format: 'glb' }));
}

const base64 = (bytes: ArrayLike<number>, Type: Float32ArrayConstructor | Uint8ArrayConstructor) =>
  Buffer.from(new Uint8Array(new Type(Array.from(bytes)).buffer)).toString('base64');

/** A .gltf with one triangle (accessor 0) and its POSITION deltas (accessor 1), plus `more`. */
function triangleFile(more: Json = {}, mesh: Json = {}): Json {
  const data = base64([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1], Float32Array);
  const position = { bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] };
  return {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ name: 'tri', mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }], ...mesh }],
    buffers: [{ byteLength: 72, uri: `data:application/octet-stream;base64,${data}` }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: 36 },
      { buffer: 0, byteOffset: 36, byteLength: 36 },
    ],
    accessors: [position, { ...position, bufferView: 1, min: [0, 0, 1], max: [0, 0, 1] }],
    ...more,
  };
}

describe('round trip keeps what the model does not carry', () => {
  it('keeps a perspective camera without zfar infinite (no zfar: 100 appears), and a finite one as it was', async () => {
    const cameras = [
      { type: 'perspective', perspective: { yfov: 0.8, znear: 0.05 } },
      { type: 'perspective', perspective: { yfov: 0.6, znear: 0.1, zfar: 250, aspectRatio: 1.5 } },
    ];
    const file = triangleFile({ cameras });
    file.nodes.push({ name: 'eye', camera: 0 }, { name: 'far eye', camera: 1 });
    file.scenes[0].nodes.push(1, 2);
    const out = await roundTrip(file);
    expect(out.cameras).toEqual(cameras);
    // And after an edit that copies the Document (the editor's export), and a second generation.
    const renamed = await roundTrip(file, (doc) => ({ ...doc, name: 'renamed' }));
    expect(renamed.cameras).toEqual(cameras);
    const first = await importGltf({ json: file });
    const glb = (await exportGltf(first.document, first.source)) as { glb: Uint8Array };
    const second = await importGltf(glb.glb);
    expect(jsonOf(await exportGltf(second.document, second.source)).cameras).toEqual(cameras);
  });

  it('keeps textures[i].name and extras (glTF-Transform rebuilds texture objects from image + sampler)', async () => {
    const png = 'iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==';
    const file = triangleFile({
      images: [{ uri: `data:image/png;base64,${png}` }],
      samplers: [{ magFilter: 9729 }],
      textures: [{ source: 0, sampler: 0, name: 'albedo', extras: { painter: 'kept', layers: [1, 2] } }],
      materials: [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }],
    });
    file.meshes[0].primitives[0].material = 0;
    const out = await roundTrip(file);
    expect(out.textures).toEqual([
      { source: 0, sampler: 0, name: 'albedo', extras: { painter: 'kept', layers: [1, 2] } },
    ]);
    const copied = await roundTrip(file, (doc) => ({ ...doc, name: 'renamed' }));
    expect(copied.textures[0].extras).toEqual({ painter: 'kept', layers: [1, 2] });
  });

  it('writes no invented morph target names when the file has none, and keeps the ones it has', async () => {
    const morph = (extras?: Json) => {
      const file = triangleFile({}, { weights: [0.5, 0], ...(extras ? { extras } : {}) });
      file.meshes[0].primitives[0].targets = [{ POSITION: 1 }, { POSITION: 1 }];
      return file;
    };
    const unnamed = await roundTrip(morph());
    expect(unnamed.meshes[0].extras).toBeUndefined();
    const other = await roundTrip(morph({ author: 'x' }));
    expect(other.meshes[0].extras).toEqual({ author: 'x' });
    const named = await roundTrip(morph({ targetNames: ['smile', 'frown'] }));
    expect(named.meshes[0].extras).toEqual({ targetNames: ['smile', 'frown'] });
    // A primitive the editor replaced (new geometry) is rewritten with new targets: the names stay.
    const edited = await roundTrip(morph({ targetNames: ['smile', 'frown'] }), (doc) => ({
      ...doc,
      meshes: doc.meshes.map((mesh) => ({
        ...mesh,
        primitives: mesh.primitives.map((p) => ({ ...p, positions: p.positions.map((v) => v * 2) })),
      })),
    }));
    expect(edited.meshes[0].extras).toEqual({ targetNames: ['smile', 'frown'] });
    expect(edited.meshes[0].primitives[0].targets).toHaveLength(2);
  });

  it('keeps node transforms and material factors a float step away from the default', async () => {
    const file = triangleFile({ materials: [{ pbrMetallicRoughness: { baseColorFactor: [1, 1, 0.999999, 1] } }] });
    file.nodes[0] = { ...file.nodes[0], translation: [4e-6, 0, 0], scale: [1, 0.99999988079071, 1] };
    file.meshes[0].primitives[0].material = 0;
    const out = await roundTrip(file);
    expect(out.nodes[0].translation).toEqual([4e-6, 0, 0]);
    expect(out.nodes[0].scale).toEqual([1, 0.99999988079071, 1]);
    expect(out.materials[0].pbrMetallicRoughness.baseColorFactor).toEqual([1, 1, 0.999999, 1]);
  });
});

/** A skinned triangle whose first vertex has 8 influences (JOINTS_1/WEIGHTS_1). */
function eightInfluences(): Promise<Uint8Array> {
  return buildGlb((doc) => {
    const root = doc.createNode('root');
    const joints = Array.from({ length: 8 }, (_, i) => doc.createNode(`j${i}`).setTranslation([i * 0.1, 0, 0]));
    joints.forEach((joint) => root.addChild(joint));
    const skin = doc.createSkin().setSkeleton(root);
    joints.forEach((joint) => skin.addJoint(joint));
    const w0 = new Float32Array([0.2, 0.2, 0.15, 0.15, 1, 0, 0, 0, 1, 0, 0, 0]);
    const w1 = new Float32Array([0.1, 0.1, 0.05, 0.05, 0, 0, 0, 0, 0, 0, 0, 0]);
    const prim = triangle(doc)
      .setAttribute('JOINTS_0', accessor(doc, 'VEC4', new Uint8Array([0, 1, 2, 3, 4, 0, 0, 0, 5, 0, 0, 0])))
      .setAttribute('WEIGHTS_0', accessor(doc, 'VEC4', w0))
      .setAttribute('JOINTS_1', accessor(doc, 'VEC4', new Uint8Array([4, 5, 6, 7, 0, 0, 0, 0, 0, 0, 0, 0])))
      .setAttribute('WEIGHTS_1', accessor(doc, 'VEC4', w1));
    const mesh = doc.createNode('mesh').setMesh(doc.createMesh().addPrimitive(prim)).setSkin(skin);
    doc.createScene().addChild(root).addChild(mesh);
  });
}

describe('influences: a file keeps its count unless a limit is asked for', () => {
  it('keeps 8 influences through the editor export (exportGltf defaults), also after a weight edit', async () => {
    const { document, source } = await importGltf(await eightInfluences());
    const skin = document.meshes[0].primitives[0].skin!;
    expect(skin.influences).toBe(8);
    const plain = await exportGltf(document, source);
    expect(plain.warnings).toEqual([]);
    expect((await importGltf((plain as { glb: Uint8Array }).glb)).document.meshes[0].primitives[0].skin).toEqual(skin);
    // A painted primitive (new weight arrays) is written again: still 8.
    const painted = { ...skin, weights: skin.weights.slice() };
    const edited = {
      ...document,
      meshes: [{ ...document.meshes[0], primitives: [{ ...document.meshes[0].primitives[0], skin: painted }] }],
    };
    const out = await exportGltf(edited, source);
    expect(Object.keys(jsonOf(out).meshes[0].primitives[0].attributes)).toContain('WEIGHTS_1');
    expect((await importGltf((out as { glb: Uint8Array }).glb)).document.meshes[0].primitives[0].skin).toEqual(skin);
  });

  it('rig convert keeps 8 by default and limits to 4 only with --max-influences 4', async () => {
    const input = join(work, 'eight.glb');
    const { writeFileSync } = await import('node:fs');
    writeFileSync(input, await eightInfluences());
    const run = async (...argv: string[]) => {
      const err: string[] = [];
      expect(await runRig(argv, { out: () => {}, err: (t) => err.push(t) })).toBe(0);
      return err.join('\n');
    };
    expect(await run('convert', input, join(work, 'kept.glb'))).toBe('');
    expect(Object.keys(readJson(join(work, 'kept.glb')).meshes[0].primitives[0].attributes)).toContain('JOINTS_1');
    expect(await run('convert', input, join(work, 'four.glb'), '--max-influences', '4')).toMatch(/limited to 4/);
    expect(Object.keys(readJson(join(work, 'four.glb')).meshes[0].primitives[0].attributes)).not.toContain('JOINTS_1');
  });
});

describe('a Blender export with all influences (scripts/blender/eight-influences.py)', () => {
  const blenderFile = fileURLToPath(new URL('./fixtures/blender/eight-influences.glb', import.meta.url));
  /** Posed world positions of the first clip at its middle, and the rest pose's bounding-box diagonal. */
  const posed = async (path: string) => {
    const { document, source } = await importGltf(readFileSync(path));
    const positions = posePrimitives(document, source, { time: 0.5 }).primitives[0].positions;
    const rest = posePrimitives(document, source, { clip: null }).primitives[0].positions;
    return { positions, diagonal: diagonalOf(rest), influences: document.meshes[0].primitives[0].skin!.influences };
  };

  it('poses the same after rig convert (all 8 kept); a limit of 4 would change the deformation', async () => {
    const original = await posed(blenderFile);
    expect(original.influences).toBe(8);
    for (const [name, extra, same] of [
      ['kept', [], true],
      ['limited', ['--max-influences', '4'], false],
    ] as const) {
      const out = join(work, `blender-${name}.glb`);
      expect(await runRig(['convert', blenderFile, out, ...extra], { out: () => {}, err: () => {} })).toBe(0);
      const again = await posed(out);
      const worst = Math.max(...again.positions.map((v, i) => Math.abs(v - original.positions[i])));
      if (same) {
        expect(again.influences).toBe(8);
        expect(worst).toBeLessThan(1e-6 * original.diagonal);
      } else {
        expect(again.influences).toBe(4);
        expect(worst).toBeGreaterThan(1e-4 * original.diagonal);
      }
    }
  });
});

function diagonalOf(positions: readonly number[]): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

describe('three generations of rig convert', () => {
  const chunk = (path: string) => {
    const bytes = readFileSync(path);
    return bytes.subarray(20, 20 + bytes.readUInt32LE(12)).toString('utf8');
  };
  it.each(sampleFiles().map((f) => [`${f.model} ${f.variant}`, f.path]))(
    '%s: the second and third give the same JSON chunk and size',
    async (label, path) => {
      const outputs: string[] = [];
      let input = path;
      for (let generation = 1; generation <= 3; generation++) {
        const out = join(work, `${label.replace(/\W+/g, '_')}_${generation}.glb`);
        const err: string[] = [];
        expect(await runRig(['convert', input, out], { out: () => {}, err: (t) => err.push(t) }), err.join()).toBe(0);
        outputs.push(out);
        input = out;
      }
      const [first, second, third] = outputs;
      expect(chunk(third)).toBe(chunk(second));
      expect(readFileSync(third).length).toBe(readFileSync(second).length);
      expect(readFileSync(second).length).toBeLessThanOrEqual(readFileSync(first).length);
      // What the first generation changed against the file is structure, not content.
      expect(readJson(first).nodes?.length ?? 0).toBe(readJson(path).nodes?.length ?? 0);
    },
  );
});
