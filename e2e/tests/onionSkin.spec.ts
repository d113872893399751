// Seeing motion in the editor: the onion skin's ghosts change the picture and never the document (its identity,
// its revision and the exported bytes stay the same), and cost nothing while the playhead stands still; a selected
// bone's motion path is drawn over a playing clip.
import { test, expect, type Page } from '@playwright/test';
import { EDITOR_PORT } from '../playwright.config';
import { exportAs, openEditor, viewportImage } from './editorHelpers';

const EDITOR = `http://127.0.0.1:${EDITOR_PORT}/`;

interface Probe {
  readonly revision: number;
  readonly sameDocument: boolean;
  readonly sameRig: boolean;
  readonly ghostSamples: number;
  readonly pathSamples: number;
}

/** What the store and the viewport session say; `sameDocument`: the edited state is the one first seen. */
function probe(page: Page): Promise<Probe> {
  return page.evaluate(() => {
    const w = window as unknown as {
      bonework: {
        store: { getState(): { edit: { rig: unknown }; revision: number } };
        viewport: { session: { onionSkin: { samples: number }; motionPaths: { samples: number } } };
      };
      firstEdit?: { rig: unknown };
    };
    const s = w.bonework.store.getState();
    w.firstEdit ??= s.edit;
    return {
      revision: s.revision,
      sameDocument: w.firstEdit === s.edit,
      sameRig: w.firstEdit.rig === s.edit.rig,
      ghostSamples: w.bonework.viewport.session.onionSkin.samples,
      pathSamples: w.bonework.viewport.session.motionPaths.samples,
    };
  });
}

/** The drawn frame once two reads in a row agree. */
async function settled(page: Page): Promise<Buffer> {
  let last = (await viewportImage(page, { width: 320, height: 200 })).data;
  for (let i = 0; i < 30; i++) {
    await page.waitForTimeout(200);
    const now = (await viewportImage(page, { width: 320, height: 200 })).data;
    if (now.equals(last)) return now;
    last = now;
  }
  throw new Error('the viewport never settled');
}

/** Pixels that differ by more than a little between two frames, and their mean red minus blue. */
function difference(a: Buffer, b: Buffer): { changed: number; redOverBlue: number } {
  let changed = 0;
  let redOverBlue = 0;
  for (let i = 0; i < a.length; i += 4) {
    const d = Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]);
    if (d <= 12) continue;
    changed++;
    redOverBlue += b[i] - b[i + 2];
  }
  return { changed, redOverBlue: changed ? redOverBlue / changed : 0 };
}

/** Pixels that changed from `a` to something bright in `b` (a motion path's cyan line or yellow key dots). */
function brightChanges(a: Buffer, b: Buffer): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) {
    const d = Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]);
    if (d > 60 && b[i + 1] > 160 && Math.max(b[i], b[i + 2]) > 200) n++;
  }
  return n;
}

/** Pixels of a motion path's colours, which nothing else in the view has: its line's cyan, its key dots' yellow. */
function pathPixels(data: Buffer): number {
  let n = 0;
  for (let i = 0; i < data.length; i += 4) {
    const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
    if ((b > 200 && g > 170 && r < 170) || (r > 230 && g > 200 && b < 140)) n++;
  }
  return n;
}

async function pausedOnWalk(page: Page): Promise<void> {
  await openEditor(page, EDITOR);
  await page.getByLabel('Clip', { exact: true }).selectOption({ label: 'Walk' });
  const pause = page.getByRole('button', { name: 'Pause' });
  if (await pause.isVisible()) await pause.click();
  await page.getByLabel('Current frame').fill('10');
  await page.getByLabel('Current frame').press('Enter');
}

