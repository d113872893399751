// The whole journey, as a student meets it in the built app, through the UI only: open an unrigged mesh,
// fit the humanoid template and adjust two joints, bind with automatic weights, paint a correction, undo
// and redo across the stroke and the bind, reload (autosave brings the work back), key three poses, scrub
// and play, export a GLB, and check the file with the Khronos validator, `rig info`, and `rig pose`
// against three.js. Each step saves a screenshot for docs/getting-started.md (see SHOTS).
import { test, expect, type Page } from '@playwright/test';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { importGltf } from '@bonework/gltf-io';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import {
  exportAs,
  fieldValue,
  insertKey,
  openEditor,
  scrubTo,
  setField,
  stablePixels,
  validate,
  viewportPixels,
} from './editorHelpers';
import { inspectVertex, meshStats, REPO, rig, shoot, silhouette } from './journeyHelpers';
import { loadThree, threePose } from '../../packages/gltf-io/test/support/three-oracle';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const MESH = join(REPO, 'public/models/unrigged-humanoid.glb');
/** The template's bones: 5 down the middle, 8 on each side. */
const TEMPLATE_BONES = 21;
const PAINTED = 'Chest';
const ARM = 'UpperArm.L';
const FOREARM = 'LowerArm.L';
/** Three poses of the left arm at frames 0, 12 and 24 (24 fps): rotation Z of the upper and lower arm, degrees. */
const POSES = [
  { frame: 0, upper: -45, lower: 0 },
  { frame: 12, upper: 15, lower: 40 },
  { frame: 24, upper: 30, lower: -10 },
] as const;

interface PoseJson {
  primitives: { node: number; primitive: number; count: number; positions: number[] }[];
}

const undoTitle = (page: Page) => page.getByRole('button', { name: 'Undo' });

/**
 * A page point in the middle of the figure's waist, and the waist's half width in pixels. The figure faces us
 * in a T-pose: the waist is the row 30 % of the way from the arms down to the feet.
 */
async function waistPoint(page: Page): Promise<{ x: number; y: number; half: number }> {
  const rows = await silhouette(page);
  const widest = Math.max(...rows.map((r) => r.right - r.left));
  const arms = rows.filter((r) => r.right - r.left >= 0.97 * widest);
  const armY = arms[Math.floor(arms.length / 2)].y;
  const bottom = rows[rows.length - 1].y;
  const waist = rows.find((r) => r.y >= armY + 0.3 * (bottom - armY))!;
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  return { x: box.x + (waist.left + waist.right) / 2, y: box.y + waist.y, half: (waist.right - waist.left) / 2 };
}

/** Zooms in with the mouse wheel over the viewport, so the figure fills more of it. */
async function zoomIn(page: Page): Promise<void> {
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -300);
  await stablePixels(page);
}

