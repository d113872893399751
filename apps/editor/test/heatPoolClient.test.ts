// The Web Worker adapter of the heat pool, over an in-process stand-in for Worker that runs the skeleton's
// handler: the pooled bind equals the single-threaded one, and a worker's error event fails the bind with its
// message.
import { describe, expect, it } from 'vitest';
import {
  computeAutomaticWeights,
  computeAutomaticWeightsInPool,
  createHeatWorkerHandler,
  HeatSolvePool,
  type HeatRequest,
} from '@bonework/skeleton';
import { starfish } from '../../../packages/skeleton/bench/autoweights.bench';
import { webHeatWorker } from '../src/bind/heatPoolClient';

/** What the adapter uses of a Worker; `broken` raises an error event instead of answering. */
class FakeWorker {
  onmessage: ((event: MessageEvent) => void) | null = null;
  onerror: ((event: ErrorEvent) => void) | null = null;
  terminated = false;
  private readonly handle = createHeatWorkerHandler();
  constructor(private readonly broken = false) {}
  postMessage(request: HeatRequest) {
    setTimeout(() => {
      if (this.terminated) return;
      if (this.broken && request.type === 'solve') return this.onerror?.({ message: 'out of memory' } as ErrorEvent);
      const answer = this.handle(request);
      if (answer) this.onmessage?.({ data: answer.reply } as MessageEvent);
    }, 0);
  }
  terminate() {
    this.terminated = true;
  }
}

describe('webHeatWorker', () => {
  it('carries the pool over Worker messages: the same weights as the single-threaded bind', async () => {
    const input = starfish(4, 3, 8, 16);
    const pool = new HeatSolvePool(() => webHeatWorker(() => new FakeWorker() as unknown as Worker), 2);
    const pooled = await computeAutomaticWeightsInPool(input, pool);
    const single = computeAutomaticWeights(input);
    expect(Array.from(pooled.joints)).toEqual(Array.from(single.joints));
    expect(Array.from(pooled.weights)).toEqual(Array.from(single.weights));
    pool.close();
  });

  it("fails the bind with the worker's error message", async () => {
    const pool = new HeatSolvePool(() => webHeatWorker(() => new FakeWorker(true) as unknown as Worker), 1);
    await expect(computeAutomaticWeightsInPool(starfish(3, 2, 8, 8), pool)).rejects.toThrow(/out of memory/);
    pool.close();
  });
});
