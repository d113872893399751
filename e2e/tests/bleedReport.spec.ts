// The weight report as a user meets it (issue 19 §3): open a character, bind it with automatic weights, open
// Weight Paint mode's report; its bleed line selects its vertices (marked in the viewport), Remove bleed
// brings the count to 0 in one undo step, and Undo brings it back. The export after the fix has no bleed by
// the same measure run here in Node on the file itself.
import { test, expect, type Page } from '@playwright/test';
import { importGltf } from '@bonework/gltf-io';
import { weightReport } from '@bonework/skeleton';
import { EDITOR_PORT } from '../playwright.config';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { asset, exportAs, openEditor, stablePixels } from './editorHelpers';

const EDITOR = `http://localhost:${EDITOR_PORT}/`;
/** Blender's export with 8 influences per vertex (scripts/blender/eight-influences.py). */
const EIGHT = fileURLToPath(
  new URL('../../packages/gltf-io/test/fixtures/blender/eight-influences.glb', import.meta.url),
);

/** The vertex count the report's bleed line shows. */
async function bleedCount(page: Page): Promise<number> {
  const text = await page
    .getByRole('list', { name: 'Weight problems' })
    .getByRole('listitem')
    .filter({ hasText: 'Bleed into other limbs' })
    .textContent();
  const match = /Bleed into other limbs: (\d+) vert/.exec(text ?? '');
  expect(match, text ?? '').not.toBeNull();
  return Number(match![1]);
}

test('the bleed line selects its vertices, Remove bleed is one undo step, Undo restores', async ({ page }) => {
  test.setTimeout(180_000);
  await openEditor(page, EDITOR);
  await page.getByLabel('Import', { exact: true }).setInputFiles(asset('RiggedFigure/glTF-Binary/RiggedFigure.glb'));
  await expect(page.getByRole('status').filter({ hasText: 'Opened RiggedFigure' })).toBeVisible();

  await page.getByRole('button', { name: 'Automatic weights' }).click();
  const undo = page.getByRole('button', { name: 'Undo' });
  await expect(undo).toHaveAttribute('title', /Bind: automatic weights/, { timeout: 90_000 });
  await expect(page.getByRole('alert')).toHaveCount(0);

  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  const report = page.getByRole('region', { name: 'Weight report' });
  await expect(report).toBeVisible();
  await expect(report.getByRole('radio', { name: '4' })).toHaveAttribute('aria-checked', 'true');
  const bled = await bleedCount(page);
  expect(bled).toBeGreaterThan(0);

  // Select: the status names the line and its count, and the vertices are marked in the viewport.
  const unmarked = await stablePixels(page);
  await report.getByRole('button', { name: 'Select bleed into other limbs' }).click();
  await expect(report.getByRole('status', { name: 'Selected vertices' })).toHaveText(
    `Selected: ${bled} vertices (Bleed into other limbs)`,
  );
  const marked = await stablePixels(page);
  expect(marked.checksum).not.toBe(unmarked.checksum);

  // The fix: one undo step, the count goes to 0, the selection goes with it.
  await report.getByRole('button', { name: 'Remove bleed', exact: true }).click();
  await expect(undo).toHaveAttribute('title', 'Undo Remove bleed (Ctrl+Z)');
  await expect.poll(() => bleedCount(page)).toBe(0);
  await expect(report.getByRole('status', { name: 'Selected vertices' })).toHaveCount(0);
  await expect(report.getByRole('button', { name: 'Remove bleed', exact: true })).toBeDisabled();

  // What the editor exports after the fix has no bleed by the measure run here on the file.
  const fixed = await importGltf(new Uint8Array((await exportAs(page, 'Export GLB')).bytes));
  expect(weightReport(fixed.document).bleeding.count).toBe(0);

  await undo.click();
  await expect(undo).toHaveAttribute('title', /Bind: automatic weights/);
  await expect.poll(() => bleedCount(page)).toBe(bled);
});

test('a file with 8 influences opens with 8 and exports them unchanged; choosing 4 limits the export', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openEditor(page, EDITOR);
  const bytes = readFileSync(EIGHT);
  await page
    .getByLabel('Import', { exact: true })
    .setInputFiles({ name: 'eight-influences.glb', mimeType: 'model/gltf-binary', buffer: bytes });
  await expect(page.getByRole('status').filter({ hasText: 'Opened eight-influences' })).toBeVisible();
  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  const report = page.getByRole('region', { name: 'Weight report' });
  await expect(report.getByRole('radio', { name: '8' })).toHaveAttribute('aria-checked', 'true');

  const original = (await importGltf(new Uint8Array(bytes))).document.meshes[0].primitives[0].skin!;
  const kept = (await importGltf(new Uint8Array((await exportAs(page, 'Export GLB')).bytes))).document;
  const skin = kept.meshes[0].primitives[0].skin!;
  expect(skin.influences).toBe(8);
  expect([...skin.joints]).toEqual([...original.joints]);
  expect([...skin.weights]).toEqual([...original.weights]);

  await report.getByRole('radio', { name: '4' }).click();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Influences per vertex: 4/);
  const over = await page
    .getByRole('list', { name: 'Weight problems' })
    .getByRole('listitem')
    .filter({ hasText: 'Over the limit of 4' })
    .textContent();
  expect(Number(/: (\d+) vert/.exec(over ?? '')?.[1])).toBeGreaterThan(0);
  const limited = (await importGltf(new Uint8Array((await exportAs(page, 'Export GLB')).bytes))).document;
  expect(limited.meshes[0].primitives[0].skin!.influences).toBe(4);
});
