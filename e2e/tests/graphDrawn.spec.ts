// Issue 18 §5's e2e, exactly: the Fox, a clip keyed on a bone, the graph editor, a key's handle dragged to make an
// ease-out; exported; three.js (GLTFLoader's own interpolant) samples the exported clip at 20 times and lands
// within 1e-4 of the curve the graph editor draws. The drawn curve is read from the SVG itself (its polyline's
// points, mapped to time and value by where the two keys are drawn). Then the normalized view: every curve drawn
// over exactly −1..1, the document untouched by the toggle, and a key dragged there moves by the curve's own scale.
import { test, expect, type Page } from '@playwright/test';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Interpolant, KeyframeTrack } from 'three';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, insertKey, openEditor, setField, validate } from './editorHelpers';
import { loadThree } from '../../packages/gltf-io/test/support/three-oracle';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const BONE = 'b_Head_05';
const CURVE = `${BONE} location X`;
const FPS = 24;

const interpolant = (track: KeyframeTrack) =>
  (track as unknown as { createInterpolant(): Interpolant }).createInterpolant();

/** The drawn curve of one channel: its polyline's points and its key dots, in SVG pixels, as drawn. */
async function drawn(page: Page, label: string) {
  const group = page
    .locator('.graph-plot svg g[role="group"]')
    .filter({ has: page.locator(`[aria-label^="Key ${label} at"]`) });
  const points = ((await group.locator('polyline').getAttribute('points')) ?? '')
    .trim()
    .split(/\s+/)
    .map((p) => p.split(',').map(Number) as [number, number]);
  const keys = await group
    .locator('circle.graph-key')
    .evaluateAll((cs) =>
      cs.map((c) => [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))] as [number, number]),
    );
  return { points, keys };
}

