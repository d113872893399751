// The Properties panel scrolls to what matters: a new mode starts at its top (Weight Paint: the brush),
// and an Alt+clicked vertex brings the inspector, below the bone list, into view without taking the focus.
// Runs against the built app (BONEWORK_DIST), served under a sub-path.
import { test, expect, type Page } from '@playwright/test';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const BONE = 'b_Spine02_03';

const scrollTop = (page: Page) =>
  page.getByRole('complementary', { name: 'Properties' }).evaluate((el) => el.scrollTop);

test('a mode switch scrolls Properties to the top; an inspected vertex scrolls the inspector into view', async ({
  page,
}) => {
  await openEditor(page, APP);
  const properties = page.getByRole('complementary', { name: 'Properties' });
  await page.getByRole('tab', { name: 'Edit' }).click();
  await page.getByRole('treeitem', { name: BONE }).click();
  // Scrolled down in Edit mode, as a user does to reach the lower fields.
  const scrolled = await properties.evaluate((el) => {
    el.scrollTop = el.scrollHeight;
    return el.scrollTop;
  });
  expect(scrolled).toBeGreaterThan(0);

  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  await expect.poll(() => scrollTop(page)).toBe(0);
  await expect(page.getByRole('radiogroup', { name: 'Brush' })).toBeInViewport();
  const inspector = page.getByRole('region', { name: 'Vertex inspector' });

  // Alt+click on the fox's body from the viewport: the inspector, below the bones' Lock rows, scrolls into view.
  const viewport = page.getByRole('application', { name: 'Viewport' });
  const box = (await viewport.boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.45, box.y + box.height * 0.45);
  await page.keyboard.down('Alt');
  await page.mouse.down();
  await page.mouse.up();
  await page.keyboard.up('Alt');
  await expect(inspector).toBeInViewport();
  expect(await scrollTop(page)).toBeGreaterThan(0);
  // The focus is not moved into the panel.
  expect(await properties.evaluate((el) => el.contains(document.activeElement))).toBe(false);
});
