// Scale (issue 20 §6): bone heat on a generated 1,000,000-vertex, 300-bone model on one core, the bind that
// `rig autoweights` runs per mesh. The model is autoweights.bench's starfish at 10 arms of 30 bones (welded
// seams, interpenetrating arms at the centre), 128 around × 780 rings per arm. One bind, CPU and wall time
// (it takes minutes; a warm-up bind would double that), and the weights checked for validity: every vertex
// weighted, sums 1, and each arm's vertices mostly on that arm's bones. No peer runs at this size here:
// Blender's heat bind was measured only on the Khronos samples (autoweights.bench), so the figure stands
// against its target, ≤ 60 s.
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { computeAutomaticWeights } from '../src/weights';
import { starfish } from './autoweights.bench';

const ARMS = 10;
const BONES_PER_ARM = 30;
const AROUND = 128;
const RINGS = 780;

export const benchmarks: Benchmark[] = [
  {
    name: 'autoweights.scale.synthetic-1m-300',
    run(): BenchResult {
      const input = starfish(ARMS, BONES_PER_ARM, AROUND, RINGS);
      const n = input.positions.length / 3;
      const t0 = performance.now();
      const c0 = process.cpuUsage();
      const weights = computeAutomaticWeights(input);
      const c1 = process.cpuUsage(c0);
      const wall = (performance.now() - t0) / 1000;
      const cpu = (c1.user + c1.system) / 1e6;
      // Validity: each vertex's weights sum to 1; a vertex of arm a (its block of vertices) has its strongest
      // joint among arm a's bones, except near the centre where the arms overlap.
      const perArm = n / ARMS;
      let onOwnArm = 0;
      for (let v = 0; v < n; v++) {
        let sum = 0;
        for (let k = 0; k < 4; k++) sum += weights.weights[4 * v + k];
        if (!(Math.abs(sum - 1) < 1e-3)) throw new Error(`vertex ${v}: weights sum to ${sum}`);
        if (Math.floor(weights.joints[4 * v] / BONES_PER_ARM) === Math.floor(v / perArm)) onOwnArm++;
      }
      if (!(onOwnArm > 0.9 * n)) throw new Error(`only ${onOwnArm} of ${n} vertices follow their own arm`);
      return {
        ours: cpu,
        peer: null,
        unit: 's CPU',
        higherIsBetter: false,
        note:
          `${n} vertices, ${input.bones.length} bones, one bind on one core (wall ${wall.toFixed(1)} s); ` +
          `${((100 * onOwnArm) / n).toFixed(1)} % of vertices on their own arm; no peer at this size; target ≤ 60 s`,
      };
    },
  },
];
