// The heat-solve pool on real worker threads: two meshes bound at once by two threads give exactly the
// weights of the single-threaded computeAutomaticWeights.
import { describe, expect, it } from 'vitest';
import { computeAutomaticWeights, computeAutomaticWeightsInPool } from '@bonework/skeleton';
import { starfish } from '../../skeleton/bench/autoweights.bench';
import { createNodeHeatPool } from '../src/workers/nodeHeatPool';

describe('createNodeHeatPool', () => {
  it('binds on two worker threads exactly as on one', async () => {
    const inputs = [starfish(5, 4, 12, 30), starfish(3, 6, 10, 24)];
    const pool = createNodeHeatPool(2);
    try {
      const pooled = await Promise.all(inputs.map((input) => computeAutomaticWeightsInPool(input, pool)));
      inputs.forEach((input, k) => {
        const single = computeAutomaticWeights(input);
        expect(Buffer.from(pooled[k].joints.buffer).equals(Buffer.from(single.joints.buffer))).toBe(true);
        expect(Buffer.from(pooled[k].weights.buffer).equals(Buffer.from(single.weights.buffer))).toBe(true);
      });
    } finally {
      pool.close();
    }
  }, 60_000);
});
