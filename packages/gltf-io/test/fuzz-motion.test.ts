// A small deterministic FBX and BVH fuzz run (the full one is `npm run fuzz -- --formats fbx,bvh`): mutated
// copies of the Blender-made test files make readFbx / readBvh throw nothing but an FbxError / BvhError, the
// loaders log no complaint about a file our checks passed, and what reads is a usable model (finite, playable).
// Then the fuzz script itself runs a few FBX and BVH cases in its supervised worker.
import { describe, expect, it } from 'vitest';
import { runFuzz } from '../../../scripts/fuzz-gltf';
import { runMotionCase } from './fixtures/broken/motion-case';
import { motionMutant, motionSamples, type MotionFormat } from './fixtures/broken/mutateMotion';

const SEED = 20261218;
// An FBX case costs about 0.2 s (three.js parses 255 kB), a BVH case 20 ms.
const CASES: Record<MotionFormat, number> = { fbx: 40, bvh: 150 };
/** Distinct error codes the mutants must bring out (FBX's checks name fewer kinds of damage). */
const CODES: Record<MotionFormat, number> = { fbx: 2, bvh: 4 };

describe('fuzz: mutated FBX and BVH files', () => {
  it('mutants are deterministic per seed and index', () => {
    const samples = motionSamples('bvh');
    const a = motionMutant(samples, SEED, 3);
    const b = motionMutant(samples, SEED, 3);
    expect(a.op).toBe(b.op);
    expect(a.input).toEqual(b.input);
    expect(motionMutant(samples, SEED, 4).op === a.op && motionMutant(samples, SEED, 4).input === a.input).toBe(false);
  });

  for (const format of ['bvh', 'fbx'] as const)
    it(`${format.toUpperCase()}: no exception but a typed error, no loader complaint, no unusable model`, async () => {
      const samples = motionSamples(format);
      const crashes: string[] = [];
      const outcomes = new Map<string, number>();
      for (let i = 0; i < CASES[format]; i++) {
        const m = motionMutant(samples, SEED, i);
        const outcome = await runMotionCase(m.input);
        const key = outcome.kind === 'rejected' ? outcome.code : outcome.kind;
        outcomes.set(key, (outcomes.get(key) ?? 0) + 1);
        if (outcome.kind === 'crash')
          crashes.push(`case ${i} ${m.sample} (${m.op}) in ${outcome.stage}: ${outcome.message}`);
      }
      expect(crashes).toEqual([]);
      // The mutator must break files in more than one way, and leave some readable.
      expect(outcomes.get('accepted') ?? 0).toBeGreaterThan(0);
      expect([...outcomes.keys()].filter((k) => k.startsWith(`${format}:`)).length).toBeGreaterThanOrEqual(
        CODES[format],
      );
    }, 120_000);

  it('the fuzz script runs FBX and BVH cases in its supervised worker', async () => {
    const report = await runFuzz({ count: 6, seed: SEED, formats: ['fbx', 'bvh'] });
    expect(report.crashes).toEqual([]);
    expect(report.hangs).toEqual([]);
    expect(report.cases).toBe(6);
    const codes = Object.keys(report.rejected);
    expect(report.accepted + codes.length).toBeGreaterThan(0);
    // Every rejection is one of the two formats' typed errors, by its code.
    for (const code of codes) expect(code).toMatch(/^(fbx|bvh):/);
  }, 120_000);
});
