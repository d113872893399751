// Key tools as a user drives them, on the built app: the Fox sample's Survey clip simplified from the Key
// menu at a tolerance; the key count drops, three.js plays the exported clip within that tolerance of the
// original file's clip at 20 times, and undo brings every key back.
import { test, expect } from '@playwright/test';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Quaternion, Vector3, type AnimationClip, type Interpolant, type KeyframeTrack } from 'three';
import { EDITOR_PORT, STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { ASSETS, exportAs, openEditor } from './editorHelpers';
import { loadThree } from '../../packages/gltf-io/test/support/three-oracle';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const ROTATION_TOLERANCE = 0.5; // degrees
const LOCATION_TOLERANCE = 0.01; // Fox units

/** The interpolant three.js samples a track with (its typings leave the method out). */
const interpolant = (track: KeyframeTrack) =>
  (track as unknown as { createInterpolant(): Interpolant }).createInterpolant();

const keyCount = (clip: AnimationClip) => clip.tracks.reduce((n, t) => n + t.times.length, 0);

async function exportedClip(bytes: Buffer, name: string): Promise<AnimationClip> {
  const dir = mkdtempSync(join(tmpdir(), 'bonework-keytools-'));
  try {
    const file = join(dir, 'Fox.glb');
    writeFileSync(file, bytes);
    const clip = (await loadThree(file)).gltf.animations.find((a) => a.name === name);
    if (!clip) throw new Error(`no clip "${name}" in the export`);
    return clip;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The largest difference of `ours` from `original` over 20 times, as three.js's interpolants play them. */
function largestError(original: AnimationClip, ours: AnimationClip): { degrees: number; distance: number } {
  let degrees = 0;
  let distance = 0;
  for (const track of original.tracks) {
    const mine = ours.tracks.find((t) => t.name === track.name);
    if (!mine) throw new Error(`the export lost ${track.name}`);
    const a = interpolant(track);
    const b = interpolant(mine);
    for (let i = 0; i < 20; i++) {
      const t = (original.duration * (i + 0.37)) / 20;
      const x = Array.from(a.evaluate(t) as ArrayLike<number>);
      const y = Array.from(b.evaluate(t) as ArrayLike<number>);
      if (track.name.endsWith('.quaternion')) {
        const angle = new Quaternion(...x).normalize().angleTo(new Quaternion(...y).normalize());
        degrees = Math.max(degrees, (angle * 180) / Math.PI);
      } else distance = Math.max(distance, new Vector3(...x).distanceTo(new Vector3(...y)));
    }
  }
  return { degrees, distance };
}

test('Simplify the Fox’s clip from the Key menu: fewer keys, three.js plays the export within the tolerance, undo restores it', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const original = (await loadThree(join(ASSETS, 'Fox/glTF-Binary/Fox.glb'))).gltf.animations.find(
    (a) => a.name === 'Survey',
  )!;
  await openEditor(page, APP);
  await expect(page.getByRole('combobox', { name: 'Clip' }).locator('option:checked')).toHaveText('Survey');
  await page.getByRole('button', { name: 'Pause' }).click();

  await page.getByRole('button', { name: 'Key', exact: true }).click();
  await page.getByRole('menuitem', { name: 'Simplify…' }).click();
  await page.getByLabel('Rotation tolerance (°)').fill(String(ROTATION_TOLERANCE));
  await page.getByLabel('Location tolerance').fill(String(LOCATION_TOLERANCE));
  await page.getByRole('button', { name: 'Simplify', exact: true }).click();
  await expect(page.getByRole('menu', { name: 'Key tools' })).toHaveCount(0);

  const status = page.getByRole('status').filter({ hasText: 'Simplified' });
  await expect(status).toBeVisible();
  const [, remain, of] = /Simplified: ([\d,]+) keys? of ([\d,]+) remain/.exec(await status.innerText())!;
  const [kept, total] = [remain, of].map((n) => Number(n.replaceAll(',', '')));
  expect(total).toBe(keyCount(original));
  expect(kept).toBeLessThan(total);

  const simplified = await exportedClip((await exportAs(page, 'Export GLB')).bytes, 'Survey');
  expect(keyCount(simplified)).toBe(kept);
  const error = largestError(original, simplified);
  expect(error.degrees).toBeLessThanOrEqual(ROTATION_TOLERANCE + 1e-3);
  expect(error.distance).toBeLessThanOrEqual(LOCATION_TOLERANCE + 1e-4);
  expect(error.degrees).toBeGreaterThan(0); // keys did go, and the curve moved within the tolerance

  await page.getByRole('button', { name: 'Undo' }).click();
  const restored = await exportedClip((await exportAs(page, 'Export GLB')).bytes, 'Survey');
  expect(keyCount(restored)).toBe(total);
  const back = largestError(original, restored);
  expect(back.degrees).toBeLessThan(1e-3);
  expect(back.distance).toBeLessThan(1e-5);
});

test('graph editor: the selected bone’s Euler curves; dragging a key up changes it in one undo step', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openEditor(page, `http://localhost:${EDITOR_PORT}/`);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('treeitem', { name: 'b_Head_05' }).click();
  await page.getByRole('button', { name: 'Graph editor' }).click();
  await expect(page.getByRole('button', { name: 'Graph editor' })).toHaveAttribute('aria-pressed', 'true');
  const graph = page.getByRole('group', { name: 'Graph editor' });
  for (const axis of ['X', 'Y', 'Z'])
    await expect(graph.getByRole('group', { name: `b_Head_05 rotation ${axis}` })).toBeVisible();
  const key = graph.getByRole('button', { name: /^Key b_Head_05 rotation Z at / }).nth(3);
  const name = (await key.getAttribute('aria-label'))!;
  const before = Number(await key.getAttribute('cy'));
  const box = (await key.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2 - 20, { steps: 4 });
  await page.mouse.up();
  const moved = graph.getByRole('button', { name, exact: true });
  await expect(moved).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => Number(await moved.getAttribute('cy'))).toBeLessThan(before - 5);
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Undo Edit key/);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => Number(await moved.getAttribute('cy'))).toBeCloseTo(before, 0);
});
