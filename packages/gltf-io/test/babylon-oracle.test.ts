// Babylon.js as a second real client (issue 21 §1): every Khronos sample after `rig convert`, and Blender's
// 8-influence rig, loaded by Babylon's glTF loader in a NullEngine; for each clip at three times, Babylon's
// CPU-skinned world positions (getPositionData with the skeleton and morph targets applied, times the mesh's
// world matrix) against our runtime's, the ones `rig pose` prints, within 1e-4 of the bounding-box diagonal.
// Every mesh Babylon draws must be matched by one of ours and the other way round: nothing is skipped.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { runRig } from '../src/cli/rig';
import { sampleFile, sampleFiles } from './support/assets';
import { loadInBonework } from './support/scenePoses';
import { loadInBabylon } from './support/babylon';

const work = mkdtempSync(join(tmpdir(), 'bonework-babylon-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

const TOLERANCE = 1e-4;
const BLENDER_EIGHT = fileURLToPath(new URL('./fixtures/blender/eight-influences.glb', import.meta.url));
const files = [
  ...[...new Set(sampleFiles().map((f) => f.model))].map((model) => [model, sampleFile(model).path]),
  ['Blender eight-influences', BLENDER_EIGHT],
];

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

describe('Babylon.js poses every export as we do', () => {
  it.each(files)('%s after rig convert', { timeout: 60_000 }, async (label, path) => {
    const out = join(work, `${label.replace(/\W+/g, '_')}.glb`);
    expect(await runRig(['convert', path, out], { out: () => {}, err: () => {} })).toBe(0);
    const bytes = new Uint8Array(readFileSync(out));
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
  });
});
