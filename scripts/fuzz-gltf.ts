// Fuzzes the importers with mutated files: `npx tsx scripts/fuzz-gltf.ts [--count N] [--seed S] [--formats
// gltf,fbx,bvh]` (also `npm run fuzz`). The cases take the formats in turn (case i: the (i mod n)th format).
// A glTF case (Khronos samples) runs the preflight, glTF-Transform's reader when the preflight passes, and
// importGltf; an FBX or BVH case (the Blender-made test files) runs readFbx / readBvh and checks what it read
// is finite and plays. Each runs in a worker thread with a time limit per stage (2 s of CPU time), so a hang is
// detected and reported instead of blocking. Exit code 1 when any case crashed (an exception that is not a
// GltfError / FbxError / BvhError, a glTF-Transform exception the preflight let through, a loader's complaint
// about a file our checks passed, or an unusable model read) or hung. Replay one case with `--only INDEX` (same
// seed and formats).
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { pathToFileURL } from 'node:url';
import type { Outcome, Stage } from '../packages/gltf-io/test/fixtures/broken/fuzz-case';

export type FuzzFormat = 'gltf' | 'fbx' | 'bvh';
export const FUZZ_FORMATS: readonly FuzzFormat[] = ['gltf', 'fbx', 'bvh'];

export interface FuzzOptions {
  readonly count: number;
  readonly seed: number;
  /** The formats the cases take in turn (default all three). */
  readonly formats?: readonly FuzzFormat[];
  /** A stage using more CPU time than this is a hang (after one retry in a fresh worker). */
  readonly timeLimitMs?: number;
  readonly onProgress?: (done: number, count: number) => void;
  /** Harness self-test: the case with this index loops forever instead of running. */
  readonly sabotageHang?: number;
  /** Harness self-test: the case with this index throws a TypeError instead of running. */
  readonly sabotageCrash?: number;
}

export interface FuzzFailure {
  readonly index: number;
  readonly sample: string;
  readonly op: string;
  readonly stage: Stage | 'mutate' | 'worker';
  readonly message: string;
}

export interface FuzzReport {
  readonly seed: number;
  readonly cases: number;
  readonly accepted: number;
  /** Error codes (glTF's bare, FBX's and BVH's as fbx:code, bvh:code) and how often each came out. */
  readonly rejected: Readonly<Record<string, number>>;
  readonly crashes: readonly FuzzFailure[];
  readonly hangs: readonly FuzzFailure[];
  readonly seconds: number;
  /** Slowest single case, and the process RSS before the first case and at its peak. */
  readonly slowestMs: number;
  readonly baselineRssMb: number;
  readonly peakRssMb: number;
  /** Largest mutated input, to compare the RSS growth with. */
  readonly largestInputMb: number;
}

type ToWorker = { readonly index: number };
type FromWorker =
  | { readonly type: 'ready' }
  | {
      readonly type: 'start';
      readonly index: number;
      readonly sample: string;
      readonly op: string;
      readonly bytes: number;
    }
  | { readonly type: 'stage'; readonly index: number; readonly stage: Stage }
  | { readonly type: 'done'; readonly index: number; readonly outcome: Outcome; readonly ms: number };

const MB = 2 ** 20;

