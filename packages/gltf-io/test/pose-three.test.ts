// `rig pose` against three.js (GLTFLoader + AnimationMixer + SkinnedMesh.getVertexPosition) for every skinned
// sample model, at several times of each clip, before and after `rig convert`.
//
// On the mesh node's own transform: the glTF spec says it does not apply to a skinned mesh (only the joints
// and inverse bind matrices place it). three.js r187's GLTFLoader follows that: it binds every skinned mesh
// with an identity bind matrix (older releases bound with the node's world matrix, which disagreed with the
// spec wherever a skinned mesh node has a transform or a transformed parent). The sample models where that
// difference would show are listed by the 'mesh node transforms' test below; the comparison covers them too.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { importGltfFile } from '../src/node';
import { posePrimitives, type PoseReport } from '../src/pose';
import { runRig } from '../src/cli/rig';
import { sampleFile, skinnedModels } from './support/assets';
import { bindMatrices, loadThree, threePose, type ThreeModel } from './support/three-oracle';

const REPO = fileURLToPath(new URL('../../../', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'bonework-pose-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

/** Clip times: start, inside, and the end (three plays once and clamps, so the last key holds). */
function timesOf(duration: number): number[] {
  return [0, 0.37 * duration, 0.71 * duration, duration];
}

function diagonal(report: PoseReport): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (const p of report.primitives) {
    for (let i = 0; i < p.positions.length; i++) {
      min[i % 3] = Math.min(min[i % 3], p.positions[i]);
      max[i % 3] = Math.max(max[i % 3], p.positions[i]);
    }
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

/** Largest vertex distance between our pose and three's, relative to the bounding-box diagonal. */
function compare(ours: PoseReport, model: ThreeModel, clipIndex: number | null, time: number): number {
  const clip = clipIndex === null ? null : model.gltf.animations[clipIndex];
  const theirs = threePose(model, clip, time);
  expect(ours.primitives.map((p) => [p.node, p.primitive])).toEqual(theirs.map((p) => [p.node, p.primitive]));
  const scale = diagonal(ours);
  expect(scale).toBeGreaterThan(0);
  let worst = 0;
  ours.primitives.forEach((p, i) => {
    const t = theirs[i].positions;
    expect(p.count * 3).toBe(t.length);
    for (let v = 0; v < p.count; v++) {
      const d = Math.hypot(
        p.positions[3 * v] - t[3 * v],
        p.positions[3 * v + 1] - t[3 * v + 1],
        p.positions[3 * v + 2] - t[3 * v + 2],
      );
      worst = Math.max(worst, d);
    }
  });
  return worst / scale;
}

const models = skinnedModels();

it('finds the skinned sample models', () => {
  expect(models).toEqual(
    expect.arrayContaining([
      'SimpleSkin',
      'RiggedSimple',
      'RiggedFigure',
      'CesiumMan',
      'Fox',
      'BrainStem',
      'RecursiveSkeletons',
    ]),
  );
});

describe.each(models)('%s', (modelName) => {
  const file = sampleFile(modelName);
  const converted = join(work, `${modelName}.glb`);

  it('poses like three.js at several times of every clip', async () => {
    const { document, source } = await importGltfFile(file.path);
    const three = await loadThree(file.path);
    expect(document.clips.length).toBe(three.gltf.animations.length);
    const cases: [number | null, number][] = [[null, 0]];
    document.clips.forEach((clip, c) => timesOf(clip.duration).forEach((t) => cases.push([c, t])));
    const rest = posePrimitives(document, source, { clip: null });
    let moved = 0;
    for (const [clip, time] of cases) {
      const ours = posePrimitives(document, source, { clip, time });
      expect(compare(ours, three, clip, time), `clip ${clip} at ${time}`).toBeLessThan(1e-4);
      ours.primitives.forEach((p, i) =>
        p.positions.forEach((x, k) => (moved = Math.max(moved, Math.abs(x - rest.primitives[i].positions[k])))),
      );
    }
    // The clips really move the mesh, so the comparison is not one of rest poses.
    expect(moved / diagonal(rest)).toBeGreaterThan(1e-2);
  });

  it('poses like three.js after rig convert', async () => {
    const output = { out: () => {}, err: () => {} };
    expect(await runRig(['convert', file.path, converted], output)).toBe(0);
    const { document, source } = await importGltfFile(converted);
    const three = await loadThree(file.path); // the oracle reads the original file
    document.clips.forEach((clip, c) => {
      const time = 0.53 * clip.duration;
      const ours = posePrimitives(document, source, { clip: c, time });
      expect(compare(ours, three, c, time), `clip ${c} at ${time}`).toBeLessThan(1e-4);
    });
  });
});

it('mesh node transforms: three.js binds skinned meshes with identity, as the spec says', async () => {
  const withTransform: string[] = [];
  for (const model of models) {
    const three = await loadThree(sampleFile(model).path);
    for (const m of bindMatrices(three)) expect(m.equals(m.clone().identity())).toBe(true);
    // Where the skinned mesh node's world matrix is not identity, an engine that applied it would differ.
    three.gltf.scene.updateMatrixWorld(true);
    let transformed = false;
    three.gltf.scene.traverse((o) => {
      if ((o as { isSkinnedMesh?: boolean }).isSkinnedMesh && !o.matrixWorld.equals(o.matrixWorld.clone().identity()))
        transformed = true;
    });
    if (transformed) withTransform.push(model);
  }
  // These poses match above only because the mesh node transform is ignored (spec 5.21, skins).
  expect(withTransform.length).toBeGreaterThan(0);
  console.info(`skinned mesh nodes with a non-identity world matrix: ${withTransform.join(', ')}`);
});

it('RecursiveSkeletons: 84 skins over one mesh, each instance posed', async () => {
  const { document, source } = await importGltfFile(sampleFile('RecursiveSkeletons').path);
  expect(document.skins.length).toBe(84);
  expect(new Set(document.instances.filter((i) => i.skin >= 0).map((i) => i.mesh)).size).toBe(1);
  const report = posePrimitives(document, source, { clip: 0, time: 0.5 });
  expect(report.primitives.length).toBe(document.instances.filter((i) => i.skin >= 0).length);
  expect(new Set(report.primitives.map((p) => p.node)).size).toBe(report.primitives.length);
});

it('a real `rig pose` process prints what three.js computes', async () => {
  const file = sampleFile('CesiumMan');
  const stdout = execFileSync(
    process.execPath,
    [join(REPO, 'packages/gltf-io/bin/rig.mjs'), 'pose', file.path, '--clip', '0', '--time', '0.8'],
    {
      encoding: 'utf8',
      maxBuffer: 64 * 2 ** 20,
    },
  );
  const report = JSON.parse(stdout) as PoseReport;
  expect(report.time).toBe(0.8);
  expect(report.clip).toBe('animation0');
  expect(compare(report, await loadThree(file.path), 0, 0.8)).toBeLessThan(1e-4);
  expect(readFileSync(file.path).length).toBeGreaterThan(0);
});
