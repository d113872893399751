// Blender's R in the built app: a vertical mouse move around the bone's head rotates it by the angle swept;
// `R Z 45 Enter` turns it exactly 45° about Z; R and Enter without moving records no undo step; numpad 1 gives
// the front view, orthographic. Read through window.bonework.viewport (the pose drawn, the camera).
import { test, expect, type Page } from '@playwright/test';
import { mat3, mat4, quat } from 'gl-matrix';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { drawnAfter, openEditor, viewportImage } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const BONE = 'b_Neck_04';

const viewport = (page: Page) => page.getByRole('application', { name: 'Viewport' });
const undo = (page: Page) => page.getByRole('button', { name: 'Undo' });

interface Seen {
  /** The bone's head on the page (CSS pixels). */
  head: [number, number];
  /** The bone's world matrix as drawn. */
  world: number[];
  camera: { yaw: number; pitch: number; orthographic: boolean; view: number[] };
}

/** What the viewport drew last: BONE's head on the page and world matrix, and the camera. */
async function seen(page: Page): Promise<Seen> {
  const box = (await viewport(page).boundingBox())!;
  const s = await page.evaluate((bone) => {
    interface Session {
      runtime: { layout: { indexOf(n: string): number }; pose: { world: Float32Array } };
      toScreen(p: number[]): [number, number];
      deps: { renderer: { camera: { yaw: number; pitch: number; orthographic: boolean; view: Float32Array } } };
    }
    const session = (window as unknown as { bonework: { viewport: { session: Session } } }).bonework.viewport.session;
    const i = session.runtime.layout.indexOf(bone);
    const world = Array.from(session.runtime.pose.world.slice(16 * i, 16 * i + 16));
    const { yaw, pitch, orthographic, view } = session.deps.renderer.camera;
    return {
      head: session.toScreen(world.slice(12, 15)),
      world,
      camera: { yaw, pitch, orthographic, view: Array.from(view) },
    };
  }, BONE);
  return { ...s, head: [box.x + s.head[0], box.y + s.head[1]] };
}

/** The turn from world matrix a to b, as a unit quaternion (w ≥ 0). */
function turnBetween(a: number[], b: number[]): quat {
  const rotation = (m: number[]) => {
    const q = mat4.getRotation(quat.create(), m);
    return quat.normalize(q, q);
  };
  const d = quat.multiply(quat.create(), rotation(b), quat.invert(quat.create(), rotation(a)));
  return d[3] < 0 ? quat.scale(d, d, -1) : d;
}

/** Fox at rest (the same pose in every run), Pose mode, BONE selected and framed in the front view, focused. */
async function ready(page: Page): Promise<void> {
  await openEditor(page, APP);
  await page.getByLabel('Clip', { exact: true }).selectOption({ label: '(rest pose)' });
  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.getByRole('treeitem', { name: BONE }).click();
  await expect(page.getByRole('treeitem', { name: BONE })).toHaveAttribute('aria-selected', 'true');
  await viewport(page).focus();
  await page.keyboard.press('Numpad1');
  // The camera frames the bone in the next frame: read before it, the bone's head on screen is where it was, and a
  // sweep "around the head" goes around another point (the 13.8°-for-45° failure).
  await drawnAfter(page, () => page.keyboard.press('NumpadDecimal'));
  await expect(page.getByRole('button', { name: 'Orthographic' })).toHaveAttribute('aria-pressed', 'true');
}

