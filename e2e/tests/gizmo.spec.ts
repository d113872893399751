// The transform gizmo in the built app, on the Fox in Pose mode at its rest pose: the gizmo's handles are found
// by their colours in the viewport (drawn minus not drawn), then dragged with the mouse. The bone's world
// transform is computed here from the document (rest and hand-set pose) with gl-matrix, independently of the app.
import { test, expect, type Page } from '@playwright/test';
import { mat4, quat, vec3 } from 'gl-matrix';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { drawnAfter, openEditor, viewportImage } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const BONE = 'b_Neck_04';
const X_RED = [237, 69, 84];
const Z_BLUE = [61, 135, 245];
const WHITE = [235, 235, 235];

const viewport = (page: Page) => page.getByRole('application', { name: 'Viewport' });
const undo = (page: Page) => page.getByRole('button', { name: 'Undo' });

interface Doc {
  bones: { name: string; parent: number; rest: { translation: number[]; rotation: number[]; scale: number[] } }[];
  pose: Record<string, { translation: number[]; rotation: number[]; scale: number[] }>;
  past: number;
}

async function doc(page: Page): Promise<Doc> {
  return page.evaluate(() => {
    const s = (window as unknown as { bonework: { store: { getState(): any } } }).bonework.store.getState();
    const plain = (t: any) => ({
      translation: Array.from(t.translation as number[]),
      rotation: Array.from(t.rotation as number[]),
      scale: Array.from(t.scale as number[]),
    });
    return {
      bones: s.edit.rig.skeleton.bones.map((b: any) => ({ name: b.name, parent: b.parent, rest: plain(b.rest) })),
      pose: Object.fromEntries(Object.entries(s.edit.pose).map(([k, t]) => [k, plain(t)])),
      past: s.history.past.length,
    };
  });
}

async function draftLabel(page: Page): Promise<string | null> {
  return page.evaluate(
    () =>
      (
        window as unknown as { bonework: { store: { getState(): { draft: { label: string } | null } } } }
      ).bonework.store.getState().draft?.label ?? null,
  );
}

/** The bone's world matrix: the rest pose with the hand-set pose over it (no clip is shown). */
function world(d: Doc, name: string): mat4 {
  const i = d.bones.findIndex((b) => b.name === name);
  const b = d.bones[i];
  const t = d.pose[name] ?? b.rest;
  const local = mat4.fromRotationTranslationScale(mat4.create(), t.rotation, t.translation, t.scale);
  return b.parent >= 0 ? mat4.multiply(mat4.create(), world(d, d.bones[b.parent].name), local) : local;
}

/** Fox, paused at its rest pose, Pose mode, BONE selected, the gizmo set; the mouse off the viewport. */
async function ready(page: Page, gizmo: 'move' | 'rotate'): Promise<void> {
  await openEditor(page, APP);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByLabel('Clip', { exact: true }).selectOption({ label: '(rest pose)' });
  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.getByRole('treeitem', { name: BONE }).click();
  await expect(page.getByRole('treeitem', { name: BONE })).toHaveAttribute('aria-selected', 'true');
  await showGizmo(page, gizmo);
}

/** Sets the gizmo choice and waits until a frame with it is drawn. */
async function showGizmo(page: Page, choice: string): Promise<void> {
  await drawnAfter(page, () => page.getByLabel('Gizmo', { exact: true }).selectOption(choice));
}

/** The viewport pixels of `colour` that the gizmo drew (they differ with the gizmo off), in page coordinates. */
async function gizmoPixels(page: Page, colours: number[][]): Promise<{ x: number; y: number }[][]> {
  const was = await page.getByLabel('Gizmo', { exact: true }).inputValue();
  const on = await viewportImage(page, { scale: 1 });
  await showGizmo(page, 'off');
  const off = await viewportImage(page, { scale: 1 });
  await showGizmo(page, was);
  const box = (await viewport(page).boundingBox())!;
  return colours.map((c) => {
    const out: { x: number; y: number }[] = [];
    for (let i = 0; i < on.data.length; i += 4) {
      const same = [0, 1, 2].every((k) => on.data[i + k] === off.data[i + k]);
      const near = [0, 1, 2].every((k) => Math.abs(on.data[i + k] - c[k]) <= 6);
      const p = i / 4;
      if (!same && near) out.push({ x: box.x + (p % on.width) + 0.5, y: box.y + Math.floor(p / on.width) + 0.5 });
    }
    return out;
  });
}

const centroid = (ps: { x: number; y: number }[]) => ({
  x: ps.reduce((s, p) => s + p.x, 0) / ps.length,
  y: ps.reduce((s, p) => s + p.y, 0) / ps.length,
});

/** The rotation taking world matrix `a` to `b`: unit axis and angle in degrees. */
function turn(a: mat4, b: mat4): { axis: vec3; degrees: number } {
  const q = quat.multiply(
    quat.create(),
    mat4.getRotation(quat.create(), b),
    quat.invert(quat.create(), mat4.getRotation(quat.create(), a)),
  );
  const axis = vec3.create();
  let angle = quat.getAxisAngle(axis, q);
  if (angle > Math.PI) {
    angle = 2 * Math.PI - angle;
    vec3.negate(axis, axis);
  }
  return { axis, degrees: (angle * 180) / Math.PI };
}