test('onion skin on and off changes the picture and not the document; a still playhead re-samples nothing', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await pausedOnWalk(page);
  const before = await probe(page);
  const plain = await settled(page);
  const exported = (await exportAs(page, 'Export GLB')).bytes;
  const afterExport = await probe(page);

  await page.getByRole('checkbox', { name: 'Onion skin' }).check();
  // Ghosts before the playhead only, so the tint of what changed is the "before" colour (orange: red over blue).
  await page.getByLabel('Ghosts after').fill('0');
  await page.getByLabel('Ghosts after').press('Enter');
  const ghosted = await settled(page);
  const diff = difference(plain, ghosted);
  expect(diff.changed).toBeGreaterThan(200);
  expect(diff.redOverBlue).toBeGreaterThan(10);

  const on = await probe(page);
  expect(on.sameDocument).toBe(true);
  expect(on.revision).toBe(afterExport.revision);
  expect(on.ghostSamples).toBeGreaterThan(before.ghostSamples);
  // Redraws that move nothing (the grid toggled twice) sample no ghost again.
  await page.getByRole('checkbox', { name: 'Grid' }).uncheck();
  await page.getByRole('checkbox', { name: 'Grid' }).check();
  await settled(page);
  expect((await probe(page)).ghostSamples).toBe(on.ghostSamples);
  // The playhead moved: the ghosts follow.
  await page.getByLabel('Current frame').fill('14');
  await page.getByLabel('Current frame').press('Enter');
  const moved = await settled(page);
  await page.getByRole('checkbox', { name: 'Onion skin' }).uncheck();
  const plainAt14 = await settled(page);
  await page.getByRole('checkbox', { name: 'Onion skin' }).check();
  await settled(page);
  expect((await probe(page)).ghostSamples).toBeGreaterThan(on.ghostSamples);
  expect(difference(ghosted, moved).changed).toBeGreaterThan(100);

  // The export is byte for byte what it was without the ghosts.
  expect((await exportAs(page, 'Export GLB')).bytes.equals(exported)).toBe(true);

  // Bones only: the ghosts' bones (lines in the same tint) instead of their meshes.
  await page.getByRole('checkbox', { name: 'Bones only' }).check();
  const bones = await settled(page);
  expect(difference(moved, bones).changed).toBeGreaterThan(50);
  expect(difference(plainAt14, bones).redOverBlue).toBeGreaterThan(3); // thin lines, blended: a weaker tint
  await page.getByRole('checkbox', { name: 'Bones only' }).uncheck();

  await page.getByLabel('Current frame').fill('10');
  await page.getByLabel('Current frame').press('Enter');
  await page.getByRole('checkbox', { name: 'Onion skin' }).uncheck();
  const off = await settled(page);
  expect(difference(plain, off).changed).toBeLessThan(20);
  const last = await probe(page);
  expect(last.sameDocument).toBe(true);
  expect(last.revision).toBe(afterExport.revision);
});

test('a selected bone’s motion path is drawn over the playing clip', async ({ page }) => {
  test.setTimeout(120_000);
  await pausedOnWalk(page);
  // A foot: in the in-place walk it swings along a loop as long as the leg.
  await page.getByRole('treeitem', { name: /^b_LeftFoot01/ }).click();
  const plain = await settled(page);
  await page.getByRole('checkbox', { name: 'Motion paths' }).check();
  const pathed = await settled(page);
  const first = await probe(page);
  expect(first.pathSamples).toBeGreaterThan(0);
  // Where the picture changed, the path's bright colours (its cyan line, its yellow key dots) are drawn.
  expect(brightChanges(plain, pathed)).toBeGreaterThan(30);

  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForTimeout(800);
  // While it plays, the path is on screen.
  const full = { scale: 1 } as const;
  expect(pathPixels((await viewportImage(page, full)).data)).toBeGreaterThan(20);
  await page.getByRole('checkbox', { name: 'Motion paths' }).uncheck();
  await page.waitForTimeout(300);
  expect(pathPixels((await viewportImage(page, full)).data)).toBeLessThan(5);
  await page.getByRole('checkbox', { name: 'Motion paths' }).check();
  // Playing moves the playhead dot only: the path is not sampled again.
  expect((await probe(page)).pathSamples).toBe(first.pathSamples);
  expect((await probe(page)).sameDocument).toBe(true);
});

test('a clip layer previews over the clip without changing the document; Bake layers adds one clip in one undo step', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await pausedOnWalk(page);
  const before = await probe(page);
  const plain = await settled(page);
  await page.getByRole('button', { name: 'Layers' }).click();
  await page.getByRole('button', { name: 'Add layer' }).click();
  await page.getByLabel('Layer 1 clip').selectOption({ label: 'Run' });
  await page.getByLabel('Layer 1 mode').selectOption({ label: 'Override' });
  await page.getByLabel('Layer 1 weight', { exact: true }).fill('0.5');
  await expect(page.getByLabel('Layer 1 weight value')).toHaveText('0.50');
  const layered = await settled(page);
  expect(difference(plain, layered).changed).toBeGreaterThan(100);
  const previewed = await probe(page);
  // The layers are the user's work (undone and autosaved: four edits), the rig and its clips stay as they were.
  expect(previewed.sameRig).toBe(true);
  expect(previewed.revision).toBe(before.revision + 4);

  await page.getByRole('button', { name: 'Bake layers' }).click();
  const clip = page.getByLabel('Clip', { exact: true });
  await expect(clip.locator('option:checked')).toHaveText('Walk layered');
  // The baked clip alone draws what the layers drew (the layers are switched off, so they are not added twice).
  await expect(page.getByRole('button', { name: 'Layers', exact: true })).toBeVisible();
  expect(difference(layered, await settled(page)).changed).toBeLessThan(40);
  expect((await probe(page)).revision).toBe(previewed.revision + 1);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(clip.locator('option', { hasText: 'Walk layered' })).toHaveCount(0);
  // The bake's undo gives the layer back; four more undo steps take it away (weight, mode, clip, add).
  await expect(page.getByRole('button', { name: 'Layers (1)' })).toBeVisible();
  for (let i = 0; i < 4; i++) await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByRole('button', { name: 'Layers', exact: true })).toBeVisible();
  expect((await probe(page)).sameDocument).toBe(true);
});
