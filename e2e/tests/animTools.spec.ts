// The rest of issue 18 in the built app: a saved pose's thumbnail is a picture of the viewport, shown in the
// list and still there after a reload; clip layers reopen after a reload and are undone step by step; a
// crossfade from one Fox clip into another is previewed live (its weight rises from 0 to 1 while the clip plays)
// and leaves the document as it was.
import { test, expect, type Page } from '@playwright/test';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;

const flush = (page: Page) =>
  page.evaluate(() => (window as unknown as { bonework: { flushAutosave(): Promise<void> } }).bonework.flushAutosave());

interface Probe {
  readonly revision: number;
  readonly sameEdit: boolean;
  readonly fadeWeight: number;
  readonly fading: boolean;
}

function probe(page: Page): Promise<Probe> {
  return page.evaluate(() => {
    const w = window as unknown as {
      bonework: {
        store: { getState(): { edit: unknown; revision: number } };
        viewport: { session: { crossfade: { weight: number } } };
        timeline?: unknown;
      };
      firstEdit?: unknown;
    };
    const s = w.bonework.store.getState();
    w.firstEdit ??= s.edit;
    const weight = w.bonework.viewport.session.crossfade.weight;
    return { revision: s.revision, sameEdit: w.firstEdit === s.edit, fadeWeight: weight, fading: weight < 1 };
  });
}

test('a saved pose keeps a thumbnail of the viewport, shown in the list, through a reload', async ({ page }) => {
  test.setTimeout(120_000);
  await openEditor(page, APP);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.getByRole('textbox', { name: 'Pose name' }).fill('Stand');
  await page.getByRole('button', { name: 'Save pose' }).click();
  const thumbnail = page.getByRole('img', { name: 'Thumbnail of pose Stand' });
  await expect(thumbnail).toBeVisible();
  const picture = () =>
    thumbnail.evaluate(async (img: HTMLImageElement) => {
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.naturalWidth;
      c.height = img.naturalHeight;
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      const data = g.getImageData(0, 0, c.width, c.height).data;
      const colours = new Set<number>();
      for (let i = 0; i < data.length; i += 4)
        colours.add((data[i] >> 3) | ((data[i + 1] >> 3) << 5) | ((data[i + 2] >> 3) << 10));
      return { src: img.src.slice(0, 23), width: c.width, height: c.height, colours: colours.size };
    });
  const first = await picture();
  expect(first.src).toBe('data:image/jpeg;base64,');
  expect([first.width, first.height]).toEqual([96, 96]);
  expect(first.colours).toBeGreaterThan(20); // the fox over the background, not a blank square

  await flush(page);
  await page.reload();
  await page.waitForFunction(() => 'bonework' in window);
  await page.getByRole('tab', { name: 'Pose' }).click();
  await expect(thumbnail).toBeVisible();
  expect((await picture()).colours).toBe(first.colours);
});

test('clip layers reopen after a reload, and each change is one undo step', async ({ page }) => {
  test.setTimeout(120_000);
  await openEditor(page, APP);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByLabel('Clip', { exact: true }).selectOption({ label: 'Walk' });
  const before = await probe(page);
  await page.getByRole('button', { name: 'Layers' }).click();
  await page.getByRole('button', { name: 'Add layer' }).click();
  await page.getByLabel('Layer 1 clip').selectOption({ label: 'Run' });
  await page.getByLabel('Layer 1 weight', { exact: true }).fill('0.35');
  await expect(page.getByLabel('Layer 1 weight value')).toHaveText('0.35');
  expect((await probe(page)).revision).toBe(before.revision + 3);

  await flush(page);
  await page.reload();
  await page.waitForFunction(() => 'bonework' in window);
  await page.getByRole('button', { name: 'Layers (1)' }).click();
  await expect(page.getByLabel('Layer 1 clip').locator('option:checked')).toHaveText('Run');
  await expect(page.getByLabel('Layer 1 weight value')).toHaveText('0.35');

  // After the reload the history starts afresh; undo here is the next session's own edit.
  await page.getByLabel('Layer 1 mode').selectOption({ label: 'Override' });
  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByLabel('Layer 1 mode').locator('option:checked')).toHaveText('Additive');
  await expect(page.getByLabel('Layer 1 weight value')).toHaveText('0.35');
});

test('a crossfade into another clip is previewed live and leaves the document as it was', async ({ page }) => {
  test.setTimeout(120_000);
  await openEditor(page, APP);
  await page.getByRole('button', { name: 'Pause' }).click();
  const clip = page.getByLabel('Clip', { exact: true });
  await clip.selectOption({ label: 'Survey' });
  await page.getByLabel('Current frame').fill('30');
  await page.getByLabel('Current frame').press('Enter');
  const before = await probe(page);

  await page.getByRole('button', { name: 'Crossfade' }).click();
  const group = page.getByRole('group', { name: 'Crossfade' });
  await group.getByLabel('Crossfade to').selectOption({ label: 'Run' });
  await group.getByLabel('Crossfade duration').fill('3');
  await group.getByRole('button', { name: 'Start crossfade' }).click();
  await expect(clip.locator('option:checked')).toHaveText('Run');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible(); // it plays

  // The weight of Run in the drawn pose rises through the fade, then the fade lets go.
  const weights: number[] = [];
  for (let i = 0; i < 6; i++) {
    weights.push((await probe(page)).fadeWeight);
    await page.waitForTimeout(250);
  }
  const mid = weights.filter((w) => w > 0 && w < 1);
  expect(mid.length).toBeGreaterThanOrEqual(3);
  for (let i = 1; i < mid.length; i++) expect(mid[i]).toBeGreaterThanOrEqual(mid[i - 1]);
  await expect.poll(async () => (await probe(page)).fading, { timeout: 30_000 }).toBe(false);

  const after = await probe(page);
  expect(after.sameEdit).toBe(true);
  expect(after.revision).toBe(before.revision);
  // Bad input is refused with a message, nothing started.
  await group.getByLabel('Crossfade to').selectOption({ label: 'Walk' });
  await group.getByLabel('Crossfade duration').fill('0');
  await group.getByRole('button', { name: 'Start crossfade' }).click();
  await expect(page.getByRole('alert')).toContainText('Crossfade: a duration is more than 0');
  await expect(clip.locator('option:checked')).toHaveText('Run');
});
