// The graph editor as a user drives it, on the built app: three location keys on a Fox bone, both
// segments eased in-out with T, the middle key's handles made free with V and its out handle dragged up.
// three.js plays the exported clip: the first segment at the smoothstep's closed form, the second at the
// Hermite's with the slope the drag gave (read from where the keys and the mouse were on screen).
import { test, expect, type Locator } from '@playwright/test';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Interpolant, KeyframeTrack } from 'three';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, insertKey, openEditor, setField, validate } from './editorHelpers';
import { loadThree } from '../../packages/gltf-io/test/support/three-oracle';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const BONE = 'b_Head_05';
/** Frames (24 fps) and pose location X of the three keys. */
const KEYS = [
  { frame: 0, x: 2 },
  { frame: 12, x: 6 },
  { frame: 24, x: 4 },
];

const interpolant = (track: KeyframeTrack) =>
  (track as unknown as { createInterpolant(): Interpolant }).createInterpolant();

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = (await locator.boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

test('graph editor: T eases keys in-out, V frees a key, its dragged handle bends the next segment; three.js plays both closed forms', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openEditor(page, APP);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('button', { name: 'Add clip' }).click();
  const clipName = await page.getByRole('combobox', { name: 'Clip' }).locator('option:checked').innerText();
  await page.getByRole('treeitem', { name: BONE }).click();
  for (const { frame, x } of KEYS) {
    await setField(page, 'Current frame', frame);
    await setField(page, 'Pose location X', x);
    await insertKey(page, 'Location');
  }

  await page.getByRole('button', { name: 'Graph editor' }).click();
  const key = (frame: number) =>
    page.getByRole('button', { name: `Key ${BONE} location X at ${(frame / 24).toFixed(2)} s` });
  await key(0).click();
  await key(12).click({ modifiers: ['Shift'] });
  await expect(key(12)).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('t');
  await page.getByRole('menu', { name: 'Interpolation' }).getByRole('menuitem', { name: 'Ease in-out' }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Ease in-out' })).toBeVisible();

  await key(12).click();
  await page.keyboard.press('v');
  await page.getByRole('menu', { name: 'Handle type' }).getByRole('menuitem', { name: 'Free' }).click();
  const handle = page.getByRole('button', { name: `Out handle of ${BONE} location X at 0.50 s` });
  await expect(handle).toBeVisible();
  await expect(page.getByRole('button', { name: `In handle of ${BONE} location X at 0.50 s` })).toBeVisible();

  // Where the keys are on screen gives the view's scale; the drag's end gives the slope it set.
  const [k1, k2, from] = [await centre(key(12)), await centre(key(24)), await centre(handle)];
  const drop = { x: from.x, y: from.y - 40 };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(drop.x, drop.y - 10, { steps: 3 });
  await page.mouse.move(drop.x, drop.y, { steps: 2 });
  await page.mouse.up();
  await expect(page.getByRole('status').filter({ hasText: 'Drag out handle' })).toBeVisible();

  const glb = await exportAs(page, 'Export GLB');
  expect((await validate(glb.bytes)).errors).toBe(0);
  const dir = mkdtempSync(join(tmpdir(), 'bonework-graph-'));
  try {
    const file = join(dir, glb.name);
    writeFileSync(file, glb.bytes);
    const clip = (await loadThree(file)).gltf.animations.find((a) => a.name === clipName)!;
    const track = clip.tracks.find((t) => t.name.endsWith('.position'))!;
    const play = interpolant(track);
    const x = (t: number) => (play.evaluate(t) as ArrayLike<number>)[0];
    const [t0, t1, t2] = KEYS.map((k) => k.frame / 24);
    const [v0, v1, v2] = [x(t0), x(t1), x(t2)];
    // The pose fields are relative to the rest (scaled by it), the track absolute: the keys differ, that is all.
    expect(Math.abs(v1 - v0)).toBeGreaterThan(0.5);
    expect(Math.abs(v2 - v1)).toBeGreaterThan(0.2);

    // Segment 1, eased in-out: v0 + Δ·(3u² − 2u³) at u = ¼ and ¾.
    for (const u of [0.25, 0.75])
      expect(x(t0 + (t1 - t0) * u)).toBeCloseTo(v0 + (v1 - v0) * (3 * u * u - 2 * u ** 3), 5);

    // Segment 2: Hermite at u = ½ with m0 the dragged slope and m1 = 0 (eased): (v1 + v2)/2 + Δt·m0/8.
    const secondsPerPixel = (t2 - t1) / (k2.x - k1.x);
    const valuePerPixel = (v2 - v1) / (k2.y - k1.y);
    const slope = ((drop.y - k1.y) * valuePerPixel) / ((drop.x - k1.x) * secondsPerPixel);
    const mid = x((t1 + t2) / 2);
    const hermite = (v1 + v2) / 2 + ((t2 - t1) * slope) / 8;
    expect(Math.abs(mid - hermite)).toBeLessThan(2e-3 * Math.abs(v2 - v1));
    expect(Math.abs(mid - (v1 + v2) / 2)).toBeGreaterThan(0.05); // the drag did bend it
    // Free: the in-side of the middle key is still flat (segment 1's end stays eased).
    const h = 1e-3;
    expect(Math.abs(x(t1) - x(t1 - h)) / h).toBeLessThan(0.05 * Math.abs((v1 - v0) / (t1 - t0)));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }

  // Each edit was one undo step: undo the drag, and the second segment is eased again.
  await page.keyboard.press('Control+z');
  await expect(page.getByRole('status').filter({ hasText: 'Undo Drag out handle' })).toBeVisible();
});
