// A modal G/R drag ends where the user expects: a click in the viewport confirms it, a click on a panel or a mode
// switch cancels it (the value comes back exactly, no undo step) and the clicked control still acts. The brush
// radius / strength drag of Weight Paint mode (F / Shift+F) ends the same way.
// Run against the built app: the dev server would reload the page when files change during a drag.
import { test, expect, type Page } from '@playwright/test';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const BONE = 'b_Neck_04';
const OTHER = 'b_Tail03_014';

const undo = (page: Page) => page.getByRole('button', { name: 'Undo' });
const poseFields = (page: Page) => page.getByRole('spinbutton', { name: /^Pose / });
const viewport = (page: Page) => page.getByRole('application', { name: 'Viewport' });

/** The pose fields (location, rotation, scale) of the selected bone, as shown. */
async function poseValues(page: Page): Promise<string[]> {
  const fields = await poseFields(page).all();
  expect(fields).toHaveLength(9);
  return Promise.all(fields.map((f) => f.inputValue()));
}

/** Fox, paused, Pose mode, BONE selected, the mouse in the middle of the focused viewport. */
async function ready(page: Page): Promise<{ x: number; y: number }> {
  await openEditor(page, APP);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('tab', { name: 'Pose' }).click();
  await expect(page.getByRole('tab', { name: 'Pose' })).toHaveAttribute('aria-selected', 'true');
  await page.getByRole('treeitem', { name: BONE }).click();
  await expect(page.getByRole('treeitem', { name: BONE })).toHaveAttribute('aria-selected', 'true');
  const box = (await viewport(page).boundingBox())!;
  const centre = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.move(centre.x, centre.y);
  await viewport(page).focus();
  return centre;
}

/** Presses `key` and moves the mouse within the viewport until the pose fields show the drag. */
async function dragBy(page: Page, key: 'g' | 'r', from: { x: number; y: number }, before: string[]): Promise<void> {
  await page.keyboard.press(key);
  await page.mouse.move(from.x + 80, from.y - 40, { steps: 4 });
  await expect.poll(() => poseValues(page)).not.toEqual(before);
}

test('G, then a click on an outliner row: the move is cancelled, no undo step, and the row is selected', async ({
  page,
}) => {
  const centre = await ready(page);
  const before = await poseValues(page);
  const undoTitle = await undo(page).getAttribute('title');

  await dragBy(page, 'g', centre, before);
  const row = page.getByRole('treeitem', { name: OTHER });
  const rowBox = (await row.boundingBox())!;
  await page.mouse.move(rowBox.x + rowBox.width / 2, rowBox.y + rowBox.height / 2, { steps: 6 });
  await page.mouse.down();
  await page.mouse.up();

  await expect(row).toHaveAttribute('aria-selected', 'true');
  await expect(undo(page)).toHaveAttribute('title', undoTitle!);
  await page.getByRole('treeitem', { name: BONE }).click();
  expect(await poseValues(page)).toEqual(before);
});

test('R, then the Object tab or the Tab key: the mode changes and the rotation is cancelled', async ({ page }) => {
  const centre = await ready(page);
  const before = await poseValues(page);
  const undoTitle = await undo(page).getAttribute('title');

  await dragBy(page, 'r', centre, before);
  await page.getByRole('tab', { name: 'Object' }).click();
  await expect(page.getByRole('tab', { name: 'Object' })).toHaveAttribute('aria-selected', 'true');
  await expect(undo(page)).toHaveAttribute('title', undoTitle!);
  expect(await poseValues(page)).toEqual(before);

  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.mouse.move(centre.x, centre.y);
  await viewport(page).focus();
  await dragBy(page, 'r', centre, before);
  await page.keyboard.press('Tab');
  await expect(page.getByRole('tab', { name: 'Edit' })).toHaveAttribute('aria-selected', 'true');
  await expect(undo(page)).toHaveAttribute('title', undoTitle!);
  // In Edit mode only scale needs Pose mode: G and R move and turn the joints there.
  await page.keyboard.press('s');
  await expect(page.getByRole('status').filter({ hasText: 'Scale works in Pose mode' })).toBeVisible();
  await page.getByRole('tab', { name: 'Pose' }).click();
  expect(await poseValues(page)).toEqual(before);
});

