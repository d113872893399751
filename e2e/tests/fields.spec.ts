// Number fields while a clip plays: the value under them changes every frame, so a field that only had
// the focus must not write anything back when it loses it.
import { test, expect } from '@playwright/test';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

// The built app: the dev server reloads the page whenever a source file changes.
const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;

test('focusing a pose field during playback and tabbing away makes no edit', async ({ page }) => {
  await openEditor(page, APP);
  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.getByRole('treeitem', { name: 'b_Head_05' }).click();
  const undo = page.getByRole('button', { name: 'Undo' });
  const before = await undo.getAttribute('title');
  // The sample may open playing already.
  const pause = page.getByRole('button', { name: 'Pause' });
  if (!(await pause.isVisible())) await page.getByRole('button', { name: 'Play' }).click();
  await expect(pause).toBeVisible();
  const field = page.getByLabel('Pose rotation X', { exact: true });
  await field.focus();
  const frame = page.getByLabel('Current frame', { exact: true });
  const frameAtFocus = await frame.inputValue();
  await expect.poll(() => frame.inputValue()).not.toBe(frameAtFocus);
  await field.press('Tab');
  await pause.click();
  await expect(undo).toHaveAttribute('title', before ?? '');
});
