// Touch and pen in the built app, through Chromium's own touch and pen input (CDP): one finger orbits, two
// fingers pinch-zoom, a pen dab at pressure 0.3 paints 0.3 as much weight as one at full pressure, and a
// two-finger tap undoes the stroke. Camera and weights are read from window.bonework.
import { test, expect, type CDPSession, type Page } from '@playwright/test';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const BONE = 'b_Spine02_03';

test.use({ hasTouch: true });

const viewport = (page: Page) => page.getByRole('application', { name: 'Viewport' });

async function camera(page: Page): Promise<{ yaw: number; distance: number }> {
  return page.evaluate(() => {
    const c = (
      window as unknown as {
        bonework: { viewport: { session: { deps: { renderer: { camera: { yaw: number; distance: number } } } } } };
      }
    ).bonework.viewport.session.deps.renderer.camera;
    return { yaw: c.yaw, distance: c.distance };
  });
}

/** The weight of BONE summed over every vertex of the Fox, and the undo steps so far. */
async function boneWeight(page: Page): Promise<{ total: number; past: number }> {
  return page.evaluate((bone) => {
    interface Skin {
      influences: number;
      joints: ArrayLike<number>;
      weights: ArrayLike<number>;
    }
    interface State {
      edit: { rig: { skins: { joints: string[] }[]; meshes: { primitives: { skin: Skin | null }[] }[] } };
      history: { past: unknown[] };
    }
    const s = (window as unknown as { bonework: { store: { getState(): State } } }).bonework.store.getState();
    const joint = s.edit.rig.skins[0].joints.indexOf(bone);
    let total = 0;
    for (const mesh of s.edit.rig.meshes)
      for (const p of mesh.primitives) {
        if (!p.skin) continue;
        for (let k = 0; k < p.skin.weights.length; k++) if (p.skin.joints[k] === joint) total += p.skin.weights[k];
      }
    return { total, past: s.history.past.length };
  }, BONE);
}

type TouchStep = ['touchStart' | 'touchMove' | 'touchEnd', number[][]];

/**
 * Touch events, sent at once (CDP keeps their order): one awaited after another, a loaded machine can leave
 * more than a long press between them.
 */
async function touches(cdp: CDPSession, steps: TouchStep[]): Promise<void> {
  await Promise.all(
    steps.map(([type, points]) =>
      cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) }),
    ),
  );
}

async function penDab(cdp: CDPSession, x: number, y: number, force: number): Promise<void> {
  const common = { x, y, button: 'left' as const, clickCount: 1, pointerType: 'pen' as const };
  await cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x, y, pointerType: 'pen', force: 0 });
  await cdp.send('Input.dispatchMouseEvent', { ...common, type: 'mousePressed', buttons: 1, force });
  await cdp.send('Input.dispatchMouseEvent', { ...common, type: 'mouseReleased', buttons: 0, force: 0 });
}

test('one finger orbits and two fingers pinch-zoom the view', async ({ page }) => {
  await openEditor(page, APP);
  const cdp = await page.context().newCDPSession(page);
  const box = (await viewport(page).boundingBox())!;
  const cx = box.x + box.width / 2,
    cy = box.y + box.height / 2;
  const start = await camera(page);
  await touches(cdp, [
    ['touchStart', [[cx, cy]]],
    ...[1, 2, 3, 4, 5, 6].map((k): TouchStep => ['touchMove', [[cx + 15 * k, cy]]]),
    ['touchEnd', []],
  ]);
  await expect.poll(async () => (await camera(page)).yaw).not.toBeCloseTo(start.yaw, 3);
  const orbited = await camera(page);
  expect(orbited.distance).toBeCloseTo(start.distance, 6);

  await touches(cdp, [
    [
      'touchStart',
      [
        [cx - 30, cy],
        [cx + 30, cy],
      ],
    ],
    ...[1, 2, 3, 4, 5, 6].map((k): TouchStep => [
      'touchMove',
      [
        [cx - 30 - 15 * k, cy],
        [cx + 30 + 15 * k, cy],
      ],
    ]),
    ['touchEnd', []],
  ]);
  // The fingers spread from 30 to 120 px each side: four times closer.
  await expect.poll(async () => (await camera(page)).distance).toBeLessThan(orbited.distance * 0.3);
  const pinched = await camera(page);
  expect(pinched.distance).toBeGreaterThan(orbited.distance * 0.2);
  expect(pinched.yaw).toBeCloseTo(orbited.yaw, 6);
});

test('a pen dab at pressure 0.3 paints 0.3 as much as one at full pressure; a two-finger tap undoes it', async ({
  page,
}) => {
  await openEditor(page, APP);
  await page.getByLabel('Clip', { exact: true }).selectOption({ label: '(rest pose)' });
  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  await page.getByRole('treeitem', { name: BONE }).click();
  await expect(page.getByRole('region', { name: 'Weight paint' })).toContainText(BONE);
  await page.getByRole('radio', { name: 'Add' }).click();
  await expect(
    page.getByRole('radiogroup', { name: 'Pen pressure' }).getByRole('radio', { name: 'Strength' }),
  ).toBeChecked();
  for (const [label, value] of [
    ['Brush radius', '50'],
    ['Brush strength', '0.2'],
    ['Brush weight', '1'],
  ]) {
    await page.getByLabel(label).fill(value);
    await page.getByLabel(label).press('Enter');
  }
  const cdp = await page.context().newCDPSession(page);
  const box = (await viewport(page).boundingBox())!;
  const [x, y] = [box.x + box.width * 0.45, box.y + box.height * 0.45];
  const rest = await boneWeight(page);

  await penDab(cdp, x, y, 1);
  await expect.poll(async () => (await boneWeight(page)).past).toBe(rest.past + 1);
  const full = (await boneWeight(page)).total - rest.total;
  expect(full).toBeGreaterThan(0.5);

  // Two fingers tapped: the dab is undone.
  await touches(cdp, [
    [
      'touchStart',
      [
        [x - 40, y],
        [x + 40, y],
      ],
    ],
    ['touchEnd', []],
  ]);
  await expect.poll(async () => (await boneWeight(page)).past).toBe(rest.past);
  expect((await boneWeight(page)).total).toBeCloseTo(rest.total, 6);

  await penDab(cdp, x, y, 0.3);
  await expect.poll(async () => (await boneWeight(page)).past).toBe(rest.past + 1);
  const light = (await boneWeight(page)).total - rest.total;
  expect(light / full).toBeGreaterThan(0.27);
  expect(light / full).toBeLessThan(0.33);
});
