// The automatic skeleton fit in the built app, through the UI: open the shipped unrigged sample, Fit humanoid
// places the template's bones inside the mesh as one undo step, Undo removes them, and after a fit the
// automatic weights bind.
import { test, expect, type Page } from '@playwright/test';
import { join } from 'node:path';
import { importGltf } from '@bonework/gltf-io';
import { restWorldMatrices } from '@bonework/skeleton';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, openEditor } from './editorHelpers';
import { REPO } from './journeyHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const MESH = join(REPO, 'public/models/unrigged-humanoid.glb');
const undoTitle = (page: Page) => page.getByRole('button', { name: 'Undo' });
const BONES = ['Hips', 'Spine', 'Chest', 'Head', 'Hand.L', 'Hand.R', 'LowerArm.L', 'Foot.L', 'Foot.R'];

test('Fit humanoid on the unrigged sample: the template’s bones inside the mesh, one undo step, then automatic weights', async ({
  page,
}) => {
  test.setTimeout(240_000);
  await openEditor(page, APP);
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open…' }).click();
  await (await chooser).setFiles(MESH);
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
  await expect(page.getByRole('tab', { name: 'Edit' })).toHaveAttribute('aria-selected', 'true');
  const rows = await page.getByRole('treeitem').count();

  await test.step('Fit humanoid adds the template’s bones as one undo step named for the fit', async () => {
    await expect(page.getByRole('button', { name: 'Fit quadruped' })).toBeEnabled();
    await page.getByRole('button', { name: 'Fit humanoid' }).click();
    await expect(undoTitle(page)).toHaveAttribute('title', /Fit humanoid/, { timeout: 60_000 });
    for (const name of BONES) await expect(page.getByRole('treeitem', { name, exact: true })).toBeVisible();
    await expect(page.getByRole('alert')).toHaveCount(0);
    await expect(page.getByRole('group', { name: 'Fitting in progress' })).toHaveCount(0);
    const history = await page.evaluate(() => {
      const store = (
        window as unknown as { bonework: { store: { getState(): { history: { past: { label: string }[] } } } } }
      ).bonework.store;
      return store.getState().history.past.map((h) => h.label);
    });
    expect(history).toEqual(['Fit humanoid']);
  });

  await test.step('every fitted joint is inside the mesh’s bounding box (read back from an exported GLB)', async () => {
    const { document } = await importGltf(new Uint8Array((await exportAs(page, 'Export GLB')).bytes));
    const min = [Infinity, Infinity, Infinity],
      max = [-Infinity, -Infinity, -Infinity];
    for (const mesh of document.meshes)
      for (const p of mesh.primitives)
        for (let v = 0; v < p.positions.length; v += 3)
          for (let a = 0; a < 3; a++) {
            min[a] = Math.min(min[a], p.positions[v + a]);
            max[a] = Math.max(max[a], p.positions[v + a]);
          }
    const world = restWorldMatrices(document.skeleton);
    const names = document.skeleton.bones.map((b) => b.name);
    const meshNodes = new Set(document.instances.map((i) => i.node));
    const fitted = names.filter((n) => !meshNodes.has(n));
    for (const name of BONES) expect(fitted).toContain(name);
    expect(fitted.length).toBeGreaterThanOrEqual(21); // the template's bones, all of them fitted
    for (const name of fitted) {
      const b = names.indexOf(name);
      for (let a = 0; a < 3; a++) {
        expect(world[16 * b + 12 + a], `${name}[${a}]`).toBeGreaterThanOrEqual(min[a]);
        expect(world[16 * b + 12 + a], `${name}[${a}]`).toBeLessThanOrEqual(max[a]);
      }
    }
  });

  await test.step('Undo removes the fitted bones; Redo brings them back', async () => {
    await undoTitle(page).click();
    await expect(page.getByRole('treeitem', { name: 'Hips', exact: true })).toHaveCount(0);
    await expect(page.getByRole('treeitem')).toHaveCount(rows);
    await page.getByRole('button', { name: 'Redo' }).click();
    await expect(page.getByRole('treeitem', { name: 'Hand.L', exact: true })).toBeVisible();
  });

  await test.step('the fitted skeleton binds with the automatic weights', async () => {
    await page.getByRole('button', { name: 'Automatic weights' }).click();
    await expect(undoTitle(page)).toHaveAttribute('title', /Bind: automatic weights/, { timeout: 90_000 });
    await expect(page.getByRole('alert')).toHaveCount(0);
  });
});
