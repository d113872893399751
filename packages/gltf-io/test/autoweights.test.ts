import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { RigDocument, SkinWeights } from '@bonework/skeleton';
import { recomputeSkinWeights } from '../src/autoweights';
import { runRig } from '../src/cli/rig';
import { exportGltf, validateWithKhronos } from '../src/index';
import { importGltfFile, writeExport } from '../src/node';
import { readJson, sampleFile } from './support/assets';

const work = mkdtempSync(join(tmpdir(), 'bonework-autoweights-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

async function rig(...argv: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const code = await runRig(argv, { out: (t) => out.push(t), err: (t) => err.push(t) });
  return { code, out: out.join('\n'), err: err.join('\n') };
}

/** Every primitive of every skinned mesh, in document order. */
function skinnedPrimitives(document: RigDocument) {
  const skinned = new Set(document.instances.filter((i) => i.skin >= 0).map((i) => i.mesh));
  return document.meshes.flatMap((mesh, m) => (skinned.has(m) ? mesh.primitives : []));
}

/** Largest |a - b| over the dense per-vertex joint weights of two skins of the same vertices. */
function weightDifference(a: SkinWeights, b: SkinWeights, jointCount: number): number {
  const n = a.weights.length / a.influences;
  const row = new Float64Array(jointCount);
  let max = 0;
  for (let v = 0; v < n; v++) {
    row.fill(0);
    for (let k = 0; k < a.influences; k++) row[a.joints[v * a.influences + k]] += a.weights[v * a.influences + k];
    for (let k = 0; k < b.influences; k++) row[b.joints[v * b.influences + k]] -= b.weights[v * b.influences + k];
    for (const d of row) max = Math.max(max, Math.abs(d));
  }
  return max;
}

describe.each(['RiggedSimple', 'CesiumMan'])('rig autoweights on %s', (model) => {
  const input = sampleFile(model).path;
  const output = join(work, `${model}.glb`);

  it('writes a valid file with the same nodes, primitives, joints and positions, and new weights', async () => {
    const { code, out, err } = await rig('autoweights', input, output);
    expect(err).toBe('');
    expect(code).toBe(0);
    expect(out).toMatch(/vertices, (\d+) of \1 joints/); // every joint deforms: none is a placement helper

    const report = await validateWithKhronos(new Uint8Array(readFileSync(output)));
    expect(report.errors, report.messages.join('\n')).toBe(0);

    const before = readJson(input),
      after = readJson(output);
    expect(after.nodes.map((n: { name?: string }) => n.name)).toEqual(
      before.nodes.map((n: { name?: string }) => n.name),
    );
    expect(after.skins.map((s: { joints: number[] }) => s.joints)).toEqual(
      before.skins.map((s: { joints: number[] }) => s.joints),
    );
    const vertexCounts = (json: typeof before) =>
      json.meshes.map((m: { primitives: { attributes: { POSITION: number } }[] }) =>
        m.primitives.map((p) => json.accessors[p.attributes.POSITION].count),
      );
    expect(vertexCounts(after)).toEqual(vertexCounts(before));
    for (const mesh of after.meshes)
      for (const p of mesh.primitives) expect(Object.keys(p.attributes)).not.toContain('JOINTS_1');

    const a = await importGltfFile(input),
      b = await importGltfFile(output);
    const [pa, pb] = [skinnedPrimitives(a.document), skinnedPrimitives(b.document)];
    expect(pb.length).toBe(pa.length);
    let changed = 0;
    pa.forEach((p, i) => {
      const q = pb[i];
      expect(q.positions).toEqual(p.positions);
      expect(q.indices).toEqual(p.indices);
      const skin = q.skin!;
      expect(skin.influences).toBe(4);
      const jointCount = b.document.skins[0].joints.length;
      for (let v = 0; v < q.vertexCount; v++) {
        let sum = 0;
        for (let k = 0; k < 4; k++) {
          const w = skin.weights[4 * v + k];
          expect(Number.isFinite(w) && w >= 0).toBe(true);
          if (w > 0) expect(skin.joints[4 * v + k]).toBeLessThan(jointCount);
          sum += w;
        }
        expect(Math.abs(sum - 1)).toBeLessThan(1e-5);
      }
      changed = Math.max(changed, weightDifference(p.skin!, skin, jointCount));
    });
    expect(changed).toBeGreaterThan(1e-3); // recomputed, not copied (the garbled-input test shows they come from the shape)
  });
});

describe('the weights in the file', () => {
  it('are ignored: zeroed or garbled weights give the same result', async () => {
    const input = sampleFile('RiggedSimple').path;
    const { document, source } = await importGltfFile(input);
    // Every vertex fully on the last joint: a valid file whose weights say nothing about the shape.
    const garbled: RigDocument = {
      ...document,
      meshes: document.meshes.map((mesh) => ({
        ...mesh,
        primitives: mesh.primitives.map((p) => {
          if (!p.skin) return p;
          const joints = new Uint16Array(4 * p.vertexCount).fill(document.skins[0].joints.length - 1);
          const weights = new Float32Array(4 * p.vertexCount);
          for (let v = 0; v < p.vertexCount; v++) weights[4 * v] = 1;
          return { ...p, skin: { influences: 4 as const, joints, weights } };
        }),
      })),
    };
    const garbledPath = join(work, 'garbled.glb');
    await writeExport(await exportGltf(garbled, source, { format: 'glb' }), garbledPath);

    const fromOriginal = join(work, 'from-original.glb'),
      fromGarbled = join(work, 'from-garbled.glb');
    expect((await rig('autoweights', input, fromOriginal)).code).toBe(0);
    expect((await rig('autoweights', garbledPath, fromGarbled)).code).toBe(0);
    const a = skinnedPrimitives((await importGltfFile(fromOriginal)).document);
    const b = skinnedPrimitives((await importGltfFile(fromGarbled)).document);
    const g = skinnedPrimitives((await importGltfFile(garbledPath)).document);
    expect(weightDifference(g[0].skin!, a[0].skin!, 2)).toBeGreaterThan(0.5); // the garbled input really differs
    a.forEach((p, i) => {
      expect(b[i].skin!.joints).toEqual(p.skin!.joints);
      expect(b[i].skin!.weights).toEqual(p.skin!.weights);
    });
  });
});

describe('recomputeSkinWeights', () => {
  it("leaves Fox's placement joints at the origin without weight, and weights every other limb", async () => {
    const { document } = await importGltfFile(sampleFile('Fox').path);
    const result = recomputeSkinWeights(document, { method: 'nearest' });
    expect(result.meshes).toHaveLength(1);
    expect(result.meshes[0].nonDeforming).toEqual(['_rootJoint', 'b_Root_00']);
    const skin = skinnedPrimitives(result.document)[0].skin!;
    const joints = document.skins[0].joints;
    const used = new Set<string>();
    skin.joints.forEach((j, k) => skin.weights[k] > 0 && used.add(joints[j]));
    expect(used.has('_rootJoint') || used.has('b_Root_00')).toBe(false);
    for (const limb of ['b_Head_05', 'b_LeftHand_011', 'b_RightFoot02_022', 'b_Tail03_014'])
      expect(used).toContain(limb);
    // Nothing else changes: same meshes' other fields, skins, bones, clips.
    expect(result.document.skeleton).toBe(document.skeleton);
    expect(result.document.skins).toBe(document.skins);
    expect(result.document.meshes[0].primitives[0].positions).toBe(document.meshes[0].primitives[0].positions);
  });

  it("keeps BrainStem's hip joint, inside overlapping closed parts, deforming", async () => {
    const { document } = await importGltfFile(sampleFile('BrainStem').path);
    const result = recomputeSkinWeights(document, { method: 'nearest' });
    expect(result.meshes.map((m) => m.nonDeforming)).toEqual([[]]);
  });

  it('--method nearest, --help and wrong usage', async () => {
    const out = join(work, 'nearest.gltf');
    const nearest = await rig('autoweights', sampleFile('RiggedSimple').path, out, '--method', 'nearest');
    expect(nearest.code).toBe(0);
    expect(nearest.out).toMatch(/nearest/);
    expect(readJson(out).skins).toHaveLength(1);
    const help = await rig('autoweights', '--help');
    expect(help.code).toBe(0);
    expect(help.out).toMatch(/^rig autoweights IN OUT/);
    for (const argv of [
      ['autoweights'],
      ['autoweights', out],
      ['autoweights', out, 'x.obj'],
      ['autoweights', out, 'x.glb', '--method', 'magic'],
    ]) {
      const { code, err } = await rig(...argv);
      expect(code, argv.join(' ')).toBe(2);
      expect(err.split('\n')).toHaveLength(1);
    }
  });

  it('exits 1 on a file without a skin, and on a broken file', async () => {
    const unskinned = await rig('autoweights', sampleFile('AnimatedCube').path, join(work, 'cube.glb'));
    expect(unskinned.code).toBe(1);
    expect(unskinned.err).toMatch(/no skinned mesh/);
    const broken = join(work, 'broken.glb');
    writeFileSync(broken, readFileSync(sampleFile('Fox').path).subarray(0, 4000));
    const { code, err } = await rig('autoweights', broken, join(work, 'never.glb'));
    expect(code).toBe(1);
    expect(err.split('\n')).toHaveLength(1);
  });
});

describe('recomputeSkinWeights warnings', () => {
  it('warns once per mesh shared by several skins, however many instances share it (RecursiveSkeletons)', async () => {
    const { document } = await importGltfFile(sampleFile('RecursiveSkeletons').path);
    const { warnings } = recomputeSkinWeights(document, { method: 'nearest' });
    const shared = warnings.filter((w) => w.includes('skinned by several skins'));
    expect(shared.length).toBeGreaterThan(0);
    expect(new Set(shared).size).toBe(shared.length);
  });
});
