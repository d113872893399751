// The Export dialog (issue 21 §2): a preset chosen, its file downloaded and checked by the Khronos validator and
// the engine rules read from the file itself; the choice is kept per device; a VRM the Fox cannot be is refused
// in the dialog with what is missing, and nothing is downloaded.
import { test, expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { EDITOR_PORT } from '../playwright.config';
import { openEditor, validate } from './editorHelpers';

const EDITOR = `http://localhost:${EDITOR_PORT}/`;

function jsonOf(glb: Buffer): any {
  return JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)).toString('utf8'));
}

async function openExportDialog(page: Page) {
  await page.getByRole('button', { name: 'Export…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export' });
  await expect(dialog.getByLabel('Export preset')).toBeVisible();
  return dialog;
}

test('exports the Fox for Unity from the Export dialog, remembers the preset, refuses a VRM it cannot be', async ({
  page,
}) => {
  await openEditor(page, EDITOR);
  let dialog = await openExportDialog(page);
  await dialog.getByLabel('Export preset').selectOption('unity');
  await expect(dialog.getByRole('list', { name: 'What the preset does' })).toContainText('at most 4 influences');
  await dialog.getByLabel('Bone names').selectOption('unity');
  await dialog.getByLabel('In-place clips', { exact: false }).check();
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const file = await download;
  await expect(dialog).toBeHidden();
  expect(file.suggestedFilename()).toBe('Fox.glb');
  const bytes = readFileSync(await file.path());
  expect((await validate(bytes)).messages).toEqual([]);
  const json = jsonOf(bytes);
  for (const mesh of json.meshes)
    for (const primitive of mesh.primitives) expect(Object.keys(primitive.attributes)).not.toContain('JOINTS_1');
  const names = json.nodes.map((n: { name: string }) => n.name);
  expect(new Set(names).size).toBe(names.length);
  expect(json.animations.map((a: { name: string }) => a.name)).toEqual(['Survey', 'Walk', 'Run']);
  for (const node of json.nodes) expect(node.scale ?? [1, 1, 1]).toEqual([1, 1, 1]);

  // Kept per device: after a reload the dialog opens on what was chosen.
  await openEditor(page, EDITOR);
  dialog = await openExportDialog(page);
  await expect(dialog.getByLabel('Export preset')).toHaveValue('unity');
  await expect(dialog.getByLabel('Bone names')).toHaveValue('unity');
  await expect(dialog.getByLabel('In-place clips', { exact: false })).toBeChecked();

  // The Fox is no humanoid: VRM says why, in the dialog, and downloads nothing.
  let downloads = 0;
  page.on('download', () => downloads++);
  await dialog.getByLabel('Export preset').selectOption('vrm');
  await dialog.getByLabel('Authors (comma-separated)').fill('A. Student');
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  await expect(dialog.getByRole('alert')).toContainText('VRM humanoid: the rig stands on four legs');
  await expect(dialog).toBeVisible();
  expect(downloads).toBe(0);
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden();
});
