// Renderer frame times in headless Chromium (SwiftShader, the flags of e2e/playwright.config.ts):
// Fox and BrainStem animated, and a 100k-vertex 200-bone synthetic rig, ours vs three.js in the same run.
// SwiftShader rasterizes on the CPU, so these figures are dominated by it, not by a real GPU.
import { chromium, type Browser, type CDPSession, type Page } from '@playwright/test';
import { createServer, type ViteDevServer } from 'vite';
import { fileURLToPath } from 'node:url';
import type { AddressInfo } from 'node:net';
import config from '../playwright.config';
import type { Benchmark, BenchResult } from '../../scripts/bench-types';

const FRAMES = 40;
const BATCHES = 7;

interface Session {
  readonly server: ViteDevServer;
  readonly browser: Browser;
  readonly base: string;
}

let session: Promise<Session> | null = null;

/** The harness server and browser, started on first use and shared by the benchmarks of this file. */
function open(): Promise<Session> {
  session ??= (async () => {
    const server = await createServer({
      configFile: fileURLToPath(new URL('../harness/vite.config.ts', import.meta.url)),
      server: { port: 0, strictPort: false },
      // Pre-bundle what the bench page imports before any page asks: a dependency discovered mid-load
      // makes Vite reload the page.
      optimizeDeps: {
        entries: ['renderer-bench.html'],
        include: [
          'three',
          'three/examples/jsm/loaders/GLTFLoader.js',
          'twgl.js',
          'gl-matrix',
          '@gltf-transform/core',
          '@gltf-transform/extensions',
          '@gltf-transform/functions',
        ],
      },
      logLevel: 'warn',
    });
    await server.listen();
    const port = (server.httpServer!.address() as AddressInfo).port;
    const browser = await chromium.launch(config.use?.launchOptions);
    return { server, browser, base: `http://localhost:${port}` };
  })();
  return session;
}

/** Stops the server and browser after the last benchmark, so the bench process can exit. */
async function close(): Promise<void> {
  if (!session) return;
  const { server, browser } = await session;
  session = null;
  await browser.close();
  await server.close();
}

/** A fresh bench page set up for one engine and model. */
async function benchPage(engine: 'ours' | 'three', model: string): Promise<Page> {
  const { browser, base } = await open();
  const page = await browser.newPage({ viewport: { width: 600, height: 600 } });
  // A first load may be cut short by Vite re-optimizing dependencies (it reloads the page): retry once.
  for (let attempt = 0; ; attempt++) {
    try {
      await page.goto(`${base}/renderer-bench.html`, { waitUntil: 'networkidle', timeout: 120_000 }); // Vite transforms on first load: slow on a loaded machine
      await page.waitForFunction(() => document.title === 'renderer bench ready', null, { timeout: 120_000 });
      await page.evaluate(([e, m]) => window.bench.setup(e as 'ours' | 'three', m), [engine, model]);
      return page;
    } catch (error) {
      if (attempt > 0) {
        await page.close();
        throw error;
      }
    }
  }
}

/**
 * CPU seconds so far of the browser's renderer and GPU processes (SwiftShader draws in the GPU process), from
 * Chromium's own process accounting (10 ms resolution): what a frame costs the machine, whatever else runs on it.
 */
