// `rig info --weights` as a real process on a Khronos character (issue 19 §3). The per-bone counts are held
// against the file's own JOINTS_0/WEIGHTS_0 read straight from the GLB here (not through our importer), and
// the bleed count against a copy in which we made a known number of vertices bleed.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { weightReport } from '@bonework/skeleton';
import { exportGltf, importGltf } from '../src/index';
import { sampleFile } from './support/assets';

const BIN = fileURLToPath(new URL('../bin/rig.mjs', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'bonework-info-weights-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

type Json = { [key: string]: any };
interface WeightsJson {
  limit: number;
  vertices: number;
  bleeding: number;
  overLimit: number;
  unnormalized: number;
  unweighted: number;
  idle: string[];
  bones: { bone: string; weighted: number; bleed: number }[];
}

const runs = new Map<string, WeightsJson>();
const info = (file: string) => {
  const known = runs.get(file);
  if (known) return known;
  const run = spawnSync(process.execPath, [BIN, 'info', file, '--weights', '--json'], { encoding: 'utf8' });
  expect(run.status, run.stderr).toBe(0);
  const weights = (JSON.parse(run.stdout) as { weights: WeightsJson }).weights;
  runs.set(file, weights);
  return weights;
};

/** Per joint node name, the vertices with a weight > 0 in the GLB's skinned primitives, read by hand. */
function weightedByHand(path: string): Map<string, number> {
  const bytes = readFileSync(path);
  const jsonLength = bytes.readUInt32LE(12);
  const json = JSON.parse(bytes.subarray(20, 20 + jsonLength).toString('utf8')) as Json;
  const bin = bytes.subarray(20 + jsonLength + 8);
  const read = (index: number): number[] => {
    const a = json.accessors[index];
    const view = json.bufferViews[a.bufferView];
    const size = { 5121: 1, 5123: 2, 5126: 4 }[a.componentType as 5121 | 5123 | 5126];
    const per = { SCALAR: 1, VEC4: 4 }[a.type as 'VEC4'];
    const stride = view.byteStride ?? size * per;
    const out: number[] = [];
    for (let i = 0; i < a.count; i++)
      for (let c = 0; c < per; c++) {
        const at = (view.byteOffset ?? 0) + (a.byteOffset ?? 0) + i * stride + c * size;
        out.push(size === 1 ? bin.readUInt8(at) : size === 2 ? bin.readUInt16LE(at) : bin.readFloatLE(at));
      }
    return out;
  };
  const counts = new Map<string, number>();
  const node = json.nodes.find((n: Json) => n.skin !== undefined && n.mesh !== undefined);
  const joints: string[] = json.skins[node.skin].joints.map((j: number) => json.nodes[j].name);
  for (const p of json.meshes[node.mesh].primitives) {
    const j = read(p.attributes.JOINTS_0);
    const w = read(p.attributes.WEIGHTS_0);
    for (let v = 0; v < j.length / 4; v++) {
      const seen = new Set<string>();
      for (let s = 0; s < 4; s++) if (w[4 * v + s] > 0) seen.add(joints[j[4 * v + s]]);
      for (const name of seen) counts.set(name, (counts.get(name) ?? 0) + 1);
    }
  }
  return counts;
}

describe('rig info --weights', () => {
  const cesium = sampleFile('CesiumMan').path;

  it('prints per bone the vertices it moves, as the file has them', () => {
    const report = info(cesium);
    const byHand = weightedByHand(cesium);
    expect(report.limit).toBe(4);
    expect(report.unweighted).toBe(0);
    expect(report.overLimit).toBe(0);
    expect(report.bones.length).toBe(19);
    for (const b of report.bones) expect(b.weighted, b.bone).toBe(byHand.get(b.bone) ?? 0);
    expect(report.idle).toEqual(report.bones.filter((b) => !byHand.has(b.bone)).map((b) => b.bone));
  });

  it('counts exactly the vertices we made bleed (the left leg on the right leg) on top of what the file had', async () => {
    const { document, source } = await importGltf(readFileSync(cesium));
    const skin = document.skins[document.instances.find((i) => i.skin >= 0)!.skin];
    const right = skin.joints.indexOf('leg_joint_R_2');
    const left = skin.joints.indexOf('leg_joint_L_2');
    const prim = document.meshes[0].primitives[0];
    const w = prim.skin!;
    // Vertices whose strongest bone is the right shin and that do not bleed in the file (picked, not counted, by the report).
    const bleeding = new Set(weightReport(document).bleeding.parts.flatMap((p) => [...p.vertices]));
    const chosen: number[] = [];
    for (let v = 0; v < prim.vertexCount && chosen.length < 10; v++) {
      let top = 0;
      for (let s = 1; s < 4; s++) if (w.weights[4 * v + s] > w.weights[4 * v + top]) top = s;
      if (w.joints[4 * v + top] === right && !bleeding.has(v)) chosen.push(v);
    }
    expect(chosen).toHaveLength(10);
    const weights = w.weights.slice();
    const joints = w.joints.slice();
    for (const v of chosen) {
      weights.set([0.7, 0.3, 0, 0], 4 * v);
      joints.set([right, left, 0, 0], 4 * v);
    }
    const edited = {
      ...document,
      meshes: [{ ...document.meshes[0], primitives: [{ ...prim, skin: { influences: 4 as const, joints, weights } }] }],
    };
    const out = join(work, 'bleeding.glb');
    const result = await exportGltf(edited, source, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    writeFileSync(out, result.glb);

    const before = info(cesium);
    const after = info(out);
    const bleedOf = (r: WeightsJson, bone: string) => r.bones.find((b) => b.bone === bone)!.bleed;
    expect(after.bleeding).toBe(before.bleeding + 10);
    expect(bleedOf(after, 'leg_joint_L_2')).toBe(bleedOf(before, 'leg_joint_L_2') + 10);
    expect(bleedOf(after, 'leg_joint_R_2')).toBe(bleedOf(before, 'leg_joint_R_2'));
  });

  it('prints the report as text too', () => {
    const run = spawnSync(process.execPath, [BIN, 'info', cesium, '--weights'], { encoding: 'utf8' });
    expect(run.status).toBe(0);
    expect(run.stdout).toMatch(/^weights: 3273 skinned vertices, influence limit 4$/m);
    expect(run.stdout).toMatch(/^ {2}bleed into other limbs: \d+ vertices/m);
    expect(run.stdout).toMatch(/^ {4}"leg_joint_L_2" \(leftLeg\): \d+ vertices/m);
  });
});
