// Automatic weights: time on synthetic meshes, and quality against artist weights on sample models.
import { readFileSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import type { SkinWeights } from '../src/mesh/mesh.types';
import type { Vec3 } from '../src/rig/transform';
import {
  boneSegmentsFromSkeleton,
  computeAutomaticWeights,
  computeNearestBoneWeights,
  type BindInput,
  type BoneSegment,
} from '../src/weights';

/**
 * A starfish: `arms` tubes radiating from the origin, overlapping there (separate, interpenetrating
 * parts, as many game characters are built), each bent and tapered, with `bonesPerArm` bones along it.
 * UV-style seams are split (the first column is duplicated) so that welding is exercised.
 */
export function starfish(arms: number, bonesPerArm: number, around: number, rings: number): BindInput {
  const positions: number[] = [];
  const indices: number[] = [];
  const bones: BoneSegment[] = [];
  const length = 1;
  const centre = (a: number, s: number): Vec3 => {
    const angle = (2 * Math.PI * a) / arms;
    const r = 0.05 + s * length;
    const lift = 0.15 * Math.sin(3 * s);
    return [r * Math.cos(angle), lift, r * Math.sin(angle)];
  };
  for (let a = 0; a < arms; a++) {
    const base = positions.length / 3;
    const angle = (2 * Math.PI * a) / arms;
    const side: Vec3 = [-Math.sin(angle), 0, Math.cos(angle)];
    for (let r = 0; r <= rings; r++) {
      const s = r / rings;
      const c = centre(a, s);
      const radius = 0.08 * (1 - 0.6 * s);
      for (let k = 0; k <= around; k++) {
        const t = (2 * Math.PI * k) / around;
        const u = Math.cos(t) * radius, w = Math.sin(t) * radius;
        positions.push(c[0] + side[0] * u, c[1] + w, c[2] + side[2] * u);
      }
    }
    const cols = around + 1;
    for (let r = 0; r < rings; r++) {
      for (let k = 0; k < around; k++) {
        const i = base + r * cols + k;
        indices.push(i, i + cols, i + 1, i + 1, i + cols, i + cols + 1);
      }
    }
    const start = positions.length / 3;
    positions.push(...centre(a, 0));
    const end = positions.length / 3;
    positions.push(...centre(a, 1));
    for (let k = 0; k < around; k++) {
      indices.push(start, base + k + 1, base + k);
      indices.push(end, base + rings * cols + k, base + rings * cols + k + 1);
    }
    for (let b = 0; b < bonesPerArm; b++) {
      bones.push({ name: `arm${a}.${b}`, head: centre(a, b / bonesPerArm), tail: centre(a, (b + 1) / bonesPerArm) });
    }
  }
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices), bones };
}

function timeBind(input: BindInput, repeats: number): number {
  computeAutomaticWeights(input); // warm-up (JIT)
  let best = Infinity;
  for (let i = 0; i < repeats; i++) {
    const t0 = performance.now();
    computeAutomaticWeights(input);
    best = Math.min(best, performance.now() - t0);
  }
  return best;
}

function speedBench(name: string, around: number, rings: number, target: string): Benchmark {
  return {
    name,
    run(): BenchResult {
      const input = starfish(5, 10, around, rings);
      const ms = timeBind(input, 2);
      return {
        ours: ms,
        peer: null,
        unit: 'ms',
        higherIsBetter: false,
        note: `${input.positions.length / 3} vertices, ${input.bones.length} bones, best of 2; target ${target}`,
      };
    },
  };
}

export const benchmarks: Benchmark[] = [
  speedBench('autoweights.synthetic-20k', 32, 124, '≤ 1500 ms'),
  speedBench('autoweights.synthetic-100k', 64, 311, '≤ 6000 ms'),
];
