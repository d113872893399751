// Bone heat on every core (issue 20 §5): the 100k-vertex, 50-bone starfish of autoweights.synthetic-100k
// bound with its per-bone systems solved by a pool of 1, 2 and 4 worker threads (createNodeHeatPool), against
// today's single-threaded computeAutomaticWeights in the same run. Wall time, because spreading the work over
// cores is the point (CPU time adds up across threads); rounds interleave every variant so that a busy moment
// of the shared machine falls on all of them, and each figure is the best of its rounds. Each pooled result is
// checked against the single-threaded one, bit for bit. The pool is made (threads started) before timing, as
// the editor keeps its pool; sending each mesh's systems to the workers is timed.
import { cpus } from 'node:os';
import {
  computeAutomaticWeights,
  computeAutomaticWeightsInPool,
  type HeatSolvePool,
  type SkinWeights,
} from '@bonework/skeleton';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { starfish } from '../../skeleton/bench/autoweights.bench';
import { createNodeHeatPool } from '../src/workers/nodeHeatPool';

const WORKERS = [1, 2, 4] as const;
const ROUNDS = 2;

interface Measured {
  readonly vertices: number;
  readonly bones: number;
  readonly single: number;
  readonly pooled: Map<number, number>;
}

let measured: Promise<Measured> | undefined;

function sameWeights(a: SkinWeights, b: SkinWeights): boolean {
  return (
    Buffer.from(a.joints.buffer).equals(Buffer.from(b.joints.buffer)) &&
    Buffer.from(a.weights.buffer).equals(Buffer.from(b.weights.buffer))
  );
}

async function measure(): Promise<Measured> {
  const input = starfish(5, 10, 64, 311);
  const reference = computeAutomaticWeights(input); // also the JIT's warm-up
  const pools = new Map<number, HeatSolvePool>(WORKERS.map((w) => [w, createNodeHeatPool(w)]));
  try {
    // Warm each pool's threads (start-up and JIT) on a small bind.
    for (const pool of pools.values()) await computeAutomaticWeightsInPool(starfish(5, 10, 16, 60), pool);
    let single = Infinity;
    const pooled = new Map<number, number>(WORKERS.map((w) => [w, Infinity]));
    for (let round = 0; round < ROUNDS; round++) {
      let t = performance.now();
      computeAutomaticWeights(input);
      single = Math.min(single, performance.now() - t);
      for (const [workers, pool] of pools) {
        t = performance.now();
        const weights = await computeAutomaticWeightsInPool(input, pool);
        pooled.set(workers, Math.min(pooled.get(workers)!, performance.now() - t));
        if (!sameWeights(weights, reference))
          throw new Error(`the bind on ${workers} workers differs from the single-threaded one`);
      }
    }
    return { vertices: input.positions.length / 3, bones: input.bones.length, single, pooled };
  } finally {
    for (const pool of pools.values()) pool.close();
  }
}

export const benchmarks: Benchmark[] = WORKERS.map((workers): Benchmark => ({
  name: `autoweights.pool.synthetic-100k.workers-${workers}`,
  async run(): Promise<BenchResult> {
    measured ??= measure();
    const m = await measured;
    return {
      ours: m.pooled.get(workers)!,
      peer: m.single,
      unit: 'ms',
      higherIsBetter: false,
      note:
        `${m.vertices} vertices, ${m.bones} bones; ${workers} worker thread(s) on ${cpus().length} cores; ` +
        `peer: the single-threaded bind (today's); wall time, best of ${ROUNDS} interleaved rounds; ` +
        'same weights bit for bit; target ≤ 0.6× with 2 workers on 2 cores',
    };
  },
}));