test('dragging the move gizmo’s X arrow moves the pose bone along world X only, as one undo step', async ({ page }) => {
  await ready(page, 'move');
  const [red, white] = await gizmoPixels(page, [X_RED, WHITE]);
  expect(red.length).toBeGreaterThan(40);
  const onArrow = centroid(red); // the shaft and the cone are symmetric about the axis
  const centre = centroid(white);
  const dir = { x: onArrow.x - centre.x, y: onArrow.y - centre.y };
  const length = Math.hypot(dir.x, dir.y);
  const before = await doc(page);

  await page.mouse.move(onArrow.x, onArrow.y, { steps: 3 });
  await page.mouse.down();
  await page.mouse.move(onArrow.x + (60 * dir.x) / length, onArrow.y + (60 * dir.y) / length + 15, { steps: 6 });
  await page.mouse.up();

  await expect(undo(page)).toHaveAttribute('title', `Undo Move "${BONE}" (Ctrl+Z)`);
  const after = await doc(page);
  expect(after.past).toBe(before.past + 1);
  const a = world(before, BONE),
    b = world(after, BONE);
  const moved = [b[12] - a[12], b[13] - a[13], b[14] - a[14]];
  expect(moved[0]).toBeGreaterThan(0); // the arrow points to +X: dragged outwards
  expect(Math.abs(moved[1])).toBeLessThan(1e-3 * moved[0]);
  expect(Math.abs(moved[2])).toBeLessThan(1e-3 * moved[0]);
  // Only the translation changed.
  const rest = before.bones.find((x) => x.name === BONE)!.rest;
  after.pose[BONE].rotation.forEach((v, k) => expect(v).toBeCloseTo(rest.rotation[k], 6));
  after.pose[BONE].scale.forEach((v, k) => expect(v).toBeCloseTo(rest.scale[k], 6));

  await undo(page).click();
  expect((await doc(page)).pose[BONE]).toBeUndefined();
});

test('a drag on the Z ring rotates about Z by the angle swept; Esc during a drag cancels it exactly', async ({
  page,
}) => {
  await ready(page, 'rotate');
  const [blue, white] = await gizmoPixels(page, [Z_BLUE, WHITE]);
  expect(blue.length).toBeGreaterThan(40);
  const centre = centroid(white); // the view ring, a circle about the pivot
  const radius = (p: { x: number; y: number }) => Math.hypot(p.x - centre.x, p.y - centre.y);
  const start = blue.reduce((best, p) => (radius(p) > radius(best) ? p : best));
  const r = radius(start);
  const a0 = Math.atan2(start.y - centre.y, start.x - centre.x);
  // 40° counter-clockwise on screen (canvas y points down), along the ring.
  const at = (degrees: number) => ({
    x: centre.x + r * Math.cos(a0 - (degrees * Math.PI) / 180),
    y: centre.y + r * Math.sin(a0 - (degrees * Math.PI) / 180),
  });
  const before = await doc(page);

  await page.mouse.move(start.x, start.y, { steps: 3 });
  await page.mouse.down();
  for (let d = 5; d <= 40; d += 5) await page.mouse.move(at(d).x, at(d).y);
  await page.mouse.up();

  await expect(undo(page)).toHaveAttribute('title', `Undo Rotate "${BONE}" (Ctrl+Z)`);
  const after = await doc(page);
  expect(after.past).toBe(before.past + 1);
  const { axis, degrees } = turn(world(before, BONE), world(after, BONE));
  expect(Math.abs(axis[2])).toBeGreaterThan(0.9999);
  expect(degrees).toBeGreaterThan(38.5);
  expect(degrees).toBeLessThan(41.5);
  // Counter-clockwise as seen, about a Z that points at the viewer: a positive turn about +Z.
  expect(axis[2]).toBeGreaterThan(0);
  const a = world(before, BONE),
    b = world(after, BONE);
  expect(Math.hypot(b[12] - a[12], b[13] - a[13], b[14] - a[14])).toBeLessThan(1e-4);

  // Esc while dragging: back exactly as it was, no undo step; the release afterwards does nothing.
  const title = await undo(page).getAttribute('title');
  // Pressed on the ring where it is drawn now (a pixel of it, not a point of the circle fitted to the pixels:
  // a pixel or two off that circle can be off the ring's hit band), hovered first as a user's pointer is.
  await page.mouse.move(start.x, start.y, { steps: 3 });
  await page.mouse.down();
  for (let d = 35; d >= 0; d -= 5) await page.mouse.move(at(d).x, at(d).y);
  await expect.poll(() => draftLabel(page)).toBe(`Rotate "${BONE}"`);
  await page.keyboard.press('Escape');
  await page.mouse.up();
  await expect(page.getByRole('status').filter({ hasText: 'Rotate cancelled' })).toBeVisible();
  expect(await draftLabel(page)).toBeNull();
  const cancelled = await doc(page);
  expect(cancelled.pose).toEqual(after.pose);
  expect(cancelled.past).toBe(after.past);
  await expect(undo(page)).toHaveAttribute('title', title!);
});
