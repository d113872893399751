// The layout on small screens, in the built app: the viewport keeps at least 55 % of the width at 1024×700 and
// 1280×800, the side panels hide and show (kept per device across a reload), a tablet in portrait gets drawers,
// and no toolbar control overflows the window or overlaps another.
import { test, expect, type Page } from '@playwright/test';
import { fileURLToPath } from 'node:url';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const SHOTS = fileURLToPath(new URL('../test-results/', import.meta.url));

const viewportShare = async (page: Page) => {
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  return box.width / page.viewportSize()!.width;
};

/** The visible controls of the toolbar: inside the window, and no two overlapping. */
async function toolbarFits(page: Page): Promise<void> {
  const boxes = await page.locator('.toolbar').evaluate((bar) =>
    [...bar.querySelectorAll('button, select, label.button, [role="tab"]')]
      .map((el) => el.getBoundingClientRect())
      .filter((r) => r.width > 0 && r.height > 0)
      .map((r) => ({ left: r.left, right: r.right, top: r.top, bottom: r.bottom })),
  );
  const width = page.viewportSize()!.width;
  expect(boxes.length).toBeGreaterThan(5);
  for (const b of boxes) {
    expect(b.left).toBeGreaterThanOrEqual(0);
    expect(b.right).toBeLessThanOrEqual(width + 0.5);
  }
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) {
      const [a, b] = [boxes[i], boxes[j]];
      const overlap =
        Math.min(a.right, b.right) - Math.max(a.left, b.left) > 1 &&
        Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 1;
      if (overlap) expect({ a, b }).toEqual('no overlap');
    }
}

for (const size of [
  { width: 1024, height: 700 },
  { width: 1280, height: 800 },
  { width: 1920, height: 1080 },
]) {
  test(`at ${size.width}×${size.height} the viewport keeps at least 55 % of the width and the toolbar fits`, async ({
    browser,
  }) => {
    const page = await browser.newPage({ viewport: size });
    await openEditor(page, APP);
    expect(await viewportShare(page)).toBeGreaterThanOrEqual(0.55);
    await toolbarFits(page);
    await page.screenshot({ path: `${SHOTS}layout-${size.width}x${size.height}.png` });
    await page.close();
  });
}

test('the side panels and the timeline keys hide and show, and stay as they were left after a reload', async ({
  browser,
}) => {
  const page = await browser.newPage({ viewport: { width: 1024, height: 700 } });
  await openEditor(page, APP);
  const before = await viewportShare(page);
  await page.getByRole('button', { name: 'Hide Outliner' }).click();
  await page.getByRole('button', { name: 'Hide Properties' }).click();
  await expect(page.getByRole('tree', { name: 'Outliner' })).toHaveCount(0);
  const wide = await viewportShare(page);
  expect(wide).toBeGreaterThan(before + 0.3);
  await page.reload();
  await page.waitForFunction(() => 'bonework' in window);
  await expect(page.getByRole('button', { name: 'Show Outliner' })).toBeVisible();
  expect(await viewportShare(page)).toBeCloseTo(wide, 2);
  await page.getByRole('button', { name: 'Show Outliner' }).click();
  await expect(page.getByRole('tree', { name: 'Outliner' })).toBeVisible();

  // The timeline's keys fold away (the transport stays) and the viewport grows taller; kept across a reload too.
  const view = page.getByRole('application', { name: 'Viewport' });
  const tall = (await view.boundingBox())!.height;
  await page.getByRole('button', { name: 'Hide keys' }).click();
  await expect(page.getByRole('button', { name: 'Insert keyframe' })).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Jump to start' })).toBeVisible();
  await expect.poll(async () => (await view.boundingBox())!.height).toBeGreaterThan(tall + 100);
  await page.reload();
  await page.waitForFunction(() => 'bonework' in window);
  await expect(page.getByRole('button', { name: 'Show keys' })).toHaveAttribute('aria-expanded', 'false');
  await page.getByRole('button', { name: 'Show keys' }).click();
  await expect(page.getByRole('button', { name: 'Insert keyframe' })).toBeVisible();
  await page.close();
});

test('a tablet in portrait gets drawers: the panels start closed and open over the viewport', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 820, height: 1180 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await openEditor(page, APP);
  expect(await viewportShare(page)).toBeGreaterThanOrEqual(0.9);
  await page.getByRole('button', { name: 'Show Outliner' }).tap();
  const drawer = (await page.getByRole('navigation', { name: 'Outliner panel' }).boundingBox())!;
  const view = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  expect(drawer.x + drawer.width).toBeGreaterThan(view.x + 100); // over the viewport, which keeps its size
  expect(view.width / 820).toBeGreaterThanOrEqual(0.9);
  await page.screenshot({ path: `${SHOTS}layout-tablet-portrait.png` });
  await page.getByRole('button', { name: 'Hide Outliner' }).tap();
  await expect(page.getByRole('navigation', { name: 'Outliner panel' })).toHaveCount(0);
  await context.close();
});
