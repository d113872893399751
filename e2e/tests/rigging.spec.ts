// Rigging as a student does it: open the unrigged sample, click three bones up the left arm, bind with
// automatic weights, pose the elbow and see the forearm (and only the arm) move; undo puts it back.
import { test, expect, type Page } from '@playwright/test';
import { EDITOR_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

// RIGGING_EDITOR_URL points the test at another dev server (e.g. one without HMR while others edit the repo).
const EDITOR = process.env.RIGGING_EDITOR_URL ?? `http://localhost:${EDITOR_PORT}/`;

interface Snapshot {
  readonly w: number;
  readonly h: number;
  /** RGB per pixel of the canvas at half its CSS size (a pixel of the snapshot is 2×2 CSS pixels). */
  readonly rgb: Buffer;
}

/** Half a CSS pixel per snapshot pixel keeps the transfer small on a loaded machine. */
const SCALE = 0.5;

async function snapshot(page: Page): Promise<Snapshot> {
  const { w, h, data } = await page
    .getByRole('application', { name: 'Viewport' })
    .evaluate((canvas: HTMLCanvasElement, scale: number) => {
      const w = Math.round(canvas.clientWidth * scale),
        h = Math.round(canvas.clientHeight * scale);
      const c = document.createElement('canvas');
      c.width = w;
      c.height = h;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(canvas, 0, 0, w, h);
      const rgba = ctx.getImageData(0, 0, w, h).data;
      let binary = '';
      for (let i = 0; i < rgba.length; i += 4) binary += String.fromCharCode(rgba[i], rgba[i + 1], rgba[i + 2]);
      return { w, h, data: btoa(binary) };
    }, SCALE);
  return { w, h, rgb: Buffer.from(data, 'base64') };
}

/** The picture once two reads 250 ms apart agree. */
async function stableSnapshot(page: Page): Promise<Snapshot> {
  let last = await snapshot(page);
  for (let i = 0; i < 40; i++) {
    await page.waitForTimeout(250);
    const now = await snapshot(page);
    if (now.rgb.equals(last.rgb)) return now;
    last = now;
  }
  throw new Error('the viewport never stopped changing');
}

/** Whether pixel k differs between two snapshots by more than antialiasing noise. */
function differs(a: Buffer, b: Buffer, k: number): boolean {
  const o = 3 * k;
  return Math.abs(a[o] - b[o]) + Math.abs(a[o + 1] - b[o + 1]) + Math.abs(a[o + 2] - b[o + 2]) > 30;
}

/** A fresh editor on the unrigged sample. The dev server may reload the page once while it optimizes
 * dependencies, so the editor is opened again once the network has settled. */
async function openUnriggedSample(page: Page): Promise<void> {
  await openEditor(page, EDITOR);
  await page.waitForLoadState('networkidle');
  await openEditor(page, EDITOR);
  await page.getByLabel('Open sample').selectOption({ label: 'Unrigged sample' });
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
}

/** The widest row of the figure against the background colour `bg` (the arms of a T-pose), in snapshot pixels. */
function widestRow(s: Snapshot, bg: Buffer): { y: number; left: number; right: number } {
  let best = { y: 0, left: 0, right: -1 };
  for (let y = 0; y < s.h; y++) {
    let l = -1,
      r = -1;
    for (let x = 0; x < s.w; x++) {
      if (!differs(s.rgb.subarray(3 * (y * s.w + x)), bg, 0)) continue;
      if (l < 0) l = x;
      r = x;
    }
    if (r - l > best.right - best.left) best = { y, left: l, right: r };
  }
  return best;
}

test('place a bone chain by clicking on the unrigged mesh, bind automatically, pose the elbow: the forearm follows; undo', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openUnriggedSample(page);
  await expect(page.getByRole('tab', { name: 'Edit' })).toHaveAttribute('aria-selected', 'true');
  await page.getByLabel('Grid').uncheck();

  // Find the arms: the widest row of the figure's silhouette (it stands in a T-pose, facing us).
  const empty = await stableSnapshot(page);
  const bg = Buffer.from(empty.rgb.subarray(0, 3));
  const rows: { y: number; left: number; right: number }[] = [];
  for (let y = 0; y < empty.h; y++) {
    let left = -1,
      right = -1;
    for (let x = 0; x < empty.w; x++) {
      if (!differs(empty.rgb.subarray(3 * (y * empty.w + x)), bg, 0)) continue;
      if (left < 0) left = x;
      right = x;
    }
    rows.push({ y, left, right });
  }
  // The middle of the band of rows nearly as wide as the widest: the arms' axis.
  const widest = Math.max(...rows.map((r) => r.right - r.left));
  const band = rows.filter((r) => r.right - r.left >= 0.97 * widest);
  const best = band[Math.floor(band.length / 2)];
  const centre = (best.left + best.right) / 2 / SCALE;
  const half = (best.right - best.left) / 2 / SCALE;
  const armY = best.y / SCALE;
  expect(half).toBeGreaterThan(100);

  // A root in the chest, then three clicks from the shoulder to the wrist of the arm on the right of the
  // screen: a chain of four bones (without the root, the legs would take the nearest arm bone).
  const viewport = page.getByRole('application', { name: 'Viewport' });
  const box = (await viewport.boundingBox())!;
  const along = [0.3, 0.55, 0.8].map((f) => centre + f * half);
  const chest = rows[Math.round(best.y + 0.25 * half * SCALE)];
  await page.mouse.click(box.x + (chest.left + chest.right) / 2 / SCALE, box.y + chest.y / SCALE);
  for (const x of along) await page.mouse.click(box.x + x, box.y + armY);
  for (const name of ['Bone', 'Bone.001', 'Bone.002', 'Bone.003'])
    await expect(page.getByRole('treeitem', { name, exact: true })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute(
    'title',
    /Extrude "Bone\.003" from "Bone\.002"/,
  );
  // A bone of its own for each leg (a click on the background first selects nothing, so the next click adds a root):
  // legs without bones would take a share of whichever bone their vertices see, the forearm included.
  const legRow = Math.round(best.y + 1.0 * half * SCALE);
  const runs: [number, number][] = [];
  for (let x = 0; x < empty.w; x++) {
    if (!differs(empty.rgb.subarray(3 * (legRow * empty.w + x)), bg, 0)) continue;
    if (runs.length && runs[runs.length - 1][1] === x - 1) runs[runs.length - 1][1] = x;
    else runs.push([x, x]);
  }
  expect(runs.length).toBeGreaterThanOrEqual(2);
  for (const run of [runs[0], runs[runs.length - 1]]) {
    await page.mouse.click(box.x + 4, box.y + 4);
    await page.mouse.click(box.x + (run[0] + run[1]) / 2 / SCALE, box.y + legRow / SCALE);
  }
  await expect(page.getByRole('treeitem', { name: 'Bone.005', exact: true })).toBeVisible();

  // Bind with automatic weights: a progress bar per bone while the worker runs, one undo step at the end.
  await page.getByRole('button', { name: 'Automatic weights' }).click();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Bind: automatic weights/, {
    timeout: 60_000,
  });
  await expect(page.getByRole('progressbar', { name: 'Binding' })).toHaveCount(0);
  await expect(page.getByRole('alert')).toHaveCount(0);

  // Pose mode: turn the elbow (Bone.002) by 60° about Z. The forearm swings; the rest of the figure stays.
  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.getByRole('treeitem', { name: 'Bone.002', exact: true }).click();
  const before = await stableSnapshot(page);
  const rotZ = page.getByRole('spinbutton', { name: 'Pose rotation Z' });
  await rotZ.fill('60');
  await rotZ.press('Enter');
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Pose "Bone\.002"/);
  const after = await stableSnapshot(page);

  let changed = 0,
    nearArm = 0,
    sumX = 0;
  const elbowX = along[1];
  for (let y = 0; y < before.h; y++) {
    for (let x = 0; x < before.w; x++) {
      if (!differs(before.rgb, after.rgb, y * before.w + x)) continue;
      const cx = x / SCALE,
        cy = y / SCALE; // CSS pixels
      changed++;
      sumX += cx;
      if (cx > elbowX - 0.2 * half && Math.abs(cy - armY) < 0.9 * half) nearArm++;
    }
  }
  expect(changed).toBeGreaterThan(150);
  expect(nearArm / changed).toBeGreaterThan(0.9); // the change is where the forearm is, beyond the elbow
  expect(sumX / changed).toBeGreaterThan(elbowX);

  // Undo: the picture is the bound rest pose again.
  await page.getByRole('button', { name: 'Undo' }).click();
  const undone = await stableSnapshot(page);
  let still = 0;
  for (let k = 0; k < before.w * before.h; k++) if (differs(undone.rgb, before.rgb, k)) still++;
  expect(still).toBeLessThan(10);
});

