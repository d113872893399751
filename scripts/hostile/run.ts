// Runs one hostile case in a child process and measures it from outside: wall and CPU time, peak RSS, the
// outcome. The child (`node --import tsx scripts/hostile/run.ts CASE TOOL`) generates the case, then runs one
// tool on it: `import` (importGltf), `three` (three.js GLTFLoader.parse, the peer) or `rig:<command>` (the CLI on
// the files written to a temporary folder). It prints one JSON line: { outcome, message, ms, cpuMs }.
// The parent kills a child that runs past its time limit or grows past its memory limit, so a case that
// would take the machine down is reported as such instead.
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { HOSTILE_CASES, type HostileCase } from './cases';

export type Tool = 'import' | 'three' | `rig:${'info' | 'validate' | 'convert' | 'pose' | 'autoweights'}`;

export interface CaseRun {
  /** opened: the tool read the file; refused: a clear error; crash: any other exception or exit; killed: over a limit. */
  readonly outcome: 'opened' | 'refused' | 'crash' | 'killed';
  /** The error (first line), or why the child was killed. */
  readonly message: string;
  /** Wall and CPU time of the tool alone (not the generation), from inside the child; the wall time at kill. */
  readonly ms: number;
  readonly cpuMs: number;
  /** Peak resident memory of the whole child (generation included), from /proc or resourceUsage. */
  readonly peakRssMb: number;
  /** What an opened file holds, to compare the tools: vertices of all triangle primitives, and clips. */
  readonly summary?: { readonly vertices: number; readonly clips: number };
}

export interface RunLimits {
  readonly timeoutMs: number;
  readonly rssLimitMb: number;
}

/** Spawns a child for `caseName` × `tool` and resolves to what happened; never rejects. */
export function runInChild(caseName: string, tool: Tool, limits: RunLimits): Promise<CaseRun> {
  const script = resolve(import.meta.dirname, 'run.ts');
  const child = spawn(process.execPath, ['--import', 'tsx', script, caseName, tool], {
    stdio: ['ignore', 'pipe', 'pipe'],
    cwd: resolve(import.meta.dirname, '../..'),
  });
  let stdout = '';
  let stderr = '';
  child.stdout.on('data', (chunk) => (stdout += chunk));
  child.stderr.on('data', (chunk) => (stderr += chunk));
  const started = performance.now();
  let peakKb = 0;
  let killed = '';
  const poll = setInterval(() => {
    const status = procStatus(child.pid);
    if (!status) return;
    peakKb = Math.max(peakKb, status.hwmKb);
    if (status.rssKb / 1024 > limits.rssLimitMb && !killed) {
      killed = `over ${limits.rssLimitMb} MB of memory`;
      child.kill('SIGKILL');
    }
  }, 20);
  const timer = setTimeout(() => {
    killed ||= `over ${limits.timeoutMs / 1000} s`;
    child.kill('SIGKILL');
  }, limits.timeoutMs);
  return new Promise((done) => {
    child.on('close', (code) => {
      clearInterval(poll);
      clearTimeout(timer);
      const wallMs = performance.now() - started;
      const line = stdout.trim().split('\n').at(-1) ?? '';
      let report: Omit<CaseRun, 'peakRssMb'> & { maxRssKb: number };
      try {
        report = JSON.parse(line) as typeof report;
      } catch {
        const message = killed || `exit ${code}: ${stderr.trim().split('\n').slice(-3).join(' ').slice(0, 200)}`;
        done({ outcome: killed ? 'killed' : 'crash', message, ms: wallMs, cpuMs: NaN, peakRssMb: peakKb / 1024 });
        return;
      }
      const { maxRssKb, ...rest } = report;
      done({ ...rest, peakRssMb: Math.max(peakKb, maxRssKb) / 1024 });
    });
  });
}

function procStatus(pid: number | undefined): { rssKb: number; hwmKb: number } | null {
  if (pid === undefined) return null;
  try {
    const text = readFileSync(`/proc/${pid}/status`, 'utf8');
    const kb = (key: string) => Number(new RegExp(`^${key}:\\s+(\\d+)`, 'm').exec(text)?.[1] ?? 0);
    return { rssKb: kb('VmRSS'), hwmKb: kb('VmHWM') };
  } catch {
    return null;
  }
}

// ---- the child ----

async function child(caseName: string, tool: Tool): Promise<void> {
  const found = HOSTILE_CASES.find((c) => c.name === caseName);
  if (!found) throw new Error(`no hostile case "${caseName}"`);
  const files = found.files();
  // Load the code first: tsx compiling it on first import is not the case's time.
  if (tool === 'three') await import('three/examples/jsm/loaders/GLTFLoader.js');
  else await Promise.all([import('../../packages/gltf-io/src/index'), import('../../packages/gltf-io/src/cli/rig')]);
  const cpu0 = process.cpuUsage();
  const t0 = performance.now();
  let outcome: CaseRun['outcome'];
  let message: string;
  let summary: CaseRun['summary'];
  try {
    const result = await runTool(found, files, tool);
    message = typeof result === 'string' ? result : result.message;
    if (typeof result !== 'string') summary = result.summary;
    outcome = 'opened';
  } catch (error) {
    const { GltfError } = await import('../../packages/gltf-io/src/errors');
    outcome = error instanceof GltfError || error instanceof RefusedError ? 'refused' : 'crash';
    message = String((error as Error)?.message ?? error)
      .split('\n')[0]
      .slice(0, 300);
    if (outcome === 'crash') message = `${(error as Error)?.name ?? 'throw'}: ${message}`;
  }
  const ms = performance.now() - t0;
  const cpu = process.cpuUsage(cpu0);
  const maxRssKb = process.resourceUsage().maxRSS;
  const cpuMs = (cpu.user + cpu.system) / 1000;
  process.stdout.write(JSON.stringify({ outcome, message, ms, cpuMs, maxRssKb, summary }) + '\n');
}

