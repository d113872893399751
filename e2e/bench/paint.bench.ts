// Frame rate while weight painting a 50k-vertex skinned tube in headless Chromium (SwiftShader, the flags
// of e2e/playwright.config.ts): a stroke of dabs through the editor's path, renderer.pick → paint `dab` →
// renderer.updateSkinWeights of the changed range → render (e2e/harness/paint-bench/bench.ts).
// SwiftShader rasterizes on the CPU, so the frame rate is dominated by it, not by a real GPU. No peer.
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { fileURLToPath } from 'node:url';
import type { AddressInfo } from 'node:net';
import config from '../playwright.config';
import type { Benchmark, BenchResult } from '../../scripts/bench-types';

const DABS = 120;

interface StrokeFigures {
  readonly fps: number;
  readonly dabMedianMs: number;
  readonly hits: number;
  readonly changed: number;
  readonly vertices: number;
}

/** One stroke in a fresh server, browser and page (each benchmark may run alone, and leaves nothing running). */
async function paintStroke(): Promise<StrokeFigures> {
  const server = await createServer({
    configFile: fileURLToPath(new URL('../harness/vite.config.ts', import.meta.url)),
    server: { port: 0, strictPort: false },
    // Pre-bundle before any page asks: a dependency discovered mid-load makes Vite reload the page.
    optimizeDeps: { entries: ['paint-bench.html'], include: ['twgl.js', 'gl-matrix'] },
    logLevel: 'warn',
  });
  await server.listen();
  const browser = await chromium.launch(config.use?.launchOptions);
  try {
    const port = (server.httpServer!.address() as AddressInfo).port;
    const page = await browser.newPage({ viewport: { width: 600, height: 600 } });
    // A first load may be cut short by Vite re-optimizing dependencies (it reloads the page): retry once.
    for (let attempt = 0; ; attempt++) {
      try {
        await page.goto(`http://localhost:${port}/paint-bench.html`, { waitUntil: 'networkidle', timeout: 120_000 }); // Vite transforms on first load: slow on a loaded machine
        await page.waitForFunction(() => document.title === 'paint bench ready', null, { timeout: 120_000 });
        break;
      } catch (error) {
        if (attempt > 0) throw error;
      }
    }
    const figures = await page.evaluate((dabs) => window.paintBench.run(dabs), DABS);
    if (figures.hits < DABS * 0.9) throw new Error(`the stroke missed the mesh: ${figures.hits} of ${DABS} dabs hit`);
    return figures;
  } finally {
    await browser.close();
    await server.close();
  }
}

/** Both figures come from one stroke; the second benchmark reuses the first's when they run together. */
let last: Promise<StrokeFigures> | null = null;
const stroke = (fresh: boolean) => (fresh || !last ? (last = paintStroke()) : last);

const describe = (f: StrokeFigures) =>
  `${f.vertices.toLocaleString('en')} verts, 20 bones, ${DABS} dabs (${f.hits} hit, ${f.changed.toLocaleString('en')}-vertex range painted), 512×512 heat-map, SwiftShader renders on the CPU`;

export const benchmarks: Benchmark[] = [
  {
    name: 'paint.fps.50k',
    async run(): Promise<BenchResult> {
      const f = await stroke(true);
      return {
        ours: f.fps,
        peer: null,
        unit: 'fps',
        higherIsBetter: true,
        note: `frames of pick + dab + upload + render + finish; ${describe(f)}`,
      };
    },
  },
  {
    name: 'paint.dab.browser.50k',
    async run(): Promise<BenchResult> {
      const f = await stroke(false);
      last = null;
      return {
        ours: f.dabMedianMs,
        peer: null,
        unit: 'ms/dab',
        higherIsBetter: false,
        note: `median pick + dab + updateSkinWeights, render excluded; ${describe(f)}`,
      };
    },
  },
];
