// The heat-solve pool's scheduling, with in-process workers (createHeatWorkerHandler behind a macrotask, so
// replies arrive out of order across workers): held to the single-threaded computeAutomaticWeights, bit for
// bit, which solves the same bones one after another. Real threads: gltf-io/test/nodeHeatPool.test.ts.
import { describe, expect, it } from 'vitest';
import {
  CancelledError,
  computeAutomaticWeights,
  computeAutomaticWeightsInPool,
  createHeatWorkerHandler,
  HeatSolvePool,
  type HeatReply,
  type HeatWorker,
  type SkinWeights,
} from '../src/index';
import { starfish } from '../bench/autoweights.bench';

/** A worker in this thread; `failOn` makes it die when asked for that bone. */
function fakeWorker(log: string[], failOn = -1): HeatWorker {
  const handle = createHeatWorkerHandler();
  let onReply: (r: HeatReply) => void = () => undefined;
  let onFailure: (m: string) => void = () => undefined;
  let dead = false;
  return {
    post(message) {
      log.push(message.type);
      // Later bones answer sooner, so that replies come back out of bone order.
      const delay = message.type === 'solve' ? 4 - (message.bone % 4) : 0;
      setTimeout(() => {
        if (dead) return;
        if (message.type === 'solve' && message.bone === failOn) return onFailure('crashed');
        const answer = handle(message);
        if (answer) onReply(answer.reply);
      }, delay);
    },
    listen(reply, failure) {
      onReply = reply;
      onFailure = failure;
    },
    terminate() {
      dead = true;
    },
  };
}

const same = (a: SkinWeights, b: SkinWeights) => {
  expect(a.influences).toBe(b.influences);
  expect(Buffer.from(a.joints.buffer).equals(Buffer.from(b.joints.buffer))).toBe(true);
  expect(Buffer.from(a.weights.buffer).equals(Buffer.from(b.weights.buffer))).toBe(true);
};

describe('HeatSolvePool', () => {
  it('gives the single-threaded weights bit for bit, for several meshes bound at once', async () => {
    const inputs = [starfish(5, 4, 12, 30), starfish(3, 6, 10, 24), starfish(4, 2, 8, 16)];
    const log: string[] = [];
    const pool = new HeatSolvePool(() => fakeWorker(log), 3);
    const pooled = await Promise.all(inputs.map((input) => computeAutomaticWeightsInPool(input, pool)));
    inputs.forEach((input, k) => same(pooled[k], computeAutomaticWeights(input)));
    // Each worker was sent each mesh's systems at most once, and let go of them afterwards.
    const loads = log.filter((t) => t === 'load').length;
    expect(loads).toBeGreaterThanOrEqual(3);
    expect(loads).toBeLessThanOrEqual(9);
    expect(log.filter((t) => t === 'unload').length).toBe(loads);
    pool.close();
  });

  it('reports progress once per bone, ending at (boneCount - 1, boneCount)', async () => {
    const input = starfish(4, 3, 8, 16);
    const pool = new HeatSolvePool(() => fakeWorker([]), 2);
    const calls: [number, number][] = [];
    await computeAutomaticWeightsInPool(input, pool, { onProgress: (j, count) => calls.push([j, count]) });
    expect(calls).toEqual(Array.from({ length: 12 }, (_, j) => [j, 12]));
    pool.close();
  });

  it('stops with a CancelledError when the signal is set, and solves the next bind as before', async () => {
    const input = starfish(4, 3, 8, 16);
    const pool = new HeatSolvePool(() => fakeWorker([]), 2);
    const signal = { aborted: false };
    const cancelled = computeAutomaticWeightsInPool(input, pool, {
      signal,
      onProgress: (j) => j === 2 && (signal.aborted = true),
    });
    await expect(cancelled).rejects.toBeInstanceOf(CancelledError);
    same(await computeAutomaticWeightsInPool(input, pool), computeAutomaticWeights(input));
    pool.close();
  });

  it('fails a bind whose worker dies, naming it, and replaces the worker for the next one', async () => {
    const input = starfish(4, 3, 8, 16);
    let spawned = 0;
    const pool = new HeatSolvePool(() => fakeWorker([], spawned++ === 0 ? 5 : -1), 1);
    await expect(computeAutomaticWeightsInPool(input, pool)).rejects.toThrow(/heat worker failed: crashed/);
    same(await computeAutomaticWeightsInPool(input, pool), computeAutomaticWeights(input));
    expect(spawned).toBe(2);
    pool.close();
  });

  it('refuses a size below one, and work after close', async () => {
    expect(() => new HeatSolvePool(() => fakeWorker([]), 0)).toThrow(RangeError);
    const pool = new HeatSolvePool(() => fakeWorker([]), 1);
    pool.close();
    await expect(computeAutomaticWeightsInPool(starfish(3, 2, 8, 8), pool)).rejects.toThrow(/closed/);
  });
});
