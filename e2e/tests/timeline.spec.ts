// The timeline as a user drives it: key a bone at 0 s and 1 s through the UI, scrub, export, and check
// the exported animation with `rig pose` and three.js (GLTFLoader + AnimationMixer).
import { test, expect } from '@playwright/test';
import { execFile } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { EDITOR_PORT } from '../playwright.config';
import { exportAs, insertKey, openEditor, scrubTo, setField, stablePixels } from './editorHelpers';
import { loadThree, threePose } from '../../packages/gltf-io/test/support/three-oracle';

const EDITOR = `http://localhost:${EDITOR_PORT}/`;
const REPO = fileURLToPath(new URL('../../', import.meta.url));
const BONE = 'b_Head_05';

interface PoseJson {
  primitives: { node: number; primitive: number; count: number; positions: number[] }[];
}

test('keys a bone at 0 s and 1 s, scrubs to 0.5 s, exports a clip that rig pose and three.js play the same', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openEditor(page, EDITOR);
  await page.getByRole('button', { name: 'Add clip' }).click();
  await expect(page.getByRole('combobox', { name: 'Clip' })).toHaveValue('3'); // after Fox's three clips
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  await page.getByRole('textbox', { name: 'Clip name' }).fill('Nod');
  await page.getByRole('textbox', { name: 'Clip name' }).press('Enter');
  await expect(page.getByRole('combobox', { name: 'Clip' }).locator('option:checked')).toHaveText('Nod');

  await page.getByRole('treeitem', { name: BONE }).click();
  await setField(page, 'Pose rotation Z', 0);
  await insertKey(page, 'Rotation');
  await expect(page.getByRole('button', { name: `Key ${BONE} at 0.00 s` })).toBeVisible();

  await setField(page, 'Current frame', 24);
  await expect(page.getByRole('status', { name: 'Current time' }).or(page.getByLabel('Current time'))).toContainText(
    '1.00 s',
  );
  await setField(page, 'Pose rotation Z', 90);
  await insertKey(page, 'Rotation');
  await page.getByRole('button', { name: `Expand ${BONE}` }).click();
  await expect(page.getByRole('button', { name: `Key ${BONE} rotation at 1.00 s` })).toBeVisible();
  await expect(page.getByRole('button', { name: `Key ${BONE} rotation at 0.00 s` })).toBeVisible();

  // Scrub: the properties show the interpolated pose and the viewport draws it.
  await scrubTo(page, 0);
  await expect(page.getByLabel('Current time')).toContainText('0.00 s');
  await expect(page.getByLabel('Pose rotation Z', { exact: true })).toHaveValue('0');
  const atStart = await stablePixels(page);
  await scrubTo(page, 0.5);
  await expect(page.getByLabel('Current time')).toContainText('0.50 s');
  await expect
    .poll(async () => Number(await page.getByLabel('Pose rotation Z', { exact: true }).inputValue()))
    .toBeCloseTo(45, 2);
  const halfway = await stablePixels(page);
  expect(halfway.checksum).not.toBe(atStart.checksum);
  // ↑ / ↓ jump between the keys.
  await page.getByRole('slider', { name: 'Playhead' }).focus();
  await page.keyboard.press('ArrowUp');
  await expect(page.getByLabel('Current time')).toContainText('1.00 s');
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  await expect(page.getByLabel('Current time')).toContainText('0.00 s');

  const glb = await exportAs(page, 'Export GLB');
  const dir = mkdtempSync(join(tmpdir(), 'bonework-timeline-'));
  try {
    const file = join(dir, glb.name);
    writeFileSync(file, glb.bytes);
    const run = async (time: number) => {
      const { stdout } = await promisify(execFile)(
        'npm',
        ['run', '--silent', 'rig', '--', 'pose', file, '--clip', 'Nod', '--time', String(time)],
        { cwd: REPO, maxBuffer: 64 << 20 },
      );
      return JSON.parse(stdout) as PoseJson;
    };
    const [ours, start] = await Promise.all([run(0.5), run(0)]);
    const model = await loadThree(file);
    const clip = model.gltf.animations.find((a) => a.name === 'Nod')!;
    expect(clip).toBeDefined();
    const theirs = threePose(model, clip, 0.5);
    expect(ours.primitives.map((p) => [p.node, p.primitive])).toEqual(theirs.map((p) => [p.node, p.primitive]));
    const min = [Infinity, Infinity, Infinity],
      max = [-Infinity, -Infinity, -Infinity];
    ours.primitives.forEach((p) =>
      p.positions.forEach((x, i) => ((min[i % 3] = Math.min(min[i % 3], x)), (max[i % 3] = Math.max(max[i % 3], x)))),
    );
    const diagonal = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
    let worst = 0,
      moved = 0;
    ours.primitives.forEach((p, i) => {
      for (let k = 0; k < p.positions.length; k++) {
        worst = Math.max(worst, Math.abs(p.positions[k] - theirs[i].positions[k]));
        moved = Math.max(moved, Math.abs(p.positions[k] - start.primitives[i].positions[k]));
      }
    });
    expect(worst / diagonal).toBeLessThan(1e-4);
    expect(moved / diagonal).toBeGreaterThan(1e-2); // the head did turn between 0 s and 0.5 s
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('dope sheet: I menu, click and box selection, copy/paste at the playhead, drag in time, interpolation, delete and undo, auto key', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openEditor(page, EDITOR);
  await page.getByRole('button', { name: 'Add clip' }).click();
  await page.getByRole('treeitem', { name: BONE }).click();
  await page.keyboard.press('i');
  await page.getByRole('menuitem', { name: 'Location, rotation & scale' }).click();
  await expect(page.getByRole('menu')).toHaveCount(0);
  await page.getByRole('button', { name: `Expand ${BONE}` }).click();
  const key = (path: string, time: string) => page.getByRole('button', { name: `Key ${BONE} ${path} at ${time} s` });
  for (const path of ['location', 'rotation', 'scale']) await expect(key(path, '0.00')).toBeVisible();

  // Click selects one key; Ctrl+C, move the playhead, Ctrl+V pastes it there.
  await key('rotation', '0.00').click();
  await expect(key('rotation', '0.00')).toHaveAttribute('aria-pressed', 'true');
  await expect(key('scale', '0.00')).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('Control+c');
  await setField(page, 'Current frame', 12);
  await key('rotation', '0.00').focus();
  await page.keyboard.press('Control+v');
  await expect(key('rotation', '0.50')).toHaveAttribute('aria-pressed', 'true');

  // Drag the pasted key 12 frames later.
  const ruler = page.getByRole('slider', { name: 'Playhead' });
  const pxPerSecond = (await ruler.boundingBox())!.width / Number(await ruler.getAttribute('aria-valuemax'));
  const at = (await key('rotation', '0.50').boundingBox())!;
  await page.mouse.move(at.x + at.width / 2, at.y + at.height / 2);
  await page.mouse.down();
  await page.mouse.move(at.x + at.width / 2 + 0.25 * pxPerSecond, at.y + at.height / 2, { steps: 3 });
  await page.mouse.move(at.x + at.width / 2 + 0.5 * pxPerSecond, at.y + at.height / 2, { steps: 3 });
  await page.mouse.up();
  await expect(key('rotation', '1.00')).toBeVisible();
  await expect(key('rotation', '0.50')).toHaveCount(0);

  // Interpolation of the selected key (the curve leaving it).
  await key('rotation', '0.00').click();
  await expect(page.getByRole('combobox', { name: 'Interpolation' })).toHaveValue('linear');
  await page.getByRole('combobox', { name: 'Interpolation' }).selectOption('constant');
  await expect(page.getByRole('combobox', { name: 'Interpolation' })).toHaveValue('constant');
  await page.getByRole('combobox', { name: 'Interpolation' }).selectOption('bezier');
  await expect(key('rotation', '0.00')).toHaveClass(/bezier/);

  // Delete (with the dope sheet focused), undo.
  await key('rotation', '1.00').click();
  await page.keyboard.press('Delete');
  await expect(key('rotation', '1.00')).toHaveCount(0);
  await page.keyboard.press('Control+z');
  await expect(key('rotation', '1.00')).toBeVisible();

  // Auto key: a pose edit keys the changed channel at the playhead.
  await page.getByRole('checkbox', { name: 'Auto key' }).check();
  await setField(page, 'Current frame', 36);
  await setField(page, 'Pose location X', 5);
  await expect(key('location', '1.50')).toBeVisible();
  await expect(key('rotation', '1.50')).toHaveCount(0);

  // Box selection over every row, then X deletes them all.
  const body = (await page.getByRole('group', { name: 'Dope sheet' }).boundingBox())!;
  await page.mouse.move(body.x + 120, body.y + 2); // from the labels, so that the keys at 0 s are inside
  await page.mouse.down();
  await page.mouse.move(body.x + body.width / 2, body.y + body.height / 2, { steps: 3 });
  await page.mouse.move(body.x + body.width - 4, body.y + body.height - 4, { steps: 3 });
  await page.mouse.up();
  await expect(key('location', '1.50')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('x');
  await expect(page.locator('.key-diamond')).toHaveCount(0);
  await expect(page.getByRole('treeitem', { name: BONE })).toBeVisible(); // X deleted keys, not the bone
});

test('Enter in a number field hands the keyboard back: I opens the Insert keyframe menu right after typing a frame', async ({
  page,
}) => {
  await openEditor(page, EDITOR);
  await page.getByRole('button', { name: 'Add clip' }).click();
  await page.getByRole('treeitem', { name: BONE }).click();
  await setField(page, 'Current frame', 12);
  await expect(page.getByLabel('Current frame', { exact: true })).toHaveValue('12');
  await page.keyboard.press('i');
  await expect(page.getByRole('menuitem', { name: 'Location, rotation & scale' })).toBeVisible();
});