test('the journey: unrigged mesh → template → automatic weights → paint → undo/reload → three keys → export that validates and plays the same in three.js', async ({
  page,
}) => {
  test.setTimeout(300_000);
  const viewport = page.getByRole('application', { name: 'Viewport' });

  await test.step('open the built app and import the unrigged mesh through the file picker', async () => {
    await openEditor(page, APP);
    await expect(page.getByRole('treeitem', { name: 'b_Root_00' })).toBeVisible(); // the Fox sample on first start
    const chooser = page.waitForEvent('filechooser');
    await page.getByRole('button', { name: 'Open…' }).click();
    await (await chooser).setFiles(MESH);
    await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
    await expect(page.getByRole('alert')).toHaveCount(0);
    await zoomIn(page);
    await expect(page.getByRole('tab', { name: 'Edit' })).toHaveAttribute('aria-selected', 'true'); // no skin yet: Edit mode
    await expect(page.getByRole('treeitem', { name: 'b_Root_00' })).toHaveCount(0);
    await expect(page.locator('.statusbar')).toContainText('3,423 vertices');
    expect(await meshStats(page)).toEqual({ influences: 0, joints: 0 });
    expect((await stablePixels(page)).nonBackground).toBeGreaterThan(1000);
    await shoot(page, '01-import');
  });

  await test.step('place the humanoid template and adjust two joints', async () => {
    await page.getByLabel('Add template…').selectOption({ label: 'Humanoid' });
    await expect(undoTitle(page)).toHaveAttribute('title', /Add humanoid template/);
    for (const name of ['Hips', 'Chest', 'Head', ARM, FOREARM, 'LowerLeg.R'])
      await expect(page.getByRole('treeitem', { name, exact: true })).toBeVisible();
    await expect(page.getByRole('treeitem')).toHaveCount(2 + TEMPLATE_BONES); // the mesh's node, its mesh row, the bones
    await shoot(page, '02-template');

    // A numeric field: the neck a little lower (its rest location along the chest bone).
    await page.getByRole('treeitem', { name: 'Neck', exact: true }).click();
    const neckY = await fieldValue(page, 'Rest location Y');
    await setField(page, 'Rest location Y', Math.round((neckY - 0.03) * 1000) / 1000);
    await expect(undoTitle(page)).toHaveAttribute('title', /"Neck"/);
    expect(await fieldValue(page, 'Rest location Y')).toBeCloseTo(neckY - 0.03, 3);

    // A drag: G on the left elbow, the mouse moves it, Enter confirms.
    await page.getByRole('treeitem', { name: FOREARM, exact: true }).click();
    const elbow = [await fieldValue(page, 'Rest location X'), await fieldValue(page, 'Rest location Y')];
    const box = (await viewport.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await viewport.focus();
    const before = await stablePixels(page);
    await page.keyboard.press('g');
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2 + 12, { steps: 4 });
    await expect.poll(async () => (await viewportPixels(page)).checksum).not.toBe(before.checksum);
    await page.keyboard.press('Enter');
    await expect(undoTitle(page)).toHaveAttribute('title', new RegExp(`Move "${FOREARM.replace('.', '\\.')}"`));
    const moved = [await fieldValue(page, 'Rest location X'), await fieldValue(page, 'Rest location Y')];
    expect(Math.hypot(moved[0] - elbow[0], moved[1] - elbow[1])).toBeGreaterThan(0.005);
    await shoot(page, '03-joints');
  });

  await test.step('bind with automatic weights', async () => {
    // The bar may come and go between two polls on a fast machine: record its total while it is there.
    await page.evaluate(() => {
      const seen = window as unknown as { bindProgressMax?: string | null };
      seen.bindProgressMax = null;
      const observer = new MutationObserver(() => {
        const progress = document.querySelector('progress[aria-label="Binding"]');
        if (progress) seen.bindProgressMax = progress.getAttribute('max');
        else if (seen.bindProgressMax !== null) observer.disconnect(); // the bind has ended
      });
      observer.observe(document.body, { childList: true, subtree: true, attributes: true, attributeFilter: ['max'] });
    });
    await page.getByRole('button', { name: 'Automatic weights' }).click();
    const bar = page.getByRole('progressbar', { name: 'Binding' });
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { bindProgressMax?: string | null }).bindProgressMax))
      .toBe(String(TEMPLATE_BONES)); // a step per bone
    await expect(undoTitle(page)).toHaveAttribute('title', /Bind: automatic weights/, { timeout: 90_000 });
    await expect(bar).toHaveCount(0);
    await expect(page.getByRole('alert')).toHaveCount(0);
    const stats = await meshStats(page);
    expect(stats.joints).toBe(TEMPLATE_BONES);
    expect(stats.influences).toBeGreaterThan(3423); // every vertex has at least one bone
  });

  let stroke = { x: 0, y: 0, vertex: -1, before: 0 };
  let painted = { checksum: 0, influences: 0, unpaintedChecksum: 0 };
  await test.step('paint a correction in Weight Paint mode', async () => {
    await page.getByRole('tab', { name: 'Weight Paint' }).click();
    await page.getByRole('treeitem', { name: PAINTED, exact: true }).click();
    await expect(page.getByRole('region', { name: 'Weight paint' })).toContainText(PAINTED);
    await setField(page, 'Brush radius', 30);
    await setField(page, 'Brush strength', 1);
    await page.getByLabel('Grid').uncheck();
    const heat = await stablePixels(page);
    await shoot(page, '04-bind');

    const { x, y, half } = await waistPoint(page);
    const unpainted = await inspectVertex(page, x, y, PAINTED);
    stroke = { x, y, vertex: unpainted.vertex, before: unpainted.weight };
    expect(stroke.before).toBeLessThan(0.8);

    await page.mouse.move(x - 0.8 * half, y);
    await page.mouse.down();
    await page.mouse.move(x + 0.8 * half, y, { steps: 16 });
    await page.mouse.up();
    await expect(undoTitle(page)).toHaveAttribute('title', /Paint stroke/);
    const after = await stablePixels(page);
    expect(after.checksum).not.toBe(heat.checksum);
    const weight = (await inspectVertex(page, stroke.x, stroke.y, PAINTED)).weight;
    expect(weight).toBeGreaterThan(0.9);
    painted = {
      checksum: (await stablePixels(page)).checksum,
      influences: (await meshStats(page)).influences,
      unpaintedChecksum: heat.checksum,
    };
    await shoot(page, '05-paint');
  });

  await test.step('Ctrl+Z undoes the stroke, then the bind; Ctrl+Shift+Z redoes both', async () => {
    await viewport.focus();
    await page.keyboard.press('Control+z');
    await expect(undoTitle(page)).toHaveAttribute('title', /Bind: automatic weights/);
    const undone = (await inspectVertex(page, stroke.x, stroke.y, PAINTED)).field;
    await expect.poll(async () => Number(await undone.inputValue())).toBeCloseTo(stroke.before, 3);
    expect((await stablePixels(page)).checksum).toBe(painted.unpaintedChecksum);
    await page.keyboard.press('Control+z');
    await expect(undoTitle(page)).toHaveAttribute('title', new RegExp(`Move "${FOREARM.replace('.', '\\.')}"`));
    expect(await meshStats(page)).toEqual({ influences: 0, joints: 0 });
    await expect(
      page
        .getByRole('region', { name: 'Weight paint' })
        .getByRole('list', { name: 'Paint bones' })
        .getByRole('listitem'),
    ).toHaveCount(0);

    await page.keyboard.press('Control+Shift+z');
    await page.keyboard.press('Control+Shift+z');
    await expect(undoTitle(page)).toHaveAttribute('title', /Paint stroke/);
    expect((await meshStats(page)).influences).toBe(painted.influences);
    const redone = (await inspectVertex(page, stroke.x, stroke.y, PAINTED)).field;
    await expect.poll(async () => Number(await redone.inputValue())).toBeGreaterThan(0.9);
    expect((await stablePixels(page)).checksum).toBe(painted.checksum);
  });

  await test.step('reload: autosave brings the bound and painted figure back', async () => {
    await expect(page.locator('.statusbar')).toContainText('Autosaved');
    await page.evaluate(() =>
      (window as unknown as { bonework: { flushAutosave(): Promise<void> } }).bonework.flushAutosave(),
    );
    await page.reload();
    await page.waitForFunction(() => 'bonework' in window);
    await expect(page.getByRole('status').filter({ hasText: 'Restored unrigged-humanoid' })).toBeVisible();
    await expect(page.getByRole('treeitem', { name: PAINTED, exact: true })).toBeVisible();
    expect(await meshStats(page)).toEqual({ influences: painted.influences, joints: TEMPLATE_BONES });
    await page.getByRole('tab', { name: 'Weight Paint' }).click();
    await page.getByRole('treeitem', { name: PAINTED, exact: true }).click();
    await page.getByLabel('Grid').uncheck();
    await zoomIn(page); // the restored figure is framed as after opening it, so the same zoom shows the same view
    const waist = await waistPoint(page);
    const restored = await inspectVertex(page, waist.x, waist.y, PAINTED);
    expect(restored.vertex).toBe(stroke.vertex); // the same view as before the reload
    expect(restored.weight).toBeGreaterThan(0.9);
    await shoot(page, '06-reload');
  });

  await test.step('key three poses of the arm on the timeline', async () => {
    await page.getByRole('tab', { name: 'Pose' }).click();
    for (const pose of POSES) {
      await setField(page, 'Current frame', pose.frame);
      for (const [bone, z] of [
        [ARM, pose.upper],
        [FOREARM, pose.lower],
      ] as const) {
        await page.getByRole('treeitem', { name: bone, exact: true }).click();
        await setField(page, 'Pose rotation Z', z);
        await insertKey(page, 'Rotation');
      }
      const time = (pose.frame / 24).toFixed(2);
      await expect(page.getByRole('button', { name: `Key ${ARM} at ${time} s` })).toBeVisible();
      await expect(page.getByRole('button', { name: `Key ${FOREARM} at ${time} s` })).toBeVisible();
      if (pose.frame > 0) continue;
      // The first key made a clip: name it.
      await expect(page.getByRole('combobox', { name: 'Clip' })).toHaveValue('0');
      await page.getByRole('textbox', { name: 'Clip name' }).fill('Wave');
      await page.getByRole('textbox', { name: 'Clip name' }).press('Enter');
      await expect(page.getByRole('combobox', { name: 'Clip' }).locator('option:checked')).toHaveText('Wave');
    }
    await shoot(page, '07-keys');
  });

  await test.step('scrub and play', async () => {
    await scrubTo(page, 0);
    await expect(page.getByLabel('Current time')).toContainText('0.00 s');
    await page.getByRole('treeitem', { name: ARM, exact: true }).click();
    await expect.poll(() => fieldValue(page, 'Pose rotation Z')).toBeCloseTo(POSES[0].upper, 1);
    const start = await stablePixels(page);
    await scrubTo(page, 0.25);
    await expect(page.getByLabel('Current time')).toContainText('0.25 s');
    await expect.poll(() => fieldValue(page, 'Pose rotation Z')).toBeCloseTo((POSES[0].upper + POSES[1].upper) / 2, 1);
    expect((await stablePixels(page)).checksum).not.toBe(start.checksum);
    await shoot(page, '08-scrub');

    await page.getByRole('button', { name: 'Play' }).click();
    await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
    const first = await viewportPixels(page);
    await expect.poll(async () => (await viewportPixels(page)).checksum).not.toBe(first.checksum);
    await expect.poll(async () => page.getByLabel('Current time').innerText()).not.toContain('0.25 s');
    await page.getByRole('button', { name: 'Pause' }).click();
    await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  });

  const dir = mkdtempSync(join(tmpdir(), 'bonework-journey-'));
  try {
    const file = join(dir, 'unrigged-humanoid.glb');
    await test.step('export a GLB that validates with 0 errors', async () => {
      const glb = await exportAs(page, 'Export GLB');
      expect(glb.name).toBe('unrigged-humanoid.glb');
      await expect(page.getByRole('status').filter({ hasText: 'Exported unrigged-humanoid.glb' })).toBeVisible();
      await expect(page.locator('.statusbar')).not.toContainText('not exported');
      await shoot(page, '09-export');
      writeFileSync(file, glb.bytes);
      const report = await validate(glb.bytes);
      expect(report.messages).toEqual([]);
      expect(report.errors).toBe(0);

      // The file holds the bind and the stroke: every vertex weighted, sums of 1, the painted vertex on the chest.
      const { document } = await importGltf(new Uint8Array(glb.bytes));
      expect(document.skins).toHaveLength(1);
      const chest = document.skins[0].joints.indexOf(PAINTED);
      expect(chest).toBeGreaterThanOrEqual(0);
      let paintedWeight = 0;
      for (const primitive of document.meshes[0].primitives) {
        const { influences, joints, weights } = primitive.skin!;
        for (let v = 0; v < primitive.vertexCount; v++) {
          let sum = 0;
          for (let k = 0; k < influences; k++) sum += weights[v * influences + k];
          expect(Math.abs(sum - 1), `vertex ${v} sums to ${sum}`).toBeLessThan(1e-3);
          if (v !== stroke.vertex) continue;
          for (let k = 0; k < influences; k++)
            if (joints[v * influences + k] === chest)
              paintedWeight = Math.max(paintedWeight, weights[v * influences + k]);
        }
      }
      expect(paintedWeight).toBeGreaterThan(0.9);
    });

    await test.step('rig info shows the skeleton and the clip; rig pose matches three.js at three times', async () => {
      const times = [0.2, 0.5, 0.9]; // between keys, on the middle key, between keys
      const [infoText, ...poses] = await Promise.all([
        rig(['info', file]),
        ...times.map((t) => rig(['pose', file, '--clip', 'Wave', '--time', String(t)])),
      ]);
      expect(infoText).toMatch(new RegExp(`skins: 1\\n  \\[0\\] .*: ${TEMPLATE_BONES} joints, root "Hips"`));
      expect(infoText).toMatch(/clips: 1\n {2}\[0\] "Wave": 1\.000 s, 2 channel\(s\), LINEAR/);
      expect(infoText).toContain(`nodes: ${1 + TEMPLATE_BONES}\n`);
      expect(infoText).toMatch(/"Humanoid": 2 primitive\(s\), 3423 vertices, 4 influences per vertex/);

      const model = await loadThree(file);
      const clip = model.gltf.animations.find((a) => a.name === 'Wave')!;
      expect(clip).toBeDefined();
      const ours = poses.map((p) => JSON.parse(p) as PoseJson);
      const min = [Infinity, Infinity, Infinity],
        max = [-Infinity, -Infinity, -Infinity];
      ours[0].primitives.forEach((p) =>
        p.positions.forEach((x, i) => ((min[i % 3] = Math.min(min[i % 3], x)), (max[i % 3] = Math.max(max[i % 3], x)))),
      );
      const diagonal = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
      times.forEach((t, k) => {
        const theirs = threePose(model, clip, t);
        expect(ours[k].primitives.map((p) => [p.node, p.primitive])).toEqual(theirs.map((p) => [p.node, p.primitive]));
        let worst = 0;
        ours[k].primitives.forEach((p, i) =>
          p.positions.forEach((x, j) => (worst = Math.max(worst, Math.abs(x - theirs[i].positions[j])))),
        );
        expect(worst / diagonal, `rig pose vs three.js at ${t} s`).toBeLessThan(1e-4);
      });
      // The arm did move between the keys.
      let moved = 0;
      ours[0].primitives.forEach((p, i) =>
        p.positions.forEach((x, j) => (moved = Math.max(moved, Math.abs(x - ours[2].primitives[i].positions[j])))),
      );
      expect(moved / diagonal).toBeGreaterThan(0.05);
    });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