test('G, then a left click in the viewport: the move is one undo step', async ({ page }) => {
  const centre = await ready(page);
  const before = await poseValues(page);
  await dragBy(page, 'g', centre, before);
  const moved = await poseValues(page);
  await page.mouse.down();
  await page.mouse.up();
  await expect(undo(page)).toHaveAttribute('title', `Undo Grab "${BONE}" (Ctrl+Z)`);
  expect(await poseValues(page)).toEqual(moved);
  await undo(page).click();
  expect(await poseValues(page)).toEqual(before);
});

const radius = (page: Page) => page.getByLabel('Brush radius');
const strength = (page: Page) => page.getByLabel('Brush strength');

/** Fox, Weight Paint mode, the mouse in the middle of the focused viewport. */
async function readyToPaint(page: Page): Promise<{ x: number; y: number }> {
  await openEditor(page, APP);
  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  await expect(page.getByRole('tab', { name: 'Weight Paint' })).toHaveAttribute('aria-selected', 'true');
  const box = (await viewport(page).boundingBox())!;
  const centre = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.move(centre.x, centre.y);
  await viewport(page).focus();
  return centre;
}

test('F (brush radius), then a click on an outliner row, Tab or Esc: the radius comes back and the row is selected', async ({
  page,
}) => {
  const centre = await readyToPaint(page);
  const before = await radius(page).inputValue();
  const undoTitle = await undo(page).getAttribute('title');

  await page.keyboard.press('f');
  await page.mouse.move(centre.x + 30, centre.y, { steps: 3 });
  await expect(radius(page)).toHaveValue(String(Number(before) + 30));
  const row = page.getByRole('treeitem', { name: OTHER });
  const rowBox = (await row.boundingBox())!;
  await page.mouse.move(rowBox.x + rowBox.width / 2, rowBox.y + rowBox.height / 2, { steps: 6 });
  await page.mouse.down();
  await page.mouse.up();
  await expect(row).toHaveAttribute('aria-selected', 'true');
  await expect(radius(page)).toHaveValue(before);
  await expect(undo(page)).toHaveAttribute('title', undoTitle!);
  // Moving the mouse afterwards changes nothing: the drag is over.
  await page.mouse.move(centre.x + 60, centre.y, { steps: 3 });
  await expect(radius(page)).toHaveValue(before);

  // Tab switches mode and cancels the drag.
  await page.mouse.move(centre.x, centre.y);
  await viewport(page).focus();
  await page.keyboard.press('f');
  await page.mouse.move(centre.x + 40, centre.y, { steps: 3 });
  await expect(radius(page)).toHaveValue(String(Number(before) + 40));
  await page.keyboard.press('Tab');
  await expect(page.getByRole('tab', { name: 'Edit' })).toHaveAttribute('aria-selected', 'true');
  await page.mouse.move(centre.x + 70, centre.y, { steps: 3 });
  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  await expect(radius(page)).toHaveValue(before);

  // Shift+F drags the strength; Esc puts it back.
  const strengthBefore = await strength(page).inputValue();
  await page.mouse.move(centre.x, centre.y);
  await viewport(page).focus();
  await page.keyboard.press('Shift+F');
  await page.mouse.move(centre.x + 50, centre.y, { steps: 3 });
  await expect(strength(page)).not.toHaveValue(strengthBefore);
  await page.keyboard.press('Escape');
  await expect(strength(page)).toHaveValue(strengthBefore);
  await expect(undo(page)).toHaveAttribute('title', undoTitle!);
});