test('a humanoid template fitted to the mesh; automatic weights show per-bone progress and Cancel leaves the document unbound', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openUnriggedSample(page);
  await page.getByLabel('Add template…').selectOption({ label: 'Humanoid' });
  for (const name of ['Hips', 'UpperArm.L', 'UpperArm.R', 'Foot.R'])
    await expect(page.getByRole('treeitem', { name, exact: true })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Add humanoid template/);

  await page.getByRole('button', { name: 'Automatic weights' }).click();
  const bar = page.getByRole('progressbar', { name: 'Binding' });
  await expect(bar).toBeVisible();
  expect(Number(await bar.getAttribute('max'))).toBe(21); // every template bone deforms
  await page.getByRole('button', { name: 'Cancel' }).click();
  await expect(bar).toHaveCount(0);
  await expect(page.getByRole('status').filter({ hasText: 'Bind cancelled' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Add humanoid template/);

  // The fast bind then works at once, as one undo step.
  await page.getByRole('button', { name: 'Nearest bone (fast)' }).click();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Bind: nearest bone/);
});

test('Edit mode: X-mirror makes .L/.R twins; G moves a joint at rest as one undo step, Esc cancels', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openUnriggedSample(page);
  await page.getByLabel('X-mirror').check();
  await page.getByLabel('Grid').uncheck();
  const empty = await stableSnapshot(page);
  const bg = Buffer.from(empty.rgb.subarray(0, 3));
  // The rightmost figure pixel of the widest row is a hand: click a little inside it.
  const { y: y0, left, right } = widestRow(empty, bg);
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  const x = left + 0.8 * (right - left);
  await page.mouse.click(box.x + x / SCALE, box.y + (y0 + 1) / SCALE);
  await expect(page.getByRole('treeitem', { name: 'Bone.L', exact: true })).toBeVisible();
  await expect(page.getByRole('treeitem', { name: 'Bone.R', exact: true })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Add bone "Bone\.L" and "Bone\.R"/);

  const restX = page.getByRole('spinbutton', { name: 'Rest location X' });
  const before = Number(await restX.inputValue());
  expect(before).toBeGreaterThan(0.1); // on the character's left (+X), the right of the screen
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.getByRole('application', { name: 'Viewport' }).focus();
  await page.keyboard.press('g');
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 4 });
  await expect.poll(async () => Number(await restX.inputValue())).toBeGreaterThan(before + 0.01);
  await page.keyboard.press('Escape');
  await expect.poll(async () => Number(await restX.inputValue())).toBeCloseTo(before, 3);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.keyboard.press('g');
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 4 });
  await page.keyboard.press('Enter');
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Move "Bone\.L"/);
  const moved = Number(await restX.inputValue());
  expect(moved).toBeGreaterThan(before + 0.01);
  // The twin moved to the mirror image.
  await page.getByRole('treeitem', { name: 'Bone.R', exact: true }).click();
  await expect.poll(async () => Number(await restX.inputValue())).toBeCloseTo(-moved, 3);
});

