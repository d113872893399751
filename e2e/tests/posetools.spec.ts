// Pose values and pose tools in the built app: the humanoid template in Pose mode reads 0 / 0 / 1 at rest
// (whatever the rest), rotation Z −45 on the left upper arm is copied and pasted flipped onto the right (the
// keyboard, as in Blender), Alt+R clears it, and the exported GLB, played by three.js, has the right arm as the
// mirror image of the left. Runs against the built app (BONEWORK_DIST), served under a sub-path.
import { test, expect, type Page } from '@playwright/test';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { AnimationMixer, LoopOnce, Vector3, type Object3D } from 'three';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, fieldValue, insertKey, openEditor, setField } from './editorHelpers';
import { loadThree } from '../../packages/gltf-io/test/support/three-oracle';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const AXES = ['X', 'Y', 'Z'] as const;

/** The nine Pose fields of the active bone: location, rotation (degrees), scale. */
async function poseFields(page: Page): Promise<number[]> {
  const values: number[] = [];
  for (const channel of ['location', 'rotation', 'scale'])
    for (const axis of AXES) values.push(await fieldValue(page, `Pose ${channel} ${axis}`));
  return values;
}

const AT_REST = [0, 0, 0, 0, 0, 0, 1, 1, 1];

test('pose fields read relative to rest; copy, paste flipped and Alt+R; the exported right arm mirrors the left in three.js', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openEditor(page, APP);
  const status = page.locator('.statusbar');
  const undo = page.getByRole('button', { name: 'Undo' });
  await page.getByRole('button', { name: 'New' }).click();
  await expect(page.getByRole('tab', { name: 'Edit' })).toHaveAttribute('aria-selected', 'true');
  await page.getByLabel('Add template…').selectOption({ label: 'Humanoid' });
  await expect(undo).toHaveAttribute('title', /Add humanoid template/);

  // Edit mode shows the rest it edits, not the pose. Give the neck a rest rotation there.
  await page.getByRole('treeitem', { name: 'Neck', exact: true }).click();
  await expect(page.getByLabel('Pose rotation Z', { exact: true })).toHaveCount(0);
  await setField(page, 'Rest rotation X', 20);
  await expect(undo).toHaveAttribute('title', /"Neck"/);

  // Pose mode: every bone reads 0 / 0 / 1 at rest, the neck with its rest rotation and the hips far off the origin.
  await page.getByRole('tab', { name: 'Pose' }).click();
  for (const bone of ['Neck', 'Hips', 'UpperArm.L', 'UpperArm.R']) {
    await page.getByRole('treeitem', { name: bone, exact: true }).click();
    expect(await poseFields(page), bone).toEqual(AT_REST);
  }
  expect(await fieldValue(page, 'Rest location X')).toBeLessThan(-0.05); // UpperArm.R sits off-centre at rest

  await page.getByRole('treeitem', { name: 'UpperArm.L', exact: true }).click();
  await setField(page, 'Pose rotation Z', -45);
  await expect(undo).toHaveAttribute('title', /Pose "UpperArm\.L"/);
  expect(await poseFields(page)).toEqual([0, 0, 0, 0, 0, -45, 1, 1, 1]);

  // Ctrl+C, Ctrl+Shift+V: the right arm gets the mirror image, +45 about its own Z; Ctrl+Shift+M selects it.
  await page.keyboard.press('Control+c');
  await expect(status).toContainText('Copied the pose of "UpperArm.L"');
  await page.keyboard.press('Control+Shift+V');
  await expect(undo).toHaveAttribute('title', /Paste flipped pose onto "UpperArm\.R"/);
  await page.keyboard.press('Control+Shift+M');
  await expect(page.getByRole('treeitem', { name: 'UpperArm.R', exact: true })).toHaveAttribute(
    'aria-selected',
    'true',
  );
  await expect.poll(() => fieldValue(page, 'Pose rotation Z')).toBe(45);

  // Alt+R clears the rotation to rest, as one undo step; undo brings it back.
  await page.keyboard.press('Alt+r');
  await expect(status).toContainText('Clear rotation of "UpperArm.R"');
  await expect.poll(() => fieldValue(page, 'Pose rotation Z')).toBe(0);
  expect(await poseFields(page)).toEqual(AT_REST);
  await page.keyboard.press('Control+z');
  await expect.poll(() => fieldValue(page, 'Pose rotation Z')).toBe(45);
  // The buttons do the same; pasting again changes nothing and records nothing.
  const pasteFlipped = page.getByRole('toolbar', { name: 'Pose tools' }).getByRole('button', { name: 'Paste flipped' });
  const before = await undo.getAttribute('title');
  await pasteFlipped.click();
  await expect(status).toContainText('Paste flipped changes nothing');
  await expect(undo).toHaveAttribute('title', before ?? '');

  // Key both arms and export.
  await insertKey(page, 'Rotation');
  await page.getByRole('treeitem', { name: 'UpperArm.L', exact: true }).click();
  await insertKey(page, 'Rotation');
  await expect(page.getByRole('button', { name: 'Key UpperArm.L at 0.00 s' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Key UpperArm.R at 0.00 s' })).toBeVisible();
  const glb = await exportAs(page, 'Export GLB');
  const dir = mkdtempSync(join(tmpdir(), 'bonework-posetools-'));
  try {
    const file = join(dir, 'humanoid.glb');
    writeFileSync(file, glb.bytes);
    const model = await loadThree(file);
    const nodes = (model.gltf.parser.json as { nodes: { name: string }[] }).nodes;
    const named = new Map<string, Object3D>();
    model.gltf.scene.traverse((o) => {
      const i = model.nodeIndex(o);
      if (i !== undefined) named.set(nodes[i].name, o);
    });
    // The rest in the file is as it was: the arm's node is not turned, only its clip is.
    expect(named.get('UpperArm.L')!.quaternion.angleTo(named.get('Hips')!.quaternion)).toBeLessThan(1e-6);
    expect(model.gltf.animations).toHaveLength(1);
    const mixer = new AnimationMixer(model.gltf.scene);
    const action = mixer.clipAction(model.gltf.animations[0]);
    action.setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    mixer.setTime(0);
    model.gltf.scene.updateMatrixWorld(true);
    const at = (name: string) => new Vector3().setFromMatrixPosition(named.get(name)!.matrixWorld);
    const ys = [...named.values()].map((o) => new Vector3().setFromMatrixPosition(o.matrixWorld).y);
    const height = Math.max(...ys) - Math.min(...ys);
    expect(height).toBeGreaterThan(1);
    for (const stem of ['UpperArm', 'LowerArm', 'Hand']) {
      const left = at(`${stem}.L`);
      const right = at(`${stem}.R`);
      const worst = Math.max(Math.abs(right.x + left.x), Math.abs(right.y - left.y), Math.abs(right.z - left.z));
      expect(worst / height, `${stem}.R mirrors ${stem}.L`).toBeLessThan(1e-4);
    }
    // And the arms did come down by 45°.
    const drop = at('UpperArm.L').y - at('Hand.L').y;
    const reach = at('Hand.L').x - at('UpperArm.L').x;
    expect(Math.atan2(drop, reach) * (180 / Math.PI)).toBeCloseTo(45, 3);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
