// Babylon.js as a second real client (issue 21 §1): every Khronos sample after `rig convert`, Blender's
// 8-influence rig and its exported rig, each as every export preset writes it (glTF, Godot 4, Unity, Unreal;
// VRM on a humanoid avatar), loaded by Babylon's glTF loader in a NullEngine; for each clip at three times,
// Babylon's CPU-skinned world positions (getPositionData with the skeleton and morph targets applied, times the
// mesh's world matrix) against our runtime's, the ones `rig pose` prints, within 1e-4 of the bounding-box
// diagonal. Every mesh Babylon draws must be matched by one of ours and the other way round: nothing is skipped.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { createClip, edits, type RigDocument } from '@bonework/skeleton';
import { exportGltf, importGltf } from '../src/index';
import { runRig } from '../src/cli/rig';
import { sampleFile, sampleFiles } from './support/assets';
import { loadInBonework } from './support/scenePoses';
import { loadInBabylon } from './support/babylon';
import { wobble } from './support/motion';

const work = mkdtempSync(join(tmpdir(), 'bonework-babylon-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

const TOLERANCE = 1e-4;
const blender = (name: string) => fileURLToPath(new URL(`./fixtures/blender/${name}`, import.meta.url));
const BLENDER_EIGHT = blender('eight-influences.glb');
const files = [
  ...[...new Set(sampleFiles().map((f) => f.model))].map((model) => [model, sampleFile(model).path]),
  ['Blender eight-influences', BLENDER_EIGHT],
];
const ENGINE_PRESETS = ['godot', 'unity', 'unreal'];
// The two largest samples take one engine preset each, so the file stays well under 30 s on a loaded machine.
const ONE_PRESET: Record<string, string> = { BrainStem: 'unity', RecursiveSkeletons: 'godot' };
const presetCases = [...files, ['Blender rig', blender('rig-to-bonework.glb')]].flatMap(([label, path]) =>
  (ONE_PRESET[label] ? [ONE_PRESET[label]] : ENGINE_PRESETS).map((preset) => [label, preset, path]),
);

function diagonalOf(all: Iterable<Float32Array>): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (const positions of all) {
    for (let i = 0; i < positions.length; i++) {
      min[i % 3] = Math.min(min[i % 3], positions[i]);
      max[i % 3] = Math.max(max[i % 3], positions[i]);
    }
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

/** Converts `path` with `rig convert` and the extra arguments; the written bytes. */
async function convert(label: string, path: string, ...args: string[]): Promise<Uint8Array> {
  const out = join(work, `${[label, ...args].join('_').replace(/\W+/g, '_')}.glb`);
  const errors: string[] = [];
  const code = await runRig(['convert', path, out, ...args], { out: () => {}, err: (line) => errors.push(line) });
  expect(code, errors.join('\n')).toBe(0);
  return new Uint8Array(readFileSync(out));
}

/** Babylon and our runtime pose `bytes` alike: every clip at three times (the rest pose when it has none). */
async function expectBabylonAgrees(label: string, bytes: Uint8Array): Promise<void> {
  const [babylon, ours] = await Promise.all([loadInBabylon(bytes), loadInBonework(bytes)]);
  try {
    expect(babylon.clips.map((group) => group.name)).toEqual(ours.clips.map((clip) => clip.name));
    // Each clip at three times; a file without clips at its rest pose.
    const samples = ours.clips.flatMap((clip, c) => {
      const duration = Math.max(0, ...clip.tracks.map((track) => track.times[track.times.length - 1] ?? 0));
      return [0.13, 0.5, 0.87].map((fraction) => ({ clip: c, name: clip.name, time: duration * fraction }));
    });
    if (samples.length === 0) samples.push({ clip: null as unknown as number, name: 'rest pose', time: 0 });
    for (const { clip, name, time } of samples) {
      {
        const theirs = babylon.pose(clip, time);
        const mine = ours.pose(clip, time);
        const where = `${label} "${name}" at ${time.toFixed(3)} s`;
        expect([...theirs.keys()].sort(), where).toEqual([...mine.keys()].sort());
        const limit = TOLERANCE * diagonalOf(mine.values());
        for (const [key, positions] of mine) {
          const other = theirs.get(key)!;
          expect(other.length, `${where} ${key}`).toBe(positions.length);
          let worst = 0;
          for (let i = 0; i < positions.length; i++) worst = Math.max(worst, Math.abs(other[i] - positions[i]));
          expect(worst, `${where}, node/primitive ${key}`).toBeLessThanOrEqual(limit);
        }
      }
    }
  } finally {
    babylon.dispose();
  }
}

const MESH_NODE = 'Humanoid';

/** The shipped unrigged character with the humanoid template, bound by nearest bone, with a wobble clip. */
async function avatar(): Promise<RigDocument> {
  const bytes = new Uint8Array(
    readFileSync(fileURLToPath(new URL('../../../public/models/unrigged-humanoid.glb', import.meta.url))),
  );
  const { document } = await importGltf(bytes);
  const positions = document.meshes[0].primitives[0].positions;
  const min = [Infinity, Infinity, Infinity] as [number, number, number];
  const max = [-Infinity, -Infinity, -Infinity] as [number, number, number];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  const rigged = edits.bind(edits.applyTemplate(document, 'humanoid', { min, max }), { method: 'nearest' });
  // The template's bones, hips first; not the mesh's own node (see the quirk below).
  const joints = { ...rigged.skeleton, bones: rigged.skeleton.bones.filter((b) => b.name !== MESH_NODE) };
  return { ...rigged, clips: [wobble(joints, 'Wobble', 1, 10, 5)] };
}

describe('Babylon.js poses every export as we do', () => {
  it.each(files)('%s after rig convert', { timeout: 60_000 }, async (label, path) => {
    await expectBabylonAgrees(label, await convert(label, path));
  });

  it.each(presetCases)('%s after rig convert --preset %s', { timeout: 60_000 }, async (label, preset, path) => {
    await expectBabylonAgrees(`${label} (${preset})`, await convert(label, path, '--preset', preset));
  });

  it('a humanoid avatar after rig convert --preset vrm', { timeout: 60_000 }, async () => {
    const result = await exportGltf(await avatar(), null, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    const input = join(work, 'avatar.glb');
    writeFileSync(input, result.glb);
    const bytes = await convert('avatar', input, '--preset', 'vrm', '--vrm-author', 'A. Student');
    const view = new DataView(bytes.buffer, bytes.byteOffset);
    const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + view.getUint32(12, true))));
    expect(json.extensions.VRMC_vrm.specVersion).toBe('1.0');
    await expectBabylonAgrees('avatar (vrm)', bytes);
  });

  it(
    "Babylon's quirk: it moves a skinned mesh with its own keyed node, which glTF ignores; the export warns",
    {
      timeout: 60_000,
    },
    async () => {
      const doc = await avatar();
      const times = new Float32Array([0, 1]);
      const move = createClip('Move', [
        {
          target: MESH_NODE,
          path: 'translation',
          interpolation: 'LINEAR',
          times,
          values: new Float32Array([0, 0, 0, 1, 0, 0]),
        },
      ]);
      const result = await exportGltf({ ...doc, clips: [move] }, null, { format: 'glb' });
      if (result.format !== 'glb') throw new Error('expected a GLB');
      expect(result.warnings.join('\n')).toContain(`clip "Move" keys "${MESH_NODE}", the node of a skinned mesh`);
      const [babylon, ours] = await Promise.all([loadInBabylon(result.glb), loadInBonework(result.glb)]);
      try {
        const moved = (pose: (clip: number | null, time: number) => Map<string, Float32Array>) => {
          const [at0, at1] = [pose(null, 0).get('0/0')!, pose(0, 1).get('0/0')!];
          return at1[0] - at0[0];
        };
        expect(moved(ours.pose)).toBe(0);
        expect(moved(babylon.pose)).toBeCloseTo(1, 5);
      } finally {
        babylon.dispose();
      }
    },
  );
});