/** Runs `count` mutants of `seed` through a supervised worker and returns what happened. */
export async function runFuzz(options: FuzzOptions): Promise<FuzzReport> {
  const { count, seed } = options;
  const timeLimitMs = options.timeLimitMs ?? 2000;
  const rejected: Record<string, number> = {};
  const crashes: FuzzFailure[] = [];
  const hangs: FuzzFailure[] = [];
  let accepted = 0;
  let slowestMs = 0;
  let largestInput = 0;
  let peakRss = 0;
  const sampleRss = () => (peakRss = Math.max(peakRss, process.memoryUsage().rss));
  const rssTimer = setInterval(sampleRss, 50);

  const started = performance.now();
  const formats = options.formats ?? FUZZ_FORMATS;
  const start = () =>
    startWorker(seed, formats, { hang: options.sabotageHang ?? -1, crash: options.sabotageCrash ?? -1 });
  let worker = await start();
  const baselineRss = process.memoryUsage().rss;
  try {
    for (let index = 0; index < count; index++) {
      let result = await runSupervised(worker, index, timeLimitMs);
      if (result.kind !== 'done') {
        await worker.terminate();
        worker = await start();
        // One retry in a fresh, warmed-up worker: a loaded machine must not turn a slow case into a "hang".
        if (result.kind === 'timeout') {
          result = await runSupervised(worker, index, timeLimitMs);
          if (result.kind !== 'done') {
            await worker.terminate();
            worker = await start();
          }
        }
      }
      sampleRss();
      largestInput = Math.max(largestInput, result.bytes);
      if (result.kind === 'timeout') {
        hangs.push({
          ...result.at,
          message: `${result.at.stage} ran longer than ${timeLimitMs} ms of CPU time (twice)`,
        });
      } else if (result.kind === 'died') {
        crashes.push({ ...result.at, stage: 'worker', message: result.message });
      } else {
        slowestMs = Math.max(slowestMs, result.ms);
        const outcome = result.outcome;
        if (outcome.kind === 'accepted') accepted++;
        else if (outcome.kind === 'rejected') rejected[outcome.code] = (rejected[outcome.code] ?? 0) + 1;
        else crashes.push({ ...result.at, stage: outcome.stage, message: outcome.message });
      }
      options.onProgress?.(index + 1, count);
    }
  } finally {
    clearInterval(rssTimer);
    await worker.terminate();
  }
  return {
    seed,
    cases: count,
    accepted,
    rejected,
    crashes,
    hangs,
    seconds: (performance.now() - started) / 1000,
    slowestMs,
    baselineRssMb: baselineRss / MB,
    peakRssMb: peakRss / MB,
    largestInputMb: largestInput / MB,
  };
}

interface CaseAt {
  index: number;
  sample: string;
  op: string;
  stage: Stage | 'mutate';
}

type Supervised =
  | {
      readonly kind: 'done';
      readonly at: CaseAt;
      readonly outcome: Outcome;
      readonly ms: number;
      readonly bytes: number;
    }
  | { readonly kind: 'timeout'; readonly at: CaseAt; readonly bytes: number }
  | { readonly kind: 'died'; readonly at: CaseAt; readonly message: string; readonly bytes: number };

/**
 * Sends one case and waits for it, restarting the clock at each stage. The clock is CPU time: the machine is
 * shared and wall time under load says little, while a runaway loop burns CPU. The main thread idles while it
 * waits, so the process's CPU time is the worker's. A stage that waits without working (a promise that never
 * settles) is caught by a wall-clock limit of ten times as long.
 */
function runSupervised(worker: Worker, index: number, timeLimitMs: number): Promise<Supervised> {
  return new Promise((resolve) => {
    const at: CaseAt = { index, sample: '?', op: '?', stage: 'mutate' };
    let bytes = 0;
    let cpuStart = process.cpuUsage();
    let wallStart = performance.now();
    const watchdog = setInterval(() => {
      const cpu = process.cpuUsage(cpuStart);
      const cpuMs = (cpu.user + cpu.system) / 1000;
      if (cpuMs > timeLimitMs || performance.now() - wallStart > 10 * timeLimitMs)
        finish({ kind: 'timeout', at, bytes });
    }, 50);
    const onMessage = (message: FromWorker) => {
      if (message.type === 'start') {
        at.sample = message.sample;
        at.op = message.op;
        bytes = message.bytes;
      } else if (message.type === 'stage') {
        at.stage = message.stage;
        cpuStart = process.cpuUsage();
        wallStart = performance.now();
      } else if (message.type === 'done') {
        finish({ kind: 'done', at, outcome: message.outcome, ms: message.ms, bytes });
      }
    };
    // An out-of-memory worker or an uncaught error escaping the case: the worker dies, the case is a crash.
    const onError = (error: Error) => finish({ kind: 'died', at, message: `worker died: ${error.message}`, bytes });
    const onExit = (code: number) => finish({ kind: 'died', at, message: `worker exited with code ${code}`, bytes });
    const finish = (result: Supervised) => {
      clearInterval(watchdog);
      worker.off('message', onMessage).off('error', onError).off('exit', onExit);
      resolve(result);
    };
    worker.on('message', onMessage).on('error', onError).on('exit', onExit);
    worker.postMessage({ index } satisfies ToWorker);
  });
}

interface Sabotage {
  readonly hang: number;
  readonly crash: number;
}