async function drawingCpuSeconds(cdp: CDPSession): Promise<number> {
  const { processInfo } = (await cdp.send('SystemInfo.getProcessInfo')) as {
    processInfo: { type: string; cpuTime: number }[];
  };
  return processInfo.filter((p) => p.type === 'renderer' || p.type === 'GPU').reduce((sum, p) => sum + p.cpuTime, 0);
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

/**
 * Ours and three.js on one model, each in its own page of one browser, in interleaved batches (who goes first
 * alternates): the median CPU and wall milliseconds per frame of each. The idle page costs next to nothing
 * while the other draws.
 */
async function frameTimes(model: string): Promise<{ cpu: [number, number]; wall: [number, number] }> {
  const { browser } = await open();
  const pages = [await benchPage('ours', model), await benchPage('three', model)];
  const cdp = await browser.newBrowserCDPSession();
  try {
    const cpu: number[][] = [[], []];
    const wall: number[][] = [[], []];
    for (const page of pages) await page.evaluate((frames) => window.bench.run(frames), 5);
    for (let batch = 0; batch < BATCHES; batch++) {
      for (const k of batch % 2 ? [1, 0] : [0, 1]) {
        const before = await drawingCpuSeconds(cdp);
        wall[k].push(await pages[k].evaluate((frames) => window.bench.run(frames), FRAMES));
        cpu[k].push(((await drawingCpuSeconds(cdp)) - before) * (1000 / FRAMES));
      }
    }
    return { cpu: [median(cpu[0]), median(cpu[1])], wall: [median(wall[0]), median(wall[1])] };
  } finally {
    await cdp.detach();
    for (const page of pages) await page.close();
  }
}

/**
 * The onion skin's cost on one model: frames with 2 ghosts each side (meshes, or bones only) against the same
 * frames without, in one page, in interleaved batches (the median of each): the peer is the frame without ghosts.
 */
async function onionCost(model: string, bonesOnly: boolean): Promise<{ ghosts: number; plain: number }> {
  const page = await benchPage('ours', model);
  try {
    const ghosts: number[] = [];
    const plain: number[] = [];
    for (let batch = 0; batch < 4; batch++) {
      for (const on of batch % 2 ? [false, true] : [true, false]) {
        await page.evaluate(([n, b]) => window.bench.onionSkin(n as number, b as boolean), [on ? 2 : 0, bonesOnly]);
        // From 0.5 s, so the ghosts before the playhead are inside the clip.
        (on ? ghosts : plain).push(await page.evaluate((frames) => window.bench.run(frames, 0.5), FRAMES));
      }
    }
    return { ghosts: median(ghosts), plain: median(plain) };
  } finally {
    await page.close();
  }
}

function onionComparison(name: string, model: string, bonesOnly: boolean, note: string): Benchmark {
  return {
    name,
    async run(): Promise<BenchResult> {
      try {
        const { ghosts, plain } = await onionCost(model, bonesOnly);
        return { ours: ghosts, peer: plain, unit: 'ms/frame', higherIsBetter: false, note };
      } finally {
        await close();
      }
    },
  };
}

function comparison(name: string, model: string, note: string): Benchmark {
  return {
    name,
    async run(): Promise<BenchResult> {
      try {
        const { cpu, wall } = await frameTimes(model);
        return {
          ours: cpu[0],
          peer: cpu[1],
          unit: 'CPU ms/frame',
          higherIsBetter: false,
          note: `${note}; CPU of the renderer + GPU processes, median of ${BATCHES} interleaved batches of ${FRAMES} frames; wall ${wall[0].toFixed(1)} vs ${wall[1].toFixed(1)} ms`,
        };
      } finally {
        // Each benchmark may run alone (name filter), so each leaves nothing running; the next one restarts.
        await close();
      }
    },
  };
}

const size = '512×512, SwiftShader';
export const benchmarks: Benchmark[] = [
  comparison(
    'render.fox',
    '/assets/Fox/glTF-Binary/Fox.glb',
    `Fox 1.7k verts animated, ${size}; peer three.js Lambert + AnimationMixer`,
  ),
  comparison(
    'render.brainstem',
    '/assets/BrainStem/glTF-Binary/BrainStem.glb',
    `BrainStem 34k verts 59 primitives, ${size}; peer three.js`,
  ),
  comparison(
    'render.synthetic-100k-200',
    'synthetic',
    `100k verts 200 bones swaying, ${size}; peer three.js SkinnedMesh`,
  ),
  // Issue 18: the ghosts of bones-only mode cost ≤ 20 % of a frame (ratio ≤ 1.2).
  onionComparison(
    'render.onion.fox-mesh',
    '/assets/Fox/glTF-Binary/Fox.glb',
    false,
    `Fox, 4 mesh ghosts; peer the same frame without`,
  ),
  onionComparison(
    'render.onion.fox-bones',
    '/assets/Fox/glTF-Binary/Fox.glb',
    true,
    `Fox, 4 bone ghosts (target ≤ 1.2); peer without`,
  ),
  onionComparison(
    'render.onion.synthetic-50k-mesh',
    'synthetic-50k',
    false,
    `50k verts 200 bones, 4 mesh ghosts; peer without`,
  ),
  onionComparison(
    'render.onion.synthetic-50k-bones',
    'synthetic-50k',
    true,
    `50k verts, 4 bone ghosts (target ≤ 1.2); peer without`,
  ),
];