/** Pixels drawn in the active bone's orange (x-ray blends it a little with the mesh behind). */
function orangePixels(s: Snapshot, cx: number, cy: number, radius: number): number {
  let n = 0;
  for (let y = Math.max(0, Math.round((cy - radius) * SCALE)); y < Math.min(s.h, (cy + radius) * SCALE); y++) {
    for (let x = Math.max(0, Math.round((cx - radius) * SCALE)); x < Math.min(s.w, (cx + radius) * SCALE); x++) {
      const o = 3 * (y * s.w + x);
      if (s.rgb[o] > 170 && s.rgb[o] - s.rgb[o + 2] > 70 && s.rgb[o + 1] > 100) n++;
    }
  }
  return n;
}

test('a bone added after a bind is drawn and picked at once (Edit and Pose mode, renamed, deleted); no zero-length bones', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openUnriggedSample(page);
  await page.getByLabel('Grid').uncheck();
  const empty = await stableSnapshot(page);
  const bg = Buffer.from(empty.rgb.subarray(0, 3));
  // The widest row of the T-posed figure: its arms.
  const { y: armY, left, right } = widestRow(empty, bg);
  const viewport = page.getByRole('application', { name: 'Viewport' });
  const box = (await viewport.boundingBox())!;
  const at = (f: number) => ({ x: (left + f * (right - left)) / SCALE, y: (armY + 1) / SCALE });
  const click = (p: { x: number; y: number }) => page.mouse.click(box.x + p.x, box.y + p.y);
  const undo = page.getByRole('button', { name: 'Undo' });

  // Two bones up the arm, bound.
  await click(at(0.6));
  await click(at(0.75));
  await expect(page.getByRole('treeitem', { name: 'Bone.001', exact: true })).toBeVisible();
  await page.getByRole('button', { name: 'Nearest bone (fast)' }).click();
  await expect(undo).toHaveAttribute('title', /Bind: nearest bone/);

  // A bone extruded after the bind: drawn (the active bone's orange around its joint) and pickable.
  const added = at(0.9);
  await click(added);
  await expect(undo).toHaveAttribute('title', /Extrude "Bone\.002" from "Bone\.001"/);
  expect(orangePixels(await stableSnapshot(page), added.x, added.y, 60)).toBeGreaterThan(3);
  // A second click on its joint selects it: it makes no bone of zero length under it.
  await click(at(0.6));
  await expect(page.getByRole('treeitem', { name: 'Bone', exact: true })).toHaveAttribute('aria-selected', 'true');
  await click(added);
  await expect(page.getByRole('treeitem', { name: 'Bone.002', exact: true })).toHaveAttribute('aria-selected', 'true');
  await click(added);
  await expect(page.getByRole('treeitem', { name: 'Bone.003', exact: true })).toHaveCount(0);
  await expect(undo).toHaveAttribute('title', /Extrude "Bone\.002" from "Bone\.001"/);

  // Pose mode draws it too, and a rename keeps it drawn and highlighted.
  await page.getByRole('tab', { name: 'Pose' }).click();
  expect(orangePixels(await stableSnapshot(page), added.x, added.y, 60)).toBeGreaterThan(3);
  await page.getByRole('treeitem', { name: 'Bone.002', exact: true }).dblclick();
  await page.getByRole('textbox', { name: 'New name' }).fill('Hand.L');
  await page.keyboard.press('Enter');
  await expect(page.getByRole('treeitem', { name: 'Hand.L', exact: true })).toHaveAttribute('aria-selected', 'true');
  expect(orangePixels(await stableSnapshot(page), added.x, added.y, 60)).toBeGreaterThan(3);

  // Deleted: gone from the view at once.
  await page.getByRole('tab', { name: 'Edit' }).click();
  await viewport.focus();
  await page.keyboard.press('x');
  await expect(page.getByRole('treeitem', { name: 'Hand.L', exact: true })).toHaveCount(0);
  expect(orangePixels(await stableSnapshot(page), added.x, added.y, 60)).toBe(0);

  // Zoomed in, a click just beyond the new joint's pick radius but too close for a bone is refused with a reason.
  await click(at(0.75));
  await expect(page.getByRole('treeitem', { name: 'Bone.001', exact: true })).toHaveAttribute('aria-selected', 'true');
  const centre = { x: box.width / 2, y: box.height / 2 };
  await page.mouse.move(box.x + centre.x, box.y + centre.y);
  for (let i = 0; i < 12; i++) await page.mouse.wheel(0, -400);
  await click(centre);
  await expect(undo).toHaveAttribute('title', /Extrude "Bone\.002" from "Bone\.001"/);
  const count = await page.getByRole('treeitem').count();
  await click({ x: centre.x + 16, y: centre.y });
  await expect(page.getByRole('status').filter({ hasText: /Too close to the joint of "Bone\.002"/ })).toBeVisible();
  await expect(page.getByRole('treeitem')).toHaveCount(count);
  await expect(undo).toHaveAttribute('title', /Extrude "Bone\.002" from "Bone\.001"/);
});

