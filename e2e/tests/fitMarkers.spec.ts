// Markers mode of the automatic fit, through the UI: after Fit humanoid the confidence per joint shows and the
// guessed joints ask for markers; in the front view the user clicks markers onto the mesh (left elbow, left
// wrist, left knee), drags one, and Fit with markers puts those joints exactly on the markers, in place of the
// first fit (one undo step). The markers' places are held to the sample's construction (its left arm runs
// along y = 1.42 at z = 0, its left leg along x = 0.1), the joints to the markers, read back from an export.
import { test, expect, type Page } from '@playwright/test';
import { join } from 'node:path';
import { vec3 } from 'gl-matrix';
import { importGltf } from '@bonework/gltf-io';
import { restWorldMatrices } from '@bonework/skeleton';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, openEditor } from './editorHelpers';
import { REPO } from './journeyHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const MESH = join(REPO, 'public/models/unrigged-humanoid.glb');

/** The page point where the viewport draws world point `p`. */
async function pagePoint(page: Page, p: [number, number, number]): Promise<[number, number]> {
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  const m = await page.evaluate(() => {
    type Session = {
      deps: { renderer: { camera: { viewProjection: Float32Array } }; surface: { width: number; height: number } };
    };
    const session = (window as unknown as { bonework: { viewport: { session: Session } } }).bonework.viewport.session;
    return {
      vp: Array.from(session.deps.renderer.camera.viewProjection),
      w: session.deps.surface.width,
      h: session.deps.surface.height,
    };
  });
  const c = vec3.transformMat4(vec3.create(), p, m.vp);
  return [box.x + ((c[0] + 1) / 2) * m.w, box.y + ((1 - c[1]) / 2) * m.h];
}

/** A marker's place as the Markers list shows it. */
async function markerAt(page: Page, label: string): Promise<number[]> {
  const row = page
    .getByRole('region', { name: 'Markers' })
    .getByRole('listitem')
    .filter({ hasText: `Place ${label}` });
  const text = await row.innerText();
  const numbers = /(-?\d+\.\d+), (-?\d+\.\d+), (-?\d+\.\d+)/.exec(text);
  expect(numbers, `${label} is placed`).not.toBeNull();
  return numbers!.slice(1).map(Number);
}

const dist = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

test('markers mode: confidence after a fit, markers clicked and dragged on the mesh, Fit with markers lands the joints on them', async ({
  page,
}) => {
  test.setTimeout(240_000);
  const undo = page.getByRole('button', { name: 'Undo' });
  await openEditor(page, APP);
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open…' }).click();
  await (await chooser).setFiles(MESH);
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();

  await page.getByRole('button', { name: 'Fit humanoid' }).click();
  await expect(undo).toHaveAttribute('title', /Fit humanoid/, { timeout: 60_000 });
  // The confidence per joint; the feet are placed by proportion on this capsule figure, so it asks for markers.
  const confidence = page.getByRole('list', { name: 'Confidence per joint' });
  await expect(confidence.getByRole('listitem').filter({ hasText: /^Hips: \d+ %$/ })).toBeVisible();
  await expect(confidence.getByRole('listitem').filter({ hasText: /^Foot\.L: \d+ % \(guessed\)$/ })).toBeVisible();
  await expect(page.getByRole('note').filter({ hasText: 'Place markers' })).toBeVisible();

  await page.getByRole('button', { name: 'Place markers…' }).click();
  const markers = page.getByRole('region', { name: 'Markers' });
  await expect(markers.getByRole('button', { name: 'Place Chin' })).toHaveAttribute('aria-pressed', 'true');

  // Click markers onto the mesh (the front view: the click fixes x and y, the marker sits mid-depth).
  const place = async (label: string, at: [number, number, number]) => {
    await markers.getByRole('button', { name: `Place ${label}` }).click();
    await expect(markers.getByRole('button', { name: `Place ${label}` })).toHaveAttribute('aria-pressed', 'true');
    const [x, y] = await pagePoint(page, at);
    await page.mouse.click(x, y);
    await expect(page.getByRole('button', { name: `${label} marker`, exact: true })).toBeVisible();
  };
  await place('Left elbow', [0.5, 1.42, 0]);
  await place('Left wrist', [0.7, 1.42, 0]);
  await place('Left knee', [0.1, 0.5, 0]);
  // Drag the wrist marker farther out along the arm.
  const [fx, fy] = await pagePoint(page, [0.7, 1.42, 0]);
  const [tx, ty] = await pagePoint(page, [0.78, 1.42, 0]);
  await page.mouse.move(fx, fy);
  await page.mouse.down();
  await page.mouse.move((fx + tx) / 2, (fy + ty) / 2, { steps: 3 });
  await page.mouse.move(tx, ty, { steps: 3 });
  await page.mouse.up();

  // Where the markers are: on the clicked points (a pixel is about 3 mm here), halfway through the limb.
  const elbow = await markerAt(page, 'Left elbow');
  const wrist = await markerAt(page, 'Left wrist');
  const knee = await markerAt(page, 'Left knee');
  expect(dist(elbow, [0.5, 1.42, 0])).toBeLessThan(0.01);
  expect(dist(wrist, [0.78, 1.42, 0])).toBeLessThan(0.01);
  expect(dist(knee, [0.1, 0.5, 0])).toBeLessThan(0.01);

  await markers.getByRole('button', { name: 'Fit with markers' }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Fit humanoid…' })).toHaveCount(0, { timeout: 60_000 });
  await expect(page.getByRole('group', { name: 'Fitting in progress' })).toHaveCount(0, { timeout: 60_000 });
  const history = await page.evaluate(() => {
    const store = (
      window as unknown as { bonework: { store: { getState(): { history: { past: { label: string }[] } } } } }
    ).bonework.store;
    return store.getState().history.past.map((h) => h.label);
  });
  expect(history).toEqual(['Fit humanoid']);
  // The marked joints now read high confidence.
  await expect(confidence.getByRole('listitem').filter({ hasText: /^LowerArm\.L: 100 %$/ })).toBeVisible();

  const { document } = await importGltf(new Uint8Array((await exportAs(page, 'Export GLB')).bytes));
  const world = restWorldMatrices(document.skeleton);
  const joint = (name: string) => {
    const b = document.skeleton.bones.findIndex((bone) => bone.name === name);
    expect(b, name).toBeGreaterThanOrEqual(0);
    return [world[16 * b + 12], world[16 * b + 13], world[16 * b + 14]];
  };
  // The markers list shows three decimals: the joints are on the markers to that.
  for (const [name, marker] of [
    ['LowerArm.L', elbow],
    ['Hand.L', wrist],
    ['LowerLeg.L', knee],
  ] as const)
    expect(dist(joint(name), marker), `${name} on its marker`).toBeLessThan(1e-3);
  // The unmarked right side follows as the mirror image (the sample's mirror plane is x = 0).
  expect(dist(joint('Hand.R'), [-wrist[0], wrist[1], wrist[2]])).toBeLessThan(0.01);
});
