// Helpers for the end-to-end journey (journey.spec.ts): the guide's screenshots, the `rig` command line,
// the figure's silhouette in the viewport, and the vertex inspector of Weight Paint mode.
import { expect, type Locator, type Page } from '@playwright/test';
import { execFile } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { viewportImage } from './editorHelpers';

export const REPO = fileURLToPath(new URL('../../', import.meta.url));
/**
 * The guide's pictures as this run took them, in Playwright's output folder (ignored by git, emptied at the start
 * of each run); `npm run docs:screenshots` runs the journey and copies them into docs/getting-started/.
 */
export const SHOTS = fileURLToPath(new URL('../test-results/screenshots/', import.meta.url));

/** Saves the whole window (1280×800) as <SHOTS>/<name>.png, with the mouse's paint circle hidden. */
export async function shoot(page: Page, name: string): Promise<void> {
  mkdirSync(SHOTS, { recursive: true });
  // The circle (paintViewport.ts) shows and hides itself by inline style, which only !important overrides.
  await page.screenshot({
    path: `${SHOTS}${name}.png`,
    animations: 'disabled',
    style: '.paint-cursor { display: none !important; }',
  });
}

/** Runs `npm run rig -- <args>` from the repository root and returns what it printed. */
export async function rig(args: readonly string[]): Promise<string> {
  const { stdout } = await promisify(execFile)('npm', ['run', '--silent', 'rig', '--', ...args], {
    cwd: REPO,
    maxBuffer: 64 << 20,
  });
  return stdout;
}

/** One row of the figure's silhouette in CSS pixels of the canvas: its leftmost and rightmost figure pixel. */
export interface SilhouetteRow {
  readonly y: number;
  readonly left: number;
  readonly right: number;
}

/**
 * The figure's silhouette, row by row (CSS pixels of the canvas, every second row and column), read from the
 * canvas: a pixel belongs to the figure when it differs from the top-left corner's background colour.
 */
export async function silhouette(page: Page): Promise<SilhouetteRow[]> {
  const { width: w, height: h, data: d } = await viewportImage(page, { scale: 0.5 });
  const rows: SilhouetteRow[] = [];
  for (let y = 0; y < h; y++) {
    let left = -1,
      right = -1;
    for (let x = 0; x < w; x++) {
      const o = 4 * (y * w + x);
      if (Math.abs(d[o] - d[0]) + Math.abs(d[o + 1] - d[1]) + Math.abs(d[o + 2] - d[2]) <= 30) continue;
      if (left < 0) left = x;
      right = x;
    }
    if (left >= 0) rows.push({ y: 2 * y, left: 2 * left, right: 2 * right });
  }
  return rows;
}

/**
 * Alt+click at a page point in Weight Paint mode: the vertex inspector shows the vertex under it. Returns the
 * vertex, the weight of `bone` there, and its field (for polling after an undo).
 */
export async function inspectVertex(
  page: Page,
  x: number,
  y: number,
  bone: string,
): Promise<{ vertex: number; weight: number; field: Locator }> {
  // A status left from an earlier pick names that pick's vertex (perhaps this very one): clear it first, so
  // that the status awaited below is this pick's.
  const status = page.getByRole('status').filter({ hasText: /^Inspecting vertex \d+/ });
  await page.evaluate(() =>
    (window as unknown as { bonework: { store: { getState(): { setStatus(s: string): void } } } }).bonework.store
      .getState()
      .setStatus(''),
  );
  await expect(status).toHaveCount(0);
  await page.mouse.move(x, y);
  await page.keyboard.down('Alt');
  await page.mouse.down();
  await page.mouse.up();
  await page.keyboard.up('Alt');
  // The status bar names the vertex picked; the inspector shows it once it has drawn.
  const vertex = Number(/(\d+)/.exec(await status.innerText())![1]);
  const inspector = page.getByRole('region', { name: 'Vertex inspector' });
  await expect(inspector.getByRole('heading')).toHaveText(`Vertex ${vertex}`);
  const field = inspector.getByLabel(`Weight of ${bone}`);
  return { vertex, weight: Number(await field.inputValue()), field };
}

/** The mesh statistics table's totals: influences summed over its rows (primitives), joints the most any row has. */
export async function meshStats(page: Page): Promise<{ influences: number; joints: number }> {
  const rows = page.getByRole('region', { name: 'Mesh statistics' }).locator('tbody tr');
  let influences = 0,
    joints = 0;
  for (const row of await rows.all()) {
    const cells = await row.locator('td').allInnerTexts();
    influences += Number(cells[1].replaceAll(',', ''));
    joints = Math.max(joints, Number(cells[2]));
  }
  return { influences, joints };
}