test('numpad 1 looks from the front, orthographic; Ctrl+numpad 1 from the back; numpad 5 toggles', async ({ page }) => {
  await ready(page);
  await expect.poll(async () => (await seen(page)).camera.orthographic).toBe(true); // from the next frame on
  const front = await seen(page);
  expect(front.camera).toMatchObject({ yaw: 0, pitch: 0, orthographic: true });
  // The view matrix looks down −Z with +Y up: its rotation is the identity.
  const rotation = mat3.fromMat4(mat3.create(), front.camera.view);
  expect(Array.from(rotation).map((v) => Math.round(v * 1e6) / 1e6 + 0)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  await page.keyboard.press('Control+Numpad1');
  await expect.poll(async () => (await seen(page)).camera.yaw).toBeCloseTo(Math.PI, 6);
  await page.keyboard.press('Numpad5');
  await expect(page.getByRole('button', { name: 'Orthographic' })).toHaveAttribute('aria-pressed', 'false');
  await expect.poll(async () => (await seen(page)).camera.orthographic).toBe(false);
  await page.getByRole('button', { name: 'Top view' }).click();
  await expect.poll(async () => (await seen(page)).camera.pitch).toBeCloseTo(Math.PI / 2, 6);
  await expect(page.getByRole('button', { name: 'Orthographic' })).toHaveAttribute('aria-pressed', 'true');
});

test('R: a vertical move around the head rotates the bone by the angle swept, about the view axis', async ({
  page,
}) => {
  await ready(page);
  const before = await seen(page);
  const [hx, hy] = before.head;
  await page.mouse.move(hx + 80, hy);
  await page.keyboard.press('r');
  // Straight up, 80 px: the mouse sweeps 45° counter-clockwise around the head.
  await page.mouse.move(hx + 80, hy - 80, { steps: 8 });
  // Chromium hands the page its pointer moves once per frame, so a frame drawn now may show only the first of
  // them: wait for the frame that shows the turn (one that never comes is the failure).
  const turnSeen = async () => {
    const turn = turnBetween(before.world, (await seen(page)).world);
    const axis = [0, 0, 0] as unknown as Float32Array;
    return { degrees: (quat.getAxisAngle(axis, turn) * 180) / Math.PI, axis: Array.from(axis) };
  };
  await expect.poll(async () => (await turnSeen()).degrees).toBeCloseTo(45, 0);
  await page.keyboard.press('Enter');
  await expect(undo(page)).toHaveAttribute('title', `Undo Rotate "${BONE}" (Ctrl+Z)`);
  const { degrees, axis } = await turnSeen();
  expect(degrees).toBeCloseTo(45, 0);
  expect(axis[2]).toBeCloseTo(1, 2); // towards the viewer in the front view: counter-clockwise on screen
});

test('R Z 45 Enter turns the bone 45° about Z; R Enter without moving adds no undo step', async ({ page }) => {
  await ready(page);
  const undoTitle = await undo(page).getAttribute('title');
  const before = await seen(page);
  const [hx, hy] = before.head;
  await page.mouse.move(hx + 60, hy + 20);
  await page.keyboard.press('r');
  await page.keyboard.press('Enter');
  await expect(page.getByRole('status').filter({ hasText: 'nothing changed' })).toBeVisible();
  await expect(undo(page)).toHaveAttribute('title', undoTitle!);

  // Orbit off the front view first: the typed axis, not the view, decides the turn.
  await page.mouse.move(hx + 60, hy + 20);
  await page.mouse.down({ button: 'middle' });
  await page.mouse.move(hx + 130, hy - 20, { steps: 4 });
  await page.mouse.up({ button: 'middle' });
  const turned = await seen(page);
  expect(turned.camera.yaw).not.toBeCloseTo(0, 2);
  await page.keyboard.press('r');
  for (const k of ['z', '4', '5']) await page.keyboard.press(k);
  await expect(page.getByRole('status').filter({ hasText: 'Rot: [45|]° about global Z' })).toBeVisible();
  await page.keyboard.press('Enter');
  await expect(undo(page)).toHaveAttribute('title', `Undo Rotate "${BONE}" (Ctrl+Z)`);
  // The status line changes at once, the picture at the next frame: a frame drawn after "4" but before "5" shows 4°.
  const half = Math.PI / 8;
  const turnSeen = async () => turnBetween(before.world, (await seen(page)).world);
  await expect.poll(async () => (await turnSeen())[2]).toBeCloseTo(Math.sin(half), 4);
  const turn = await turnSeen();
  [0, 0, Math.sin(half), Math.cos(half)].forEach((v, k) => expect(turn[k]).toBeCloseTo(v, 4));
});

test('bones have a dark rim over a light mesh, and the bone-size slider makes them wider', async ({ page }) => {
  await openEditor(page, APP);
  // The rest pose, not wherever the clip was when paused: the same bones on screen in every run.
  await page.getByLabel('Clip', { exact: true }).selectOption({ label: '(rest pose)' });
  await viewport(page).focus();
  await page.keyboard.press('Numpad1');
  const bones = page.getByRole('checkbox', { name: 'Bones' });
  /** The viewport once a frame is drawn after `change`. */
  const imageAfter = async (change: () => Promise<void>) => {
    await drawnAfter(page, change);
    return (await viewportImage(page, { scale: 1 })).data;
  };
  const lightness = (d: Buffer, i: number) => Math.max(d[4 * i], d[4 * i + 1], d[4 * i + 2]);
  await bones.uncheck();
  const without = await imageAfter(() => page.getByRole('button', { name: 'Frame all' }).click());
  const background = lightness(without, 0);
  const withBones = await imageAfter(() => bones.check());
  // Over the light parts of the mesh, pixels the bones made less than half as light: their dark rim (x-ray draws
  // it at 70 %: over white it is ~83 of 255). A grey bone there is at least 80 % as light as the mesh.
  let rim = 0,
    changed = 0;
  for (let i = 0; i < without.length / 4; i++) {
    const light = lightness(without, i) > Math.max(120, background + 25);
    if (light && lightness(withBones, i) < 0.45 * lightness(without, i)) rim++;
    if (Math.abs(lightness(withBones, i) - lightness(without, i)) > 20) changed++;
  }
  expect(rim).toBeGreaterThan(40);
  await page.getByLabel('Bone size').fill('2.5');
  // The frame that shows the new size (a frame already asked for may come first): one that never comes fails.
  const changedBig = async () => {
    const big = (await viewportImage(page, { scale: 1 })).data;
    let n = 0;
    for (let i = 0; i < without.length / 4; i++) if (Math.abs(lightness(big, i) - lightness(without, i)) > 20) n++;
    return n;
  };
  await expect.poll(changedBig).toBeGreaterThan(1.5 * changed);
});