/** A CLI exit 1 with its one-line message. */
class RefusedError extends Error {}

type ToolResult = string | { readonly message: string; readonly summary: NonNullable<CaseRun['summary']> };

async function runTool(
  found: HostileCase,
  files: { name: string; bytes: Uint8Array }[],
  tool: Tool,
): Promise<ToolResult> {
  if (tool === 'import') {
    const { importGltf } = await import('../../packages/gltf-io/src/index');
    const [main, ...rest] = files;
    const input = main.name.endsWith('.glb')
      ? main.bytes
      : { json: new TextDecoder().decode(main.bytes), resources: new Map(rest.map((f) => [f.name, f.bytes])) };
    const { document, warnings } = await importGltf(input);
    const vertices = document.meshes.reduce((n, m) => n + m.primitives.reduce((k, p) => k + p.vertexCount, 0), 0);
    return {
      message: `${document.skeleton.bones.length} bones, ${document.clips.length} clips${warnings.length ? `; warning: ${warnings[0]}` : ''}`,
      summary: { vertices, clips: document.clips.length },
    };
  }
  if (tool === 'three') return runThree(files);
  const command = tool.slice(4);
  const dir = mkdtempSync(join(tmpdir(), `hostile-${found.name}-`));
  try {
    for (const file of files) writeFileSync(join(dir, file.name), file.bytes);
    const input = join(dir, files[0].name);
    const argv =
      command === 'convert'
        ? [command, input, join(dir, 'out.glb')]
        : command === 'autoweights'
          ? [command, input, join(dir, 'out.glb'), '--method', 'nearest']
          : [command, input];
    const { runRig } = await import('../../packages/gltf-io/src/cli/rig');
    const out: string[] = [];
    const err: string[] = [];
    const code = await runRig(argv, { out: (t) => void out.push(t), err: (t) => void err.push(t) });
    if (command === 'validate') {
      // validate reports a broken file on stdout with exit 1: a clear line is a refusal, a stack trace a crash.
      const lines = out.join('\n').split('\n');
      if (lines.some((l) => /^\s+at /.test(l) || /Maximum call stack|RangeError/.test(l)))
        throw new Error(`raw trace: ${lines.find((l) => /stack|Error/.test(l))}`);
      const summary = lines.filter((l) => /^(bonework|khronos): \d+ error/.test(l)).join('; ');
      if (code === 1) throw new RefusedError(`${lines.find((l) => / error: /.test(l)) ?? ''} (${summary})`);
      return summary;
    }
    if (code === 1) throw new RefusedError(err[0] ?? 'exit 1');
    if (code !== 0) throw new Error(`exit ${code}: ${err[0]}`);
    return (err[0] ?? out[0] ?? '').slice(0, 200);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** three.js GLTFLoader.parse, as a user of three would open the file (a .gltf is handed over as one GLB). */
async function runThree(files: { name: string; bytes: Uint8Array }[]): Promise<ToolResult> {
  const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
  const [main, ...rest] = files;
  let bytes = main.bytes;
  if (main.name.endsWith('.gltf')) {
    const json = JSON.parse(new TextDecoder().decode(bytes)) as { buffers: { uri?: string }[] };
    const bin = rest.find((f) => f.name === json.buffers[0].uri)!.bytes;
    delete json.buffers[0].uri;
    bytes = packGlb(JSON.stringify(json), bin);
  }
  const gltf = await new GLTFLoader().parseAsync(bytes.slice().buffer, '');
  let objects = 0;
  let vertices = 0;
  gltf.scene.traverse((object) => {
    objects++;
    const mesh = object as import('three').Mesh;
    if (mesh.isMesh && mesh.geometry.attributes.position) vertices += mesh.geometry.attributes.position.count;
  });
  return {
    message: `${objects} objects, ${gltf.animations.length} clips`,
    summary: { vertices, clips: gltf.animations.length },
  };
}

function packGlb(text: string, bin: Uint8Array): Uint8Array {
  const json = new TextEncoder().encode(text);
  const jsonLength = Math.ceil(json.length / 4) * 4;
  const binLength = Math.ceil(bin.length / 4) * 4;
  const out = new Uint8Array(28 + jsonLength + binLength);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, out.length, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(json, 20);
  out.fill(0x20, 20 + json.length, 20 + jsonLength);
  view.setUint32(20 + jsonLength, binLength, true);
  view.setUint32(24 + jsonLength, 0x004e4942, true);
  out.set(bin, 28 + jsonLength);
  return out;
}

const isMain = process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href;
if (isMain) {
  const [caseName, tool] = process.argv.slice(2);
  if (process.argv.includes('--parent')) {
    // Probe from a shell: `npx tsx scripts/hostile/run.ts CASE|all TOOL --parent`
    const names = caseName === 'all' ? HOSTILE_CASES.map((c) => c.name) : [caseName];
    for (const name of names) {
      const r = await runInChild(name, tool as Tool, { timeoutMs: 60_000, rssLimitMb: 3000 });
      console.log(
        `${name.padEnd(34)} ${tool.padEnd(16)} ${r.outcome.padEnd(8)} ${(r.ms / 1000).toFixed(2).padStart(6)} s ` +
          `${r.peakRssMb.toFixed(0).padStart(5)} MB  ${r.message}`,
      );
    }
  } else await child(caseName, tool as Tool);
}
