// gltf.fuzz: 1,000 mutated files (the glTF samples through preflight, glTF-Transform and importGltf; the FBX and
// BVH test files through readFbx / readBvh; in turn), each supervised in a worker with a 2 s limit per stage.
// `ours` is crashes + hangs (failures, lower is better; 0 is the target); there is no peer. The note carries
// cases/s and the peak RSS growth.
import type { Benchmark } from '../../../scripts/bench-types';
import { runFuzz } from '../../../scripts/fuzz-gltf';

export const benchmarks: Benchmark[] = [
  {
    name: 'gltf.fuzz',
    async run() {
      const report = await runFuzz({ count: 1000, seed: 1 });
      const failures = report.crashes.length + report.hangs.length;
      return {
        ours: failures,
        peer: null,
        unit: 'failures',
        higherIsBetter: false,
        note:
          `${report.cases} cases, ${report.crashes.length} crashes, ${report.hangs.length} hangs, ` +
          `${(report.cases / report.seconds).toFixed(0)} cases/s, peak RSS +${Math.max(0, report.peakRssMb - report.baselineRssMb).toFixed(0)} MB`,
      };
    },
  },
];
