// A small deterministic fuzz run (the full one is `npm run fuzz`): mutated sample files never make the
// preflight or importGltf throw anything but a GltfError, and the preflight lets nothing through that
// glTF-Transform's reader then trips over.
import { describe, expect, it } from 'vitest';
import { runCase } from './fixtures/broken/fuzz-case';
import { mutant, rng } from './fixtures/broken/mutate';
import { loadSample, sampleNames } from './fixtures/broken/samples';

// RecursiveSkeletons and BrainStem take most of a second each to import; the script covers them.
const FAST = sampleNames()
  .filter((name) => !/RecursiveSkeletons|BrainStem/.test(name))
  .map(loadSample);
const SEED = 20261213;
const CASES = 100;

describe('fuzz: 100 mutated sample files', () => {
  it('mutants are deterministic per seed and index', () => {
    const a = mutant(FAST, SEED, 7);
    const b = mutant(FAST, SEED, 7);
    expect(a.op).toBe(b.op);
    expect(a.sample).toBe(b.sample);
    expect(a.bytes).toBe(b.bytes);
    expect(mutant(FAST, SEED + 1, 7).op === a.op && mutant(FAST, SEED + 1, 7).sample === a.sample).toBe(false);
    const r = rng(1);
    expect([r(), r()]).not.toEqual([r(), r()]);
  });

  it('no exception other than a GltfError, from the preflight, glTF-Transform or importGltf', async () => {
    const crashes: string[] = [];
    const outcomes = new Map<string, number>();
    for (let i = 0; i < CASES; i++) {
      const m = mutant(FAST, SEED, i);
      const outcome = await runCase(m.input);
      const key = outcome.kind === 'rejected' ? outcome.code : outcome.kind;
      outcomes.set(key, (outcomes.get(key) ?? 0) + 1);
      if (outcome.kind === 'crash')
        crashes.push(`case ${i} ${m.sample} (${m.op}) in ${outcome.stage}: ${outcome.message}`);
    }
    expect(crashes).toEqual([]);
    // The mutator must actually break files, in more than one way, and leave some loadable.
    expect(outcomes.get('accepted') ?? 0).toBeGreaterThan(0);
    expect([...outcomes.keys()].filter((k) => k !== 'accepted').length).toBeGreaterThanOrEqual(6);
  });
});
