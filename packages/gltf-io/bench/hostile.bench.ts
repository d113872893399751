// gltf.hostile: the hostile and huge files of issue 13 (scripts/hostile/cases.ts), each opened in a child process
// of its own so that its peak RSS is measured: importGltf and `rig convert` (ours) against three.js
// GLTFLoader.parse (the peer) on the same bytes. Target: every case opens or is refused clearly, within 10 s and
// 1 GB. Per case: `.import` CPU seconds (peer: three.js, when it completes), `.convert` CPU seconds (no peer),
// `.rss` the larger peak RSS of our two runs (peer: three.js's). `gltf.hostile` counts the cases that crashed,
// hung or missed a target (ours) and the cases three.js did not open (peer). The processes run one at a time;
// on a loaded machine the CPU time is the figure to read, the wall time is in the note.
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { HOSTILE_CASES } from '../../../scripts/hostile/cases';
import { runInChild, type CaseRun, type Tool } from '../../../scripts/hostile/run';

const TARGET_S = 10;
const TARGET_MB = 1024;
/** Beyond the targets, so that a slow case is measured rather than cut off; a child over these is killed. */
const LIMITS = { timeoutMs: 60_000, rssLimitMb: 3072 };

interface CaseFigures {
  readonly import: CaseRun;
  readonly convert: CaseRun;
  readonly three: CaseRun;
}

let figures: Promise<Map<string, CaseFigures>> | null = null;

/** All cases, measured once for every row (ours and the peer alternate per case). */
function measure(): Promise<Map<string, CaseFigures>> {
  figures ??= (async () => {
    const all = new Map<string, CaseFigures>();
    for (const c of HOSTILE_CASES) {
      const run = (tool: Tool) => runInChild(c.name, tool, LIMITS);
      const imported = await run('import');
      const three = await run('three');
      const convert = await run('rig:convert');
      all.set(c.name, { import: imported, convert, three });
    }
    return all;
  })();
  return figures;
}

const seconds = (r: CaseRun) => (Number.isFinite(r.cpuMs) ? r.cpuMs : r.ms) / 1000;
const handled = (r: CaseRun) => r.outcome === 'opened' || r.outcome === 'refused';
const withinTargets = (r: CaseRun) => handled(r) && seconds(r) <= TARGET_S && r.peakRssMb <= TARGET_MB;

function describeRun(who: string, r: CaseRun): string {
  const message = r.message.length > 90 ? `${r.message.slice(0, 87)}...` : r.message;
  return `${who} ${r.outcome} in ${(r.ms / 1000).toFixed(1)} s wall, ${r.peakRssMb.toFixed(0)} MB (${message})`;
}

/** Where both opened the file, they must agree on what it holds. */
function sameResult(a: CaseRun, b: CaseRun): string {
  if (a.outcome !== 'opened' || b.outcome !== 'opened' || !a.summary || !b.summary) return '';
  const same = a.summary.vertices === b.summary.vertices && a.summary.clips === b.summary.clips;
  return same
    ? '; same vertices and clips as three.js'
    : `; DIFFERS from three.js: ${JSON.stringify(a.summary)} vs ${JSON.stringify(b.summary)}`;
}

function caseRows(name: string, what: string): Benchmark[] {
  const get = async () => (await measure()).get(name)!;
  return [
    {
      name: `gltf.hostile.${name}.import`,
      async run(): Promise<BenchResult> {
        const f = await get();
        return {
          ours: seconds(f.import),
          peer: f.three.outcome === 'opened' ? seconds(f.three) : null,
          unit: 's CPU',
          higherIsBetter: false,
          note: `${what}: ${describeRun('importGltf', f.import)}; ${describeRun('three.js', f.three)}${sameResult(f.import, f.three)}; target ≤ ${TARGET_S} s, ≤ 1 GB`,
        };
      },
    },
    {
      name: `gltf.hostile.${name}.convert`,
      async run(): Promise<BenchResult> {
        const f = await get();
        return {
          ours: seconds(f.convert),
          peer: null,
          unit: 's CPU',
          higherIsBetter: false,
          note: `${describeRun('rig convert', f.convert)}; target ≤ ${TARGET_S} s`,
        };
      },
    },
    {
      name: `gltf.hostile.${name}.rss`,
      async run(): Promise<BenchResult> {
        const f = await get();
        return {
          ours: Math.max(f.import.peakRssMb, f.convert.peakRssMb),
          peer: f.three.outcome === 'opened' ? f.three.peakRssMb : null,
          unit: 'MB peak RSS',
          higherIsBetter: false,
          note: `importGltf ${f.import.peakRssMb.toFixed(0)} MB, rig convert ${f.convert.peakRssMb.toFixed(0)} MB, three.js ${f.three.peakRssMb.toFixed(0)} MB (${f.three.outcome}); whole child process, generation included; target ≤ 1 GB`,
        };
      },
    },
  ];
}

export const benchmarks: Benchmark[] = [
  ...HOSTILE_CASES.flatMap((c) => caseRows(c.name, c.what)),
  {
    name: 'gltf.hostile',
    async run(): Promise<BenchResult> {
      const all = await measure();
      const missed = [...all].filter(([, f]) => !withinTargets(f.import) || !withinTargets(f.convert));
      const threeFailed = [...all].filter(([, f]) => f.three.outcome !== 'opened');
      return {
        ours: missed.length,
        peer: threeFailed.length,
        unit: 'cases failed',
        higherIsBetter: false,
        note:
          `${all.size} cases; ours: crashed, hung or over ${TARGET_S} s / 1 GB: ${missed.map(([n]) => n).join(', ') || 'none'}; ` +
          `three.js did not open: ${threeFailed.map(([n, f]) => `${n} (${f.three.outcome})`).join(', ') || 'none'}`,
      };
    },
  },
];
