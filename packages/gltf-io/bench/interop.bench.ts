// Blender as a real client of our exports (issue 21 §1): each Khronos sample after `rig convert` is imported by
// Blender's glTF importer headless (scripts/blender/pose.py), and its evaluated, deformed meshes at three times
// of the first clip (the rest pose for a file without clips), turned back to Y-up, are compared with our
// runtime's world positions: the farthest vertex of either side from the other side's nearest, over the
// bounding-box diagonal, must stay within 1e-3. Blender splits and reorders vertices, so the sides are matched
// by position, not by index. Skipped, with a line saying so, where Blender is not installed.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { RigDocument } from '@bonework/skeleton';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { runRig } from '../src/cli/rig';
import { sampleFile, sampleFiles } from '../test/support/assets';
import { loadInBonework } from '../test/support/scenePoses';
import { compareWithBlender, type BlenderRigReport } from '../test/support/blenderRig';

const ROOT = resolve(import.meta.dirname, '../../..');
const SCRIPT = join(ROOT, 'scripts/blender/pose.py');
const RIG_SCRIPT = join(ROOT, 'scripts/blender/rig-to-bonework.py');
const TOLERANCE = 1e-3;
const FRACTIONS = [0.13, 0.5, 0.87];
const SKIPPED = 'skipped: Blender is not installed (apt-get install blender python3-numpy)';

interface BlenderPoses {
  readonly fps: number;
  readonly poses: { readonly time: number; readonly objects: { name: string; positions: number[] }[] }[];
}

let work: string | null = null;

function blenderAvailable(): boolean {
  return !spawnSync('blender', ['--version'], { encoding: 'utf8' }).error;
}

/** The largest distance from a point of `from` to the nearest point of `to` (a uniform grid of `cell`). */
function farthestFromNearest(from: ArrayLike<number>, to: ArrayLike<number>, cell: number): number {
  const grid = new Map<string, number[]>();
  const key = (x: number, y: number, z: number) => `${x},${y},${z}`;
  for (let i = 0; i < to.length; i += 3) {
    const k = key(Math.floor(to[i] / cell), Math.floor(to[i + 1] / cell), Math.floor(to[i + 2] / cell));
    const list = grid.get(k) ?? [];
    list.push(i);
    grid.set(k, list);
  }
  let worst = 0;
  for (let i = 0; i < from.length; i += 3) {
    const [x, y, z] = [from[i], from[i + 1], from[i + 2]];
    const [cx, cy, cz] = [Math.floor(x / cell), Math.floor(y / cell), Math.floor(z / cell)];
    let best = Infinity;
    // Nearest within one cell around (anything farther counts as one cell: already over the tolerance).
    for (let dx = -1; dx <= 1; dx++)
      for (let dy = -1; dy <= 1; dy++)
        for (let dz = -1; dz <= 1; dz++)
          for (const j of grid.get(key(cx + dx, cy + dy, cz + dz)) ?? [])
            best = Math.min(best, Math.hypot(to[j] - x, to[j + 1] - y, to[j + 2] - z));
    worst = Math.max(worst, Math.min(best, cell));
  }
  return worst;
}

function flatten(parts: Iterable<ArrayLike<number>>): Float64Array {
  const list = [...parts];
  const out = new Float64Array(list.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of list) {
    out.set(Array.from(p), o);
    o += p.length;
  }
  return out;
}

