// Clip layers baked for export, held against three.js: glTF has no layers, so the Fox's Walk with the Survey added
// on its neck and head and the Run over it all is baked into one clip; three.js (GLTFLoader + AnimationMixer) plays
// the exported clip, and its skinned vertices match our runtime's layered pose at every baked frame.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, expect, it } from 'vitest';
import { bakeLayers, compileSkeleton, RigRuntime, type RuntimeLayer } from '@bonework/skeleton';
import { exportGltf } from '../src';
import { importGltfFile } from '../src/node';
import { sampleFile } from './support/assets';
import { loadThree, threePose } from './support/three-oracle';

const FPS = 24;
const work = mkdtempSync(join(tmpdir(), 'bonework-layers-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

it('three.js plays the baked layers of the Fox as our runtime poses the layers, within 1e-4 of its size', async () => {
  const { document, source } = await importGltfFile(sampleFile('Fox').path);
  const clip = (name: string) => document.clips.findIndex((c) => c.name === name);
  const layers: RuntimeLayer[] = [
    { clip: clip('Survey'), mode: 'additive', weight: 0.7, mask: ['b_Neck_04', 'b_Head_05'] },
    { clip: clip('Run'), mode: 'override', weight: 0.3 },
  ];
  expect(layers.every((l) => l.clip >= 0)).toBe(true);
  const walk = clip('Walk');
  const baked = bakeLayers(
    compileSkeleton(document.skeleton),
    document.clips[walk],
    layers.map((l) => ({ ...l, clip: document.clips[l.clip] })),
    { fps: FPS, name: 'Walk layered' },
  );
  const edited = { ...document, clips: [...document.clips, baked] };
  const result = await exportGltf(edited, source, { format: 'glb' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  const file = join(work, 'Fox-layered.glb');
  writeFileSync(file, result.glb);
  const three = await loadThree(file);
  const threeClip = three.gltf.animations.find((a) => a.name === 'Walk layered')!;
  expect(threeClip).toBeDefined();

  const runtime = new RigRuntime(document);
  const instance = document.instances.findIndex((i) => i.skin >= 0);
  const rest = new Float32Array(document.meshes[document.instances[instance].mesh].primitives[0].vertexCount * 3);
  runtime.evaluate(null, 0).skinPrimitive(instance, 0, rest, null);
  const size = diagonal(rest);
  const ours = new Float32Array(rest.length);
  const plain = new Float32Array(rest.length);
  let layered = 0;
  const frames = Math.floor(document.clips[walk].duration * FPS);
  for (const frame of [0, 3, 7, 11, frames]) {
    const time = Math.fround(frame / FPS); // a baked key's time
    runtime.evaluateLayered(walk, layers, time).skinPrimitive(instance, 0, ours, null);
    const theirs = threePose(three, threeClip, time);
    expect(theirs).toHaveLength(1);
    let worst = 0;
    for (let v = 0; v < ours.length; v += 3) {
      const p = theirs[0].positions;
      worst = Math.max(worst, Math.hypot(ours[v] - p[v], ours[v + 1] - p[v + 1], ours[v + 2] - p[v + 2]));
    }
    expect(worst / size, `frame ${frame}`).toBeLessThan(1e-4);
    // The layers really change the walk, so this is not the base clip compared with itself.
    runtime.evaluate(walk, time).skinPrimitive(instance, 0, plain, null);
    for (let v = 0; v < ours.length; v++) layered = Math.max(layered, Math.abs(ours[v] - plain[v]) / size);
  }
  expect(layered).toBeGreaterThan(1e-2);
});

function diagonal(positions: Float32Array): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}
