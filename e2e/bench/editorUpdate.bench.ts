// What an edit costs the editor after the command: the incremental update (a new RigRuntime and
// renderer.setDocument keeping by identity what did not change; a dab uploads its painted range) against a
// full rebuild (a new runtime, every mesh and image uploaded and decoded again), in headless Chromium with
// SwiftShader, on a 100k-vertex / 100-bone skinned cylinder with a 1,024² texture
// (e2e/harness/update-bench/bench.ts). Batches of ours and the peer's interleave; medians; the draw is not
// counted; both must draw the same picture. Target: ours ≤ 5 % of the rebuild and ≤ 4 ms.
import { chromium, type Page } from '@playwright/test';
import { createServer, type ViteDevServer } from 'vite';
import { fileURLToPath } from 'node:url';
import type { AddressInfo } from 'node:net';
import config from '../playwright.config';
import type { Benchmark, BenchResult } from '../../scripts/bench-types';
import type { Edit } from '../harness/update-bench/bench';

const BATCHES = 8;
const PER_BATCH = 8;

let session: Promise<{ page: Page; close(): Promise<void> }> | null = null;
let pending = 0;

async function open(): Promise<{ page: Page; close(): Promise<void> }> {
  const server: ViteDevServer = await createServer({
    configFile: fileURLToPath(new URL('../harness/vite.config.ts', import.meta.url)),
    server: { port: 0, strictPort: false },
    optimizeDeps: { entries: ['update-bench.html'], include: ['twgl.js', 'gl-matrix'] },
    logLevel: 'warn',
  });
  await server.listen();
  const browser = await chromium.launch(config.use?.launchOptions);
  const close = async () => {
    await browser.close();
    await server.close();
  };
  try {
    const port = (server.httpServer!.address() as AddressInfo).port;
    const page = await browser.newPage({ viewport: { width: 512, height: 512 } });
    for (let attempt = 0; ; attempt++) {
      try {
        await page.goto(`http://localhost:${port}/update-bench.html`, { waitUntil: 'networkidle', timeout: 120_000 });
        await page.waitForFunction(() => document.title === 'update bench ready', null, { timeout: 120_000 });
        break;
      } catch (error) {
        if (attempt > 0) throw error;
      }
    }
    await page.evaluate(() => window.updateBench.setup());
    return { page, close };
  } catch (error) {
    await close();
    throw error;
  }
}

const EDITS: { name: string; edit: Edit; what: string }[] = [
  { name: 'rename', edit: 'rename', what: 'rename a bone' },
  { name: 'move-joint', edit: 'move-joint', what: 'one pointer move of an Edit-mode joint drag' },
  { name: 'paint-dab', edit: 'paint-dab', what: 'one dab, 2,000 vertices repainted' },
  { name: 'autosave', edit: 'autosave', what: 'the autosave write after a rename (IndexedDB)' },
];

/** One browser for the rows that run together; closed after the last. */
async function measure(edit: Edit) {
  pending++;
  session ??= open();
  const { page, close } = await session;
  try {
    return await page.evaluate(([kind, batches, perBatch]) => window.updateBench.run(kind, batches, perBatch), [
      edit,
      BATCHES,
      PER_BATCH,
    ] as const);
  } finally {
    if (--pending === 0) {
      session = null;
      await close();
    }
  }
}

export const benchmarks: Benchmark[] = EDITS.map(({ name, edit, what }): Benchmark => ({
  name: `editor.update.${name}`,
  async run(): Promise<BenchResult> {
    const r = await measure(edit);
    if (r.differing > 0.001 * r.lit)
      throw new Error(`the incremental update drew ${r.differing} pixels unlike the rebuild`);
    return {
      ours: r.ours,
      peer: r.peer,
      unit: 'ms',
      higherIsBetter: false,
      note: `${what}; peer: ${edit === 'autosave' ? 'the whole document written again' : 'full rebuild of runtime + GPU upload + image decode'}; ${r.vertices.toLocaleString('en')} verts, ${r.bones} bones, 1,024² texture; medians of ${r.samples[0]}/${r.samples[1]} interleaved; same picture (${r.differing} px differ); target ≤ 5 %, ≤ 4 ms`,
    };
  },
}));