function startWorker(seed: number, formats: readonly FuzzFormat[], sabotage: Sabotage): Promise<Worker> {
  // The worker runs this TypeScript file: it registers tsx first, as the main thread was started with it.
  const bootstrap = `const { register } = await import(${JSON.stringify(import.meta.resolve('tsx/esm/api'))});
    register();
    await import(${JSON.stringify(import.meta.url)});`;
  const worker = new Worker(bootstrap, {
    eval: true,
    workerData: { fuzzSeed: seed, formats, sabotage },
    // Bounded heap: an importer that allocates absurdly dies here (reported as a crash) instead of swapping.
    resourceLimits: { maxOldGenerationSizeMb: 1536 },
  });
  return new Promise((resolve, reject) => {
    worker.once('message', (message: FromWorker) =>
      message.type === 'ready' ? resolve(worker) : reject(new Error('worker did not start')),
    );
    worker.once('error', reject);
  });
}

/** The mutant of case `index` and how to run it, for the formats in turn. */
async function caseMaker(formats: readonly FuzzFormat[]) {
  const { loadSample, sampleNames } = await import('../packages/gltf-io/test/fixtures/broken/samples');
  const { mutant } = await import('../packages/gltf-io/test/fixtures/broken/mutate');
  const { runCase } = await import('../packages/gltf-io/test/fixtures/broken/fuzz-case');
  const { motionMutant, motionSamples } = await import('../packages/gltf-io/test/fixtures/broken/mutateMotion');
  const { runMotionCase } = await import('../packages/gltf-io/test/fixtures/broken/motion-case');
  const gltf = formats.includes('gltf') ? sampleNames().map(loadSample) : [];
  const motion = {
    fbx: formats.includes('fbx') ? motionSamples('fbx') : [],
    bvh: formats.includes('bvh') ? motionSamples('bvh') : [],
  };
  return {
    /** Reads every sample unchanged, so that the first cases are not timed with a cold JIT. */
    async warmUp() {
      for (const sample of gltf)
        await runCase(
          sample.kind === 'glb'
            ? { kind: 'glb', bytes: sample.bytes }
            : { kind: 'gltf', text: sample.bytes, resources: new Map(sample.resources) },
        );
      for (const sample of [...motion.fbx, ...motion.bvh])
        await runMotionCase(
          sample.format === 'fbx'
            ? { kind: 'fbx', bytes: sample.bytes }
            : { kind: 'bvh', text: new TextDecoder().decode(sample.bytes) },
        );
    },
    make(seed: number, index: number) {
      const format = formats[index % formats.length];
      if (format === 'gltf') {
        const m = mutant(gltf, seed, index);
        return { ...m, run: (onStage?: (stage: Stage) => void) => runCase(m.input, onStage) };
      }
      const m = motionMutant(motion[format], seed, index);
      return { ...m, run: (onStage?: (stage: Stage) => void) => runMotionCase(m.input, onStage) };
    },
  };
}

async function workerMain(seed: number, formats: readonly FuzzFormat[], sabotage: Sabotage): Promise<void> {
  const cases = await caseMaker(formats);
  await cases.warmUp();
  const port = parentPort!;
  // A throw here must stay unhandled: it ends the worker, which the parent reports as the case's crash.
  port.on('message', ({ index }: ToWorker) => void runOne(index));
  async function runOne(index: number): Promise<void> {
    const t = performance.now();
    const m = cases.make(seed, index);
    port.postMessage({ type: 'start', index, sample: m.sample, op: m.op, bytes: m.bytes } satisfies FromWorker);
    const onStage = (stage: Stage) => port.postMessage({ type: 'stage', index, stage } satisfies FromWorker);
    if (index === sabotage.hang) for (;;);
    if (index === sabotage.crash) throw new TypeError('sabotaged case');
    const outcome = await m.run(onStage);
    port.postMessage({ type: 'done', index, outcome, ms: performance.now() - t } satisfies FromWorker);
  }
  port.postMessage({ type: 'ready' } satisfies FromWorker);
}

/** Replays one case in this thread, printing what it did and what came out. */
async function replay(seed: number, index: number, formats: readonly FuzzFormat[]): Promise<void> {
  const m = (await caseMaker(formats)).make(seed, index);
  console.log(`case ${index} (seed ${seed}): ${m.sample}: ${m.op}`);
  console.log(JSON.stringify(await m.run((stage) => console.log(`  ${stage}…`)), null, 2));
}