test('Edit mode on an empty document: a click says there is no mesh to put bones in', async ({ page }) => {
  await openEditor(page, EDITOR);
  await page.waitForLoadState('networkidle');
  await openEditor(page, EDITOR);
  await page.getByRole('button', { name: 'New' }).click();
  await expect(page.getByRole('status').filter({ hasText: 'New document' })).toBeVisible();
  await page.getByRole('tab', { name: 'Edit' }).click();
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect(
    page.getByRole('status').filter({ hasText: 'There is no mesh to put bones in: import a model' }),
  ).toBeVisible();
  await expect(page.getByRole('treeitem')).toHaveCount(0);
});

test('Edit mode with X-mirror: a click a few pixels off the centre line makes one centre bone on the mirror plane; further off, a .L/.R pair', async ({
  page,
}) => {
  test.setTimeout(150_000);
  await openUnriggedSample(page);
  await page.getByLabel('Grid').uncheck();
  const viewport = page.getByRole('application', { name: 'Viewport' });
  const box = (await viewport.boundingBox())!;
  // Zoomed out, a few pixels are a good part of the figure: more than a fixed share of its size.
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 2; i++) await page.mouse.wheel(0, 400);
  const empty = await stableSnapshot(page);
  const bg = Buffer.from(empty.rgb.subarray(0, 3));
  const { y: armY, left, right } = widestRow(empty, bg);
  const at = (f: number) => ({ x: (left + f * (right - left)) / SCALE, y: (armY + 1) / SCALE });
  const click = (p: { x: number; y: number }) => page.mouse.click(box.x + p.x, box.y + p.y);
  const restX = page.getByRole('spinbutton', { name: 'Rest location X' });
  const undo = page.getByRole('button', { name: 'Undo' });

  // Where the centre line is on screen: two root bones on the arm give world X against screen x.
  const a = at(0.65),
    b = at(0.85);
  await click(a);
  await expect(page.getByRole('treeitem', { name: 'Bone', exact: true })).toBeVisible();
  const xa = Number(await restX.inputValue());
  await click({ x: 4, y: 4 }); // selects nothing: the next bone is a root too
  await click(b);
  await expect(page.getByRole('treeitem', { name: 'Bone.001', exact: true })).toBeVisible();
  const xb = Number(await restX.inputValue());
  const perPixel = (xb - xa) / (b.x - a.x);
  expect(perPixel).toBeGreaterThan(0);
  const centreX = a.x - xa / perPixel;
  await viewport.focus();
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  await expect(page.getByRole('treeitem', { name: 'Bone', exact: true })).toHaveCount(0);

  // The chest, a little below the arms: 5 px right of the centre line is one centre bone, on the plane.
  await page.getByLabel('X-mirror').check();
  const chest = { x: centreX + 5, y: (armY + 0.15 * (right - left)) / SCALE };
  await click(chest);
  await expect(page.getByRole('treeitem', { name: 'Bone', exact: true })).toBeVisible();
  await expect(undo).toHaveAttribute('title', /Add bone "Bone" \(/);
  await expect(page.getByRole('treeitem', { name: /^Bone\.(L|R)$/ })).toHaveCount(0);
  expect(Number(await restX.inputValue())).toBe(0);

  // Further out on the arm: a mirrored pair.
  await click({ x: 4, y: 4 });
  await click(at(0.75));
  await expect(page.getByRole('treeitem', { name: 'Bone.L', exact: true })).toBeVisible();
  await expect(page.getByRole('treeitem', { name: 'Bone.R', exact: true })).toBeVisible();
});
