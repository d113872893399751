// Issue 22 §3: the toolbar keeps one row. At 1280 px everything fits beside the name; narrower, the least used
// controls move into a More menu (a button with a name, reachable and usable by keyboard) instead of wrapping or
// hiding the name.
import { test, expect, type Page } from '@playwright/test';
import { EDITOR_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

const EDITOR = `http://localhost:${EDITOR_PORT}/`;

/** The toolbar's rows (children whose vertical centres differ) and how far its children reach past it. */
const toolbarLayout = (page: Page) =>
  page.getByRole('toolbar', { name: 'Main toolbar' }).evaluate((bar) => {
    const boxes = [...bar.children].map((c) => c.getBoundingClientRect()).filter((r) => r.width > 0);
    const centres = boxes.map((r) => r.top + r.height / 2).sort((a, b) => a - b);
    return {
      rows: centres.filter((c, i) => i === 0 || c - centres[i - 1] > 10).length,
      spill: Math.max(0, ...boxes.map((r) => r.right - bar.getBoundingClientRect().right)),
    };
  });

const ALL = [
  'New',
  'Open…',
  'Revert to saved',
  'Export…',
  'Export GLB',
  'Export glTF',
  'Undo',
  'Redo',
  'Shortcuts',
  'About',
];

test('at 1280×800 every control and the name fit one row, with no More menu', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openEditor(page, EDITOR);
  const toolbar = page.getByRole('toolbar', { name: 'Main toolbar' });
  await expect.poll(() => toolbarLayout(page)).toEqual({ rows: 1, spill: 0 });
  await expect(toolbar.locator('.brand')).toBeVisible();
  await expect(toolbar.locator('.brand')).toHaveText('⟡ Bonework');
  for (const name of ALL) await expect(toolbar.getByRole('button', { name, exact: true })).toBeVisible();
  await expect(toolbar.getByLabel('Import', { exact: true })).toBeAttached();
  await expect(toolbar.getByRole('combobox', { name: 'Open sample' })).toBeVisible();
  await expect(toolbar.getByRole('button', { name: 'More' })).toHaveCount(0);
});

test('at 1024×700 the controls that do not fit are in a More menu reached and used by keyboard', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 700 });
  await openEditor(page, EDITOR);
  const toolbar = page.getByRole('toolbar', { name: 'Main toolbar' });
  await expect.poll(() => toolbarLayout(page)).toEqual({ rows: 1, spill: 0 });
  await expect(toolbar.locator('.brand')).toBeVisible();
  const more = toolbar.getByRole('button', { name: 'More' });
  await expect(more).toBeVisible();
  await expect(more).toHaveAttribute('aria-expanded', 'false');
  // The most used stay in the bar; About and Export glTF went into the menu.
  for (const name of ['New', 'Open…', 'Export…', 'Undo', 'Redo'])
    await expect(toolbar.getByRole('button', { name, exact: true })).toBeVisible();
  await expect(toolbar.getByRole('tab', { name: 'Weight Paint' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'About' })).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Export glTF' })).toHaveCount(0);

  // Tab from the mode tabs reaches More; Enter opens it with the focus inside; Esc closes it and gives focus back.
  await toolbar.getByRole('tab', { name: 'Object' }).focus();
  await page.keyboard.press('Tab');
  await expect(more).toBeFocused();
  await page.keyboard.press('Enter');
  const menu = page.getByRole('group', { name: 'More tools' });
  await expect(menu).toBeVisible();
  await expect(more).toHaveAttribute('aria-expanded', 'true');
  await expect(menu.getByRole('button', { name: 'About' })).toBeVisible();
  await expect(menu.getByRole('button', { name: 'Shortcuts' })).toBeVisible();
  const focusedInMenu = () => menu.evaluate((el) => el.contains(document.activeElement));
  expect(await focusedInMenu()).toBe(true);
  await page.keyboard.press('Escape');
  await expect(menu).toHaveCount(0);
  await expect(more).toBeFocused();

  // Arrow keys move through the menu (Up from the first wraps to the last, About); Enter uses the control.
  await page.keyboard.press('Enter');
  await expect(menu).toBeVisible();
  await page.keyboard.press('ArrowUp');
  await expect(menu.getByRole('button', { name: 'About' })).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page.getByRole('dialog', { name: 'About Bonework' })).toBeVisible();
  await expect(menu).toHaveCount(0);
  await page.getByRole('button', { name: 'Close' }).click();

  // A control in the menu does what it does in the bar.
  await more.click();
  const download = page.waitForEvent('download');
  await menu.getByRole('button', { name: 'Export glTF' }).click();
  expect((await download).suggestedFilename()).toMatch(/\.gltf$/);

  // Wider again, everything is back in the bar; narrower, back in the menu.
  await page.setViewportSize({ width: 1280, height: 800 });
  await expect(toolbar.getByRole('button', { name: 'About' })).toBeVisible();
  await expect(more).toHaveCount(0);
  await expect.poll(() => toolbarLayout(page)).toEqual({ rows: 1, spill: 0 });
  await page.setViewportSize({ width: 1024, height: 700 });
  await expect(more).toBeVisible();
  await expect.poll(() => toolbarLayout(page)).toEqual({ rows: 1, spill: 0 });
});