/** Checks the harness itself: a looping case is reported as a hang, a throwing one as a crash, the rest run. */
async function selftest(seed: number): Promise<void> {
  const report = await runFuzz({ count: 4, seed, timeLimitMs: 500, sabotageHang: 1, sabotageCrash: 2 });
  const ok = report.hangs.map((h) => h.index).join() === '1' && report.crashes.map((c) => c.index).join() === '2';
  console.log(
    `fuzz-gltf selftest: hangs [${report.hangs.map((h) => h.index).join()}], crashes [${report.crashes.map((c) => c.index).join()}]: ${ok ? 'ok' : 'FAILED'}`,
  );
  process.exitCode = ok ? 0 : 1;
}

function flag(args: string[], name: string, fallback: number): number {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const value = Number(args[i + 1]);
  if (!Number.isInteger(value) || value < 0) {
    console.error(`${name} needs a non-negative integer`);
    process.exit(2);
  }
  return value;
}

function formatsFlag(args: string[]): readonly FuzzFormat[] {
  const i = args.indexOf('--formats');
  if (i < 0) return FUZZ_FORMATS;
  const list = (args[i + 1] ?? '').split(',');
  if (list.length === 0 || !list.every((f): f is FuzzFormat => (FUZZ_FORMATS as readonly string[]).includes(f))) {
    console.error(`--formats takes a comma-separated list of ${FUZZ_FORMATS.join(', ')}`);
    process.exit(2);
  }
  return list;
}

async function main(): Promise<void> {
  const args = process.argv.slice(2);
  if (args.includes('--help')) {
    console.log(
      'usage: npx tsx scripts/fuzz-gltf.ts [--count N=1000] [--seed S=1] [--formats gltf,fbx,bvh] [--time-limit MS=2000] [--only INDEX] [--selftest]',
    );
    return;
  }
  const seed = flag(args, '--seed', 1);
  const formats = formatsFlag(args);
  if (args.includes('--only')) return replay(seed, flag(args, '--only', 0), formats);
  if (args.includes('--selftest')) return selftest(seed);
  const count = flag(args, '--count', 1000);
  const report = await runFuzz({
    count,
    seed,
    formats,
    timeLimitMs: flag(args, '--time-limit', 2000),
    onProgress: (done) => {
      if (done % 100 === 0) process.stderr.write(`  ${done}/${count}\n`);
    },
  });
  const codes = Object.entries(report.rejected)
    .sort((a, b) => b[1] - a[1])
    .map(([code, n]) => `${code} ${n}`)
    .join(', ');
  console.log(
    `fuzz-gltf: seed ${report.seed}, ${report.cases} cases (${formats.join(', ')}) in ${report.seconds.toFixed(1)} s (slowest ${report.slowestMs.toFixed(0)} ms)`,
  );
  console.log(
    `  accepted ${report.accepted}; rejected with a typed error ${report.cases - report.accepted - report.crashes.length - report.hangs.length} (${codes})`,
  );
  console.log(`  crashes ${report.crashes.length}, hangs ${report.hangs.length}`);
  console.log(
    `  RSS ${report.baselineRssMb.toFixed(0)} MB before the first case, peak ${report.peakRssMb.toFixed(0)} MB (+${Math.max(0, report.peakRssMb - report.baselineRssMb).toFixed(0)} MB; largest input ${report.largestInputMb.toFixed(1)} MB)`,
  );
  for (const f of [...report.crashes, ...report.hangs]) {
    console.log(
      `  ${report.crashes.includes(f) ? 'CRASH' : 'HANG'} case ${f.index} (${f.sample}: ${f.op}) in ${f.stage}: ${f.message}`,
    );
    console.log(
      `    replay: npx tsx scripts/fuzz-gltf.ts --seed ${report.seed} --formats ${formats.join()} --only ${f.index}`,
    );
  }
  process.exitCode = report.crashes.length + report.hangs.length > 0 ? 1 : 0;
}

if (!isMainThread && (workerData as { fuzzSeed?: number } | null)?.fuzzSeed !== undefined) {
  const data = workerData as { fuzzSeed: number; formats: readonly FuzzFormat[]; sabotage: Sabotage };
  await workerMain(data.fuzzSeed, data.formats, data.sabotage);
} else if (isMainThread && process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  await main();
}
