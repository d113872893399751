// `rig autorig` as a real process: fit and bind an unrigged character, refuse a skinned one unless
// --replace, and exit 1 naming why on meshes that cannot be fitted.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { createSkeleton, restWorldMatrices, templateSkeleton, type RigDocument } from '@bonework/skeleton';
import { exportGltf } from '../src/export/exportGltf';
import { importGltfFile } from '../src/node';
import { makeCharacter, surfaceNets } from '../../skeleton/test/characters';
import { sampleFile } from './support/assets';

const BIN = fileURLToPath(new URL('../bin/rig.mjs', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'bonework-autorig-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

const rig = (...argv: string[]) => spawnSync(process.execPath, [BIN, 'autorig', ...argv], { encoding: 'utf8' });

/** A document of one rigid mesh (under a node moved by `offset`) with the given positions and triangles. */
async function writeMesh(file: string, positions: Float32Array, indices: Uint32Array, offset = [0, 0, 0]) {
  const doc: RigDocument = {
    name: 'Test',
    skeleton: createSkeleton([
      {
        name: 'Body',
        parent: null,
        rest: { translation: offset as [number, number, number], rotation: [0, 0, 0, 1], scale: [1, 1, 1] },
      },
    ]),
    skins: [],
    meshes: [
      {
        name: 'Body',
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
    instances: [{ node: 'Body', mesh: 0, skin: -1, morphWeights: null }],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Body'] }],
    scene: 0,
  };
  const result = await exportGltf(doc, null, { format: 'glb', basename: 'test' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  writeFileSync(file, result.glb);
}

describe('rig autorig', () => {
  it('fits the humanoid inside an A-pose character and binds it: template names, joints at the fit, vertices kept', async () => {
    const c = makeCharacter({ seed: 41, armDrop: 40, resolution: 56 });
    const input = join(work, 'a-pose.glb'),
      output = join(work, 'a-pose-rigged.glb');
    await writeMesh(input, c.primitive.positions, c.primitive.indices!);
    const run = rig(input, output);
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    expect(run.stdout).toMatch(/fitted 21 humanoid joints/);

    const { document } = await importGltfFile(output);
    const names = templateSkeleton('humanoid').bones.map((b) => b.name);
    expect(document.skins).toHaveLength(1);
    expect([...document.skins[0].joints].sort()).toEqual([...names].sort());
    const primitive = document.meshes[0].primitives[0];
    expect(primitive.vertexCount).toBe(c.primitive.vertexCount);
    expect(Array.from(primitive.positions)).toEqual(Array.from(c.primitive.positions));
    // Every vertex is weighted and sums to 1.
    const w = primitive.skin!;
    for (let v = 0; v < primitive.vertexCount; v++) {
      let sum = 0;
      for (let k = 0; k < w.influences; k++) sum += w.weights[v * w.influences + k];
      expect(sum).toBeCloseTo(1, 5);
    }
    // A bone's joint is its node's world origin, near the character's true joint.
    const world = restWorldMatrices(document.skeleton);
    for (const name of ['Hand.L', 'LowerArm.R', 'LowerLeg.L', 'Head']) {
      const b = document.skeleton.bones.findIndex((bone) => bone.name === name);
      const t = c.joints.get(name)!;
      const d = Math.hypot(world[16 * b + 12] - t[0], world[16 * b + 13] - t[1], world[16 * b + 14] - t[2]);
      expect(d).toBeLessThan(0.05 * c.height);
    }
  }, 120_000);

  it("--fingers 3 --spine 3 --no-toes: the template with those options, its fingers on the character's", async () => {
    const c = makeCharacter({ seed: 29, armDrop: 40, fingers: 3, resolution: 130 });
    const input = join(work, 'fingers.glb'),
      output = join(work, 'fingers-rigged.glb');
    await writeMesh(input, c.primitive.positions, c.primitive.indices!);
    const run = rig(input, output, '--fingers', '3', '--spine', '3', '--no-toes', '--rolls');
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    const { document } = await importGltfFile(output);
    const names = templateSkeleton('humanoid', { fingers: 3, spine: 3, toes: false }).bones.map((b) => b.name);
    expect([...document.skins[0].joints].sort()).toEqual([...names].sort());
    expect(names).toContain('Middle3.R');
    expect(names).toContain('UpperChest');
    const world = restWorldMatrices(document.skeleton);
    for (const name of ['Thumb1.L', 'Index2.R', 'Middle3.L']) {
      const b = document.skeleton.bones.findIndex((bone) => bone.name === name);
      const t = c.joints.get(name)!;
      const d = Math.hypot(world[16 * b + 12] - t[0], world[16 * b + 13] - t[1], world[16 * b + 14] - t[2]);
      expect(d).toBeLessThan(0.03 * c.height);
    }
    // --rolls: the forearm's +Y points along it, to the wrist.
    const arm = document.skeleton.bones.findIndex((bone) => bone.name === 'LowerArm.L');
    const hand = document.skeleton.bones.findIndex((bone) => bone.name === 'Hand.L');
    const bone = [0, 1, 2].map((a) => world[16 * hand + 12 + a] - world[16 * arm + 12 + a]);
    const y = [0, 1, 2].map((a) => world[16 * arm + 4 + a]);
    expect((bone[0] * y[0] + bone[1] * y[1] + bone[2] * y[2]) / Math.hypot(...bone) / Math.hypot(...y)).toBeGreaterThan(
      0.999,
    );
    expect(rig(input, output, '--fingers', '7').status).toBe(2);
    expect(rig(input, output, '--spine', '5').status).toBe(2);
    expect(rig(input, output, '--facing', 'up').status).toBe(2);
  }, 240_000);

  it('refuses a skinned input unless --replace, and then replaces its skin keeping the vertices', async () => {
    const input = sampleFile('CesiumMan').path;
    const refused = rig(input, join(work, 'cesium.glb'));
    expect(refused.status).toBe(1);
    expect(refused.stderr).toMatch(/already has a skin.*--replace/);

    const output = join(work, 'cesium-replaced.glb');
    const run = rig(input, output, '--replace');
    expect(run.status).toBe(0);
    const before = (await importGltfFile(input)).document;
    const { document } = await importGltfFile(output);
    expect(document.skins).toHaveLength(1);
    expect(document.skins[0].joints).toContain('Hips');
    expect(document.skeleton.bones.some((b) => b.name === 'leg_joint_L_1')).toBe(false);
    expect(document.meshes.map((m) => m.primitives.map((p) => p.vertexCount))).toEqual(
      before.meshes.map((m) => m.primitives.map((p) => p.vertexCount)),
    );
  }, 120_000);

  it('exits 1 naming why for a flat plane, a single sphere and a lone triangle; 2 on bad options', async () => {
    const plane = join(work, 'plane.glb');
    await writeMesh(plane, new Float32Array([0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1]), new Uint32Array([0, 1, 2, 0, 2, 3]));
    const flat = rig(plane, join(work, 'out.glb'));
    expect(flat.status).toBe(1);
    expect(flat.stderr).toMatch(/flat/);

    const ball = surfaceNets((x, y, z) => Math.hypot(x, y - 1, z) - 0.5, [-0.6, 0.4, -0.6], [1.2, 1.2, 1.2], 0.05);
    const ballFile = join(work, 'ball.glb');
    await writeMesh(ballFile, ball.positions, ball.indices);
    const blob = rig(ballFile, join(work, 'out.glb'));
    expect(blob.status).toBe(1);
    expect(blob.stderr).toMatch(/no arms or legs/);

    const triangle = rig(resolve(sampleFile('AnimatedTriangle').path), join(work, 'out.glb'));
    expect(triangle.status).toBe(1);
    expect(triangle.stderr).toMatch(/flat/);

    expect(rig(plane, join(work, 'out.glb'), '--template', 'robot').status).toBe(2);
    expect(rig(plane, join(work, 'out.obj')).status).toBe(2);
  }, 120_000);
});
