// Helpers for the end-to-end journey (journey.spec.ts): the guide's screenshots, the `rig` command line,
// the figure's silhouette in the viewport, and the vertex inspector of Weight Paint mode.
import { expect, type Locator, type Page } from '@playwright/test';
import { execFile } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';

export const REPO = fileURLToPath(new URL('../../', import.meta.url));
/** Where the guide (docs/getting-started.md) finds its pictures: each run rewrites them. */
export const SHOTS = fileURLToPath(new URL('../../docs/getting-started/', import.meta.url));

/** Saves the whole window (1280×800) as docs/getting-started/<name>.png, with the mouse's paint circle hidden. */
export async function shoot(page: Page, name: string): Promise<void> {
  mkdirSync(SHOTS, { recursive: true });
  await page.screenshot({ path: `${SHOTS}${name}.png`, animations: 'disabled' });
}

/** Runs `npm run rig -- <args>` from the repository root and returns what it printed. */
export async function rig(args: readonly string[]): Promise<string> {
  const { stdout } = await promisify(execFile)('npm', ['run', '--silent', 'rig', '--', ...args], { cwd: REPO, maxBuffer: 64 << 20 });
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
  return page.getByRole('application', { name: 'Viewport' }).evaluate((canvas: HTMLCanvasElement) => {
    const w = Math.round(canvas.clientWidth / 2), h = Math.round(canvas.clientHeight / 2);
    const c = document.createElement('canvas');
    c.width = w;
    c.height = h;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(canvas, 0, 0, w, h);
    const d = ctx.getImageData(0, 0, w, h).data;
    const rows: { y: number; left: number; right: number }[] = [];
    for (let y = 0; y < h; y++) {
      let left = -1, right = -1;
      for (let x = 0; x < w; x++) {
        const o = 4 * (y * w + x);
        if (Math.abs(d[o] - d[0]) + Math.abs(d[o + 1] - d[1]) + Math.abs(d[o + 2] - d[2]) <= 30) continue;
        if (left < 0) left = x;
        right = x;
      }
      if (left >= 0) rows.push({ y: 2 * y, left: 2 * left, right: 2 * right });
    }
    return rows;
  });
}

/**
 * Alt+click at a page point in Weight Paint mode: the vertex inspector shows the vertex under it. Returns the
 * vertex, the weight of `bone` there, and its field (for polling after an undo).
 */
export async function inspectVertex(page: Page, x: number, y: number, bone: string): Promise<{ vertex: number; weight: number; field: Locator }> {
  await page.mouse.move(x, y);
  await page.keyboard.down('Alt');
  await page.mouse.down();
  await page.mouse.up();
  await page.keyboard.up('Alt');
  // The status bar names the vertex picked; the inspector shows it once it has drawn.
  const status = page.getByRole('status').filter({ hasText: /^Inspecting vertex \d+/ });
  const vertex = Number(/(\d+)/.exec(await status.innerText())![1]);
  const inspector = page.getByRole('region', { name: 'Vertex inspector' });
  await expect(inspector.getByRole('heading')).toHaveText(`Vertex ${vertex}`);
  const field = inspector.getByLabel(`Weight of ${bone}`);
  return { vertex, weight: Number(await field.inputValue()), field };
}

/** A number field's value. */
export async function fieldValue(page: Page, label: string): Promise<number> {
  return Number(await page.getByLabel(label, { exact: true }).inputValue());
}

/** Types a value into a number field and commits it with Enter. */
export async function setField(page: Page, label: string, value: number): Promise<void> {
  const field = page.getByLabel(label, { exact: true });
  await field.fill(String(value));
  await field.press('Enter');
}

/** The mesh statistics table's totals: influences and joints summed over its rows. */
export async function meshStats(page: Page): Promise<{ influences: number; joints: number }> {
  const rows = page.getByRole('region', { name: 'Mesh statistics' }).locator('tbody tr');
  let influences = 0, joints = 0;
  for (const row of await rows.all()) {
    const cells = await row.locator('td').allInnerTexts();
    influences += Number(cells[1].replaceAll(',', ''));
    joints = Math.max(joints, Number(cells[2]));
  }
  return { influences, joints };
}