async function threeTrack(bytes: Uint8Array, name: string, clipName: string) {
  const dir = mkdtempSync(join(tmpdir(), 'bonework-graph-drawn-'));
  try {
    const file = join(dir, name);
    writeFileSync(file, bytes);
    const clip = (await loadThree(file)).gltf.animations.find((a) => a.name === clipName)!;
    const play = interpolant(clip.tracks.find((t) => t.name.endsWith('.position'))!);
    return (t: number) => (play.evaluate(t) as ArrayLike<number>)[0];
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

const revision = (page: Page) =>
  page.evaluate(
    () =>
      (window as unknown as { bonework: { store: { getState(): { revision: number } } } }).bonework.store.getState()
        .revision,
  );

test('graph editor: a handle dragged to an ease-out; three.js samples the export within 1e-4 of the drawn curve at 20 times; the normalized view', async ({
  page,
}) => {
  test.setTimeout(150_000);
  await openEditor(page, APP);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('button', { name: 'Add clip' }).click();
  const clipName = await page.getByRole('combobox', { name: 'Clip' }).locator('option:checked').innerText();
  await page.getByRole('treeitem', { name: BONE }).click();
  for (const [frame, x] of [
    [0, 2],
    [24, 6],
  ]) {
    await setField(page, 'Current frame', frame);
    await setField(page, 'Pose location X', x);
    await insertKey(page, 'Location');
  }

  await page.getByRole('button', { name: 'Graph editor' }).click();
  const key = (frame: number) => page.getByRole('button', { name: `Key ${CURVE} at ${(frame / FPS).toFixed(2)} s` });
  // Both keys eased (bezier, flat handles), then the first key's out handle dragged up to 2/3 of the rise:
  // the curve leaves fast and arrives flat, an ease-out, without overshoot (a Hermite with m0·Δt = 2Δv).
  await key(0).click();
  await key(24).click({ modifiers: ['Shift'] });
  await page.keyboard.press('t');
  await page.getByRole('menu', { name: 'Interpolation' }).getByRole('menuitem', { name: 'Ease in-out' }).click();
  await key(0).click();
  const handle = page.getByRole('button', { name: `Out handle of ${CURVE} at 0.00 s` });
  await expect(handle).toBeVisible();
  const before = await drawn(page, CURVE);
  const [[, y0], [, y1]] = before.keys;
  const from = (await handle.boundingBox())!;
  const start = { x: from.x + from.width / 2, y: from.y + from.height / 2 };
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(start.x, start.y + (y1 - y0) / 3, { steps: 3 });
  await page.mouse.move(start.x, start.y + ((y1 - y0) * 2) / 3, { steps: 2 });
  await page.mouse.up();
  await expect(page.getByRole('status').filter({ hasText: 'Drag out handle' })).toBeVisible();

  const glb = await exportAs(page, 'Export GLB');
  expect((await validate(glb.bytes)).errors).toBe(0);
  const x = await threeTrack(glb.bytes, glb.name, clipName);

  // The drawn curve in time and value: the key dots are at the key times and values (which three.js reads).
  const { points, keys } = await drawn(page, CURVE);
  const [[kx0, ky0], [kx1, ky1]] = keys;
  const [t0, t1] = [0, 1];
  const [v0, v1] = [x(t0), x(t1)];
  expect(Math.abs(v1 - v0)).toBeGreaterThan(0.5);
  const timeOf = (px: number) => t0 + ((px - kx0) * (t1 - t0)) / (kx1 - kx0);
  const valueOf = (py: number) => v0 + ((py - ky0) * (v1 - v0)) / (ky1 - ky0);
  const inside = points.filter(([px]) => px > kx0 + 1 && px < kx1 - 1);
  expect(inside.length).toBeGreaterThanOrEqual(20);
  const picked = Array.from({ length: 20 }, (_, i) => inside[Math.round((i * (inside.length - 1)) / 19)]);
  for (const [px, py] of picked) {
    const t = timeOf(px);
    expect(Math.abs(t * FPS - Math.round(t * FPS))).toBeLessThan(1e-6); // a frame the editor sampled
    expect(Math.abs(x(t) - valueOf(py))).toBeLessThan(1e-4);
  }
  // It is an ease-out: fast at the start, flat at the end (and it did change: not the eased-in-out curve).
  const h = 1e-3;
  const rise = (v1 - v0) / (t1 - t0);
  expect(Math.abs((x(h) - x(0)) / h)).toBeGreaterThan(1.5 * Math.abs(rise));
  expect(Math.abs((x(1) - x(1 - h)) / h)).toBeLessThan(0.05 * Math.abs(rise));

  // Normalize: each curve drawn over −1..1, i.e. exactly from the top to the bottom of the plot's inner band.
  const steps = await revision(page);
  const normalize = page.getByRole('button', { name: 'Normalize' });
  await normalize.click();
  await expect(normalize).toHaveAttribute('aria-pressed', 'true');
  const height = Number(await page.locator('.graph-plot svg').getAttribute('height'));
  const scaled = await drawn(page, CURVE);
  const ys = scaled.points.map(([, py]) => py);
  const PAD = 12; // the plot's inner band (GraphEditor's PAD)
  expect(Math.min(...ys)).toBeCloseTo(PAD, 6);
  expect(Math.max(...ys)).toBeCloseTo(height - PAD, 6);
  expect(await revision(page)).toBe(steps); // only the view changed

  // A key dragged 20 px up there moves by 20 px of −1..1 times the curve's half-range, in the curve's units.
  const last = (await key(24).boundingBox())!;
  const at = { x: last.x + last.width / 2, y: last.y + last.height / 2 };
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  await page.mouse.move(at.x, at.y - 10, { steps: 2 });
  await page.mouse.move(at.x, at.y - 20, { steps: 2 });
  await page.mouse.up();
  await expect(page.getByRole('status').filter({ hasText: 'Edit key' })).toBeVisible();
  const edited = await exportAs(page, 'Export GLB');
  const x2 = await threeTrack(edited.bytes, edited.name, clipName);
  const expected = v1 + ((20 * 2) / (height - 2 * PAD)) * (Math.abs(v1 - v0) / 2); // up is more, either way
  expect(Math.abs(x2(1) - expected)).toBeLessThan(2e-3 * Math.abs(v1 - v0));
  expect(x2(0)).toBeCloseTo(v0, 5);
});
