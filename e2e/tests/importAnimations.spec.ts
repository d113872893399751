// Import animations…: bind the unrigged sample to the humanoid template, import a Blender-made BVH walk,
// check the bone map, apply; the new clip plays, Undo removes it, and the export validates.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { test, expect } from '@playwright/test';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, openEditor, scrubTo, stablePixels, validate } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const BVH = fileURLToPath(new URL('../../packages/gltf-io/test/fixtures/bvh/walk_zxy_30fps_cm.bvh', import.meta.url));

test('Import animations… retargets a BVH walk onto the bound humanoid template', async ({ page }) => {
  test.setTimeout(120_000);
  await openEditor(page, APP);
  await page.getByLabel('Open sample').selectOption({ label: 'Unrigged sample' });
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
  await page.getByLabel('Add template…').selectOption({ label: 'Humanoid' });
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Add humanoid template/);
  await page.getByRole('button', { name: 'Nearest bone (fast)' }).click();
  const undo = page.getByRole('button', { name: 'Undo' });
  await expect(undo).toHaveAttribute('title', /Bind: nearest bone/);
  const clipsBefore = await page.getByLabel('Clip', { exact: true }).locator('option').allTextContents();

  // A file that cannot be read: the banner says why, no dialog, the document unchanged.
  await page
    .getByLabel('Import animations')
    .setInputFiles({ name: 'broken.bvh', mimeType: 'text/plain', buffer: Buffer.from('HIERARCHY\nROOT Hips\n{') });
  await expect(page.getByRole('alert')).toContainText('Cannot import animations from broken.bvh');
  await expect(page.getByRole('dialog', { name: 'Import animations' })).toHaveCount(0);
  await expect(undo).toHaveAttribute('title', /Bind: nearest bone/);
  await page.getByRole('alert').getByRole('button', { name: 'Dismiss' }).click();

  await page
    .getByLabel('Import animations')
    .setInputFiles({ name: 'walk_zxy_30fps_cm.bvh', mimeType: 'text/plain', buffer: readFileSync(BVH) });
  const dialog = page.getByRole('dialog', { name: 'Import animations' });
  await expect(dialog).toBeVisible();
  await expect(dialog.getByRole('list', { name: 'Clips to import' })).toContainText('walk_zxy_30fps_cm');
  const mapped = dialog.getByRole('table', { name: 'Mapped bones' });
  // Source bone → target bone, for the main limbs of the Mixamo-named BVH onto the template's Blender names.
  for (const [source, target] of [
    ['Hips', 'Hips'],
    ['LeftUpLeg', 'UpperLeg.L'],
    ['RightForeArm', 'LowerArm.R'],
    ['Head', 'Head'],
  ])
    await expect(mapped.getByRole('row').filter({ hasText: source }).filter({ hasText: target }).first()).toBeVisible();
  expect(await mapped.getByRole('row').count()).toBeGreaterThan(15);
  await dialog.getByLabel('In place').check();
  await dialog.getByRole('button', { name: 'Apply' }).click();
  await expect(dialog).toHaveCount(0);
  await expect(undo).toHaveAttribute('title', /Import animation "walk_zxy_30fps_cm"/);

  // The new clip is in the list and is the timeline's clip.
  const clipSelect = page.getByLabel('Clip', { exact: true });
  await expect(clipSelect.locator('option')).toHaveCount(clipsBefore.length + 1);
  await expect(clipSelect.locator('option:checked')).toHaveText('walk_zxy_30fps_cm');

  // It plays: the viewport differs between two times of the clip.
  const time = page.getByLabel('Current time');
  const max = Number(await page.getByRole('slider', { name: 'Playhead' }).getAttribute('aria-valuemax'));
  expect(max).toBeGreaterThan(0.5);
  await scrubTo(page, 0);
  const t0 = await time.innerText();
  const first = await stablePixels(page);
  await scrubTo(page, max * 0.3);
  await expect(time).not.toHaveText(t0);
  const later = await stablePixels(page);
  expect(later.checksum).not.toBe(first.checksum);

  // Undo removes it, as one step.
  await undo.click();
  await expect(clipSelect.locator('option')).toHaveCount(clipsBefore.length);
  await expect(undo).toHaveAttribute('title', /Bind: nearest bone/);
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(clipSelect.locator('option')).toHaveCount(clipsBefore.length + 1);

  const { bytes } = await exportAs(page, 'Export GLB');
  const report = await validate(bytes);
  expect(report.messages).toEqual([]);
  expect(report.errors).toBe(0);
});