function diagonalOf(points: ArrayLike<number>): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < points.length; i++) {
    min[i % 3] = Math.min(min[i % 3], points[i]);
    max[i % 3] = Math.max(max[i % 3], points[i]);
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

/**
 * Blender's quirk: its importer keys a quaternion's four components as separate curves, so between two keys it
 * interpolates them linearly and normalizes (nlerp), where glTF's LINEAR is slerp; far-apart keys (AnimatedCube:
 * 180° per key) turn at another speed. The same clip with each LINEAR rotation interval cut into 64 nlerped
 * keys is what Blender plays: the row's figure is against that, its note gives the figure against slerp.
 */
function withBlenderQuaternions(document: RigDocument): RigDocument {
  const STEPS = 64;
  const clips = document.clips.map((clip) => ({
    ...clip,
    tracks: clip.tracks.map((track) => {
      if (track.path !== 'rotation' || track.interpolation !== 'LINEAR' || track.times.length < 2) return track;
      const n = track.times.length;
      // The importer first makes the keys continuous (a key negated when its dot with the one before is < 0).
      const keys = Float32Array.from(track.values);
      for (let i = 1; i < n; i++) {
        let dot = 0;
        for (let c = 0; c < 4; c++) dot += keys[4 * i + c] * keys[4 * i - 4 + c];
        if (dot < 0) for (let c = 0; c < 4; c++) keys[4 * i + c] = -keys[4 * i + c];
      }
      const times = new Float32Array((n - 1) * STEPS + 1);
      const values = new Float32Array(times.length * 4);
      for (let k = 0; k < times.length; k++) {
        const i = Math.min(Math.floor(k / STEPS), n - 2);
        const f = k / STEPS - i;
        times[k] = track.times[i] + f * (track.times[i + 1] - track.times[i]);
        const q = [0, 1, 2, 3].map((c) => (1 - f) * keys[4 * i + c] + f * keys[4 * i + 4 + c]);
        const length = Math.hypot(...q) || 1;
        values.set(
          q.map((c) => c / length),
          4 * k,
        );
      }
      return { ...track, times, values };
    }),
  }));
  return { ...document, clips };
}

function interopBench(model: string): Benchmark {
  return {
    name: `interop.blender.${model}`,
    async run(): Promise<BenchResult> {
      const unit = '‰ of diagonal';
      if (!blenderAvailable())
        return {
          ours: NaN,
          peer: null,
          unit,
          higherIsBetter: false,
          note: SKIPPED,
        };
      work ??= mkdtempSync(join(tmpdir(), 'bonework-interop-'));
      const exported = join(work, `${model}.glb`);
      const code = await runRig(['convert', sampleFile(model).path, exported], { out: () => {}, err: () => {} });
      if (code !== 0) throw new Error(`rig convert failed on ${model}`);
      const bytes = new Uint8Array(readFileSync(exported));
      const ours = await loadInBonework(bytes);
      const nlerped = await loadInBonework(bytes, withBlenderQuaternions);
      const first = ours.clips[0];
      const duration = first ? Math.max(0, ...first.tracks.map((t) => t.times[t.times.length - 1] ?? 0)) : 0;
      const times = first ? FRACTIONS.map((f) => f * duration) : [0];
      const report = join(work, `${model}.json`);
      const run = spawnSync(
        'blender',
        ['-b', '--factory-startup', '--python', SCRIPT, '--', exported, report, ...times.map(String)],
        {
          encoding: 'utf8',
          timeout: 10 * 60 * 1000,
          maxBuffer: 64 << 20,
        },
      );
      if (run.status !== 0)
        throw new Error(
          `Blender failed (exit ${run.status}): ${(run.stderr || run.stdout).trim().split('\n').slice(-1)[0]}`,
        );
      const blender = JSON.parse(readFileSync(report, 'utf8')) as BlenderPoses;
      let worst = 0;
      let worstSlerp = 0;
      blender.poses.forEach((pose, k) => {
        const theirs = flatten(pose.objects.map((o) => o.positions));
        const deviation = (reference: typeof ours) => {
          const mine = flatten(reference.pose(first ? 0 : null, times[k]).values());
          const diagonal = diagonalOf(mine);
          const cell = TOLERANCE * diagonal * 4;
          return Math.max(farthestFromNearest(mine, theirs, cell), farthestFromNearest(theirs, mine, cell)) / diagonal;
        };
        const d = deviation(nlerped);
        if (d > TOLERANCE)
          throw new Error(
            `${model} at ${times[k].toFixed(3)} s: Blender's mesh is ${(d * 1000).toFixed(2)}‰ of the diagonal from ours (over 1‰)`,
          );
        worst = Math.max(worst, d);
        worstSlerp = Math.max(worstSlerp, deviation(ours));
      });
      const what = first ? `"${first.name}" at ${times.map((t) => t.toFixed(2)).join(', ')} s` : 'rest pose';
      // Against glTF's slerp itself; past the tolerance only where keys are far apart (Blender's quirk).
      const slerp = `${(worstSlerp * 1000).toPrecision(2)}‰ against slerp${worstSlerp > TOLERANCE ? ", Blender's quirk" : ''}`;
      return {
        ours: worst * 1000,
        peer: null,
        unit,
        higherIsBetter: false,
        note: `Blender's importer, ${what}; ≤ 1 passes; ${slerp}`,
      };
    },
  };
}

/**
 * The other way round: a rig Blender builds and exports (scripts/blender/rig-to-bonework.py, run afresh here;
 * its committed output is what the unit test blender-rig.test.ts reads) opens in Bonework and poses as Blender
 * evaluated it in its own scene, at three frames.
 */
const blenderRigBench: Benchmark = {
  name: 'interop.blender-rig',
  async run(): Promise<BenchResult> {
    const unit = '‰ of diagonal';
    if (!blenderAvailable()) return { ours: NaN, peer: null, unit, higherIsBetter: false, note: SKIPPED };
    work ??= mkdtempSync(join(tmpdir(), 'bonework-interop-'));
    const [glbPath, reportPath] = [join(work, 'rig-to-bonework.glb'), join(work, 'rig-to-bonework.json')];
    const run = spawnSync('blender', ['-b', '--factory-startup', '--python', RIG_SCRIPT, '--', glbPath, reportPath], {
      encoding: 'utf8',
      timeout: 5 * 60 * 1000,
    });
    if (run.status !== 0)
      throw new Error(
        `Blender failed (exit ${run.status}): ${(run.stderr || run.stdout).trim().split('\n').slice(-1)[0]}`,
      );
    const report = JSON.parse(readFileSync(reportPath, 'utf8')) as BlenderRigReport;
    const result = await compareWithBlender(new Uint8Array(readFileSync(glbPath)), report);
    if (result.paired !== result.ourVertices || result.reached !== result.blenderVertices)
      throw new Error(
        `only ${result.paired} of our ${result.ourVertices} vertices and ${result.reached} of Blender's ${result.blenderVertices} pair up at rest`,
      );
    const worst = Math.max(...result.deviations);
    if (worst > TOLERANCE)
      throw new Error(`Blender's rig poses ${(worst * 1000).toFixed(2)}‰ of the diagonal from ours (over 1‰)`);
    return {
      ours: worst * 1000,
      peer: null,
      unit,
      higherIsBetter: false,
      note: `Blender ${report.blender} built and exported the rig; its evaluated meshes at frames ${report.frames.join(', ')}; ≤ 1 passes`,
    };
  },
};

export const benchmarks: Benchmark[] = [
  ...[...new Set(sampleFiles().map((f) => f.model))].map(interopBench),
  blenderRigBench,
];
