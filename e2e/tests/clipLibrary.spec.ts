// The clip Library: bind the unrigged sample with the humanoid template, open the Library, the Walk previews
// on the rig, a bone pair is edited and put back, Apply adds the walk (one undo step); the export validates,
// and three.js plays the exported walk with the feet on the ground: the lowest vertex within 1 % of the
// height of y = 0 through the whole cycle (issue 17 §4).
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test, expect } from '@playwright/test';
import { AnimationMixer, Box3, Vector3, type SkinnedMesh } from 'three';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { loadThree } from '../../packages/gltf-io/test/support/three-oracle';
import { exportAs, openEditor, validate, viewportPixels } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;

test('the Library walk on the bound humanoid template: previewed, applied, exported, feet on the ground', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openEditor(page, APP);
  await page.getByLabel('Open sample').selectOption({ label: 'Unrigged sample' });
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
  await page.getByLabel('Add template…').selectOption({ label: 'Humanoid' });
  const undo = page.getByRole('button', { name: 'Undo' });
  await expect(undo).toHaveAttribute('title', /Add humanoid template/);
  await page.getByRole('button', { name: 'Nearest bone (fast)' }).click();
  await expect(undo).toHaveAttribute('title', /Bind: nearest bone/);

  await page.getByRole('button', { name: 'Library…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Clip library' });
  await expect(dialog).toBeVisible();
  const clips = dialog.getByRole('list', { name: 'Library clips' });
  for (const name of ['Idle', 'Walk', 'Run', 'Jump', 'Wave']) await expect(clips).toContainText(name);
  await expect(dialog.getByLabel('Add Walk')).toBeChecked();
  await expect(dialog.getByRole('heading', { name: /Bone map: 21 mapped/ })).toBeVisible();
  // The preview plays on the rig behind the dialog: the picture changes while nothing is recorded.
  await expect(dialog.getByRole('status')).toContainText('Playing Walk on your rig');
  const a = await viewportPixels(page);
  await expect.poll(async () => (await viewportPixels(page)).checksum, { timeout: 10_000 }).not.toBe(a.checksum);
  await expect(undo).toHaveAttribute('title', /Bind: nearest bone/);

  // (The mesh's own node is a bone of the document too, and stays unmapped.)
  // A pair changed from the list shows as edited; Clear empties it; put back, it is found by name again.
  const handL = dialog.getByLabel('Source bone for Hand.L');
  await handL.selectOption('Hand.R');
  await expect(dialog.getByRole('row', { name: /^Hand\.L/ })).toContainText('edited');
  await expect(handL).toHaveValue('Hand.R');
  await expect(dialog.getByLabel('Source bone for Hand.R')).toHaveValue('');
  await dialog.getByRole('button', { name: 'Clear Hand.L' }).click();
  await expect(handL).toHaveValue('');
  await expect(dialog.getByRole('heading', { name: /Bone map: 19 mapped/ })).toBeVisible();
  await handL.selectOption('Hand.L');
  await dialog.getByLabel('Source bone for Hand.R').selectOption('Hand.R');
  await expect(dialog.getByRole('heading', { name: /Bone map: 21 mapped/ })).toBeVisible();

  await dialog.getByRole('button', { name: 'Apply' }).click();
  await expect(dialog).toHaveCount(0);
  await expect(undo).toHaveAttribute('title', /Import animation "Walk"/);
  await expect(page.getByLabel('Clip', { exact: true }).locator('option:checked')).toHaveText('Walk');

  const { bytes } = await exportAs(page, 'Export GLB');
  const report = await validate(bytes);
  expect(report.messages).toEqual([]);
  expect(report.errors).toBe(0);

  const dir = mkdtempSync(join(tmpdir(), 'bonework-library-'));
  try {
    const file = join(dir, 'walk.glb');
    writeFileSync(file, bytes);
    const model = await loadThree(file);
    const scene = model.gltf.scene;
    const walk = model.gltf.animations.find((clip) => clip.name === 'Walk');
    expect(walk, model.gltf.animations.map((c) => c.name).join()).toBeDefined();
    scene.updateMatrixWorld(true);
    const height = new Box3().setFromObject(scene).getSize(new Vector3()).y;
    expect(height).toBeGreaterThan(1);
    const meshes: SkinnedMesh[] = [];
    scene.traverse((o) => {
      if ((o as SkinnedMesh).isSkinnedMesh) meshes.push(o as SkinnedMesh);
    });
    expect(meshes.length).toBeGreaterThan(0);
    const mixer = new AnimationMixer(scene);
    mixer.clipAction(walk!).play();
    const v = new Vector3();
    const lowest: number[] = [];
    const steps = 24;
    for (let k = 0; k <= steps; k++) {
      mixer.setTime((k / steps) * walk!.duration * 0.999);
      scene.updateMatrixWorld(true);
      let low = Infinity;
      for (const mesh of meshes) {
        mesh.skeleton.update();
        const count = mesh.geometry.getAttribute('position').count;
        for (let i = 0; i < count; i++)
          low = Math.min(low, mesh.getVertexPosition(i, v).applyMatrix4(mesh.matrixWorld).y);
      }
      lowest.push(low);
    }
    console.log(
      `lowest vertex through the walk: worst ${((Math.max(...lowest.map(Math.abs)) / height) * 100).toFixed(3)} % of the height`,
    );
    for (const [k, low] of lowest.entries())
      expect(Math.abs(low) / height, `lowest vertex at ${k}/${steps} of the cycle: y = ${low}`).toBeLessThan(0.01);
    // And it walks: the body travels forward over the cycle.
    const hips = model.gltf.scene.getObjectByName('Hips')!;
    mixer.setTime(0);
    scene.updateMatrixWorld(true);
    const start = hips.getWorldPosition(new Vector3()).z;
    mixer.setTime(walk!.duration * 0.999);
    scene.updateMatrixWorld(true);
    expect(hips.getWorldPosition(new Vector3()).z - start).toBeGreaterThan(0.3 * height);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('the Library on a quadruped template offers the quadruped clips, and Apply adds the trot', async ({ page }) => {
  test.setTimeout(120_000);
  await openEditor(page, APP);
  await page.getByLabel('Open sample').selectOption({ label: 'Unrigged sample' });
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
  await page.getByLabel('Add template…').selectOption({ label: 'Quadruped' });
  const undo = page.getByRole('button', { name: 'Undo' });
  await expect(undo).toHaveAttribute('title', /Add quadruped template/);

  await page.getByRole('button', { name: 'Library…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Clip library' });
  await expect(dialog.getByRole('heading', { name: 'Clip library: starter clips for quadrupeds (CC0)' })).toBeVisible();
  const clips = dialog.getByRole('list', { name: 'Library clips' });
  for (const name of ['Idle', 'Walk', 'Trot', 'Sit']) await expect(clips).toContainText(name);
  await expect(clips).not.toContainText('Wave');
  await expect(dialog.getByLabel('Add Walk')).toBeChecked();
  // Every bone of the template is mapped (the mesh's own node stays unmapped).
  await expect(dialog.getByRole('heading', { name: /Bone map: 19 mapped, 1 unmapped/ })).toBeVisible();
  await expect(dialog.getByRole('status')).toContainText('Playing Walk on your rig');
  await dialog.getByLabel('Add Walk').uncheck();
  await dialog.getByLabel('Add Trot').check();
  await expect(dialog.getByRole('status')).toContainText('Playing Trot on your rig');
  await dialog.getByRole('button', { name: 'Apply' }).click();
  await expect(dialog).toHaveCount(0);
  await expect(undo).toHaveAttribute('title', /Import animation "Trot"/);
  await expect(page.getByLabel('Clip', { exact: true }).locator('option:checked')).toHaveText('Trot');
});
