// IK in the built app: the humanoid template's left hand dragged by its IK handle to a point, keyed, 12 frames
// on dragged elsewhere and keyed, exported; three.js loads the GLB and puts the hand bone within 1 % of the
// figure's height of each target at its time, with the elbow bent toward the pole (behind the arm).
// Points on screen come from the viewport's own projection (window.bonework.viewport), so the test holds in
// any view; targets are the points under the cursor on the plane through the handle facing the camera.
import { test, expect, type Page } from '@playwright/test';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { mat4, vec3 } from 'gl-matrix';
import { AnimationMixer, LoopOnce, Vector3, type Object3D } from 'three';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { drawnAfter, exportAs, insertKey, openEditor, setField, validate, viewportImage } from './editorHelpers';
import { REPO } from './journeyHelpers';
import { loadThree, type ThreeModel } from '../../packages/gltf-io/test/support/three-oracle';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const MESH = join(REPO, 'public/models/unrigged-humanoid.glb');

interface View {
  viewProjection: number[];
  view: number[];
  width: number;
  height: number;
  left: number;
  top: number;
  /** World joints of the bones asked for, as the viewport poses them now. */
  joints: Record<string, number[]>;
  /** Page points of those joints. */
  screen: Record<string, number[]>;
}

/** The viewport's camera and where `bones` are, read from the mounted viewport session. */
async function viewOf(page: Page, bones: string[]): Promise<View> {
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  const view = await page.evaluate((names) => {
    type Session = {
      runtime: { layout: { indexOf(n: string): number }; pose: { worldViews: Float32Array[] } };
      deps: {
        renderer: { camera: { viewProjection: Float32Array; view: Float32Array } };
        surface: { width: number; height: number };
      };
      toScreen(p: ArrayLike<number>): [number, number];
    };
    const session = (window as unknown as { bonework: { viewport: { session: Session } } }).bonework.viewport.session;
    const joints: Record<string, number[]> = {};
    const screen: Record<string, number[]> = {};
    for (const name of names) {
      const w = session.runtime.pose.worldViews[session.runtime.layout.indexOf(name)];
      joints[name] = [w[12], w[13], w[14]];
      screen[name] = session.toScreen(joints[name]);
    }
    const { camera } = session.deps.renderer;
    return {
      viewProjection: Array.from(camera.viewProjection),
      view: Array.from(camera.view),
      width: session.deps.surface.width,
      height: session.deps.surface.height,
      joints,
      screen,
    };
  }, bones);
  for (const name of bones) view.screen[name] = [box.x + view.screen[name][0], box.y + view.screen[name][1]];
  return { ...view, left: box.x, top: box.y };
}

/** Page point of a world point. */
function project(v: View, p: number[]): number[] {
  const c = vec3.transformMat4(vec3.create(), p, v.viewProjection);
  return [v.left + ((c[0] + 1) / 2) * v.width, v.top + ((1 - c[1]) / 2) * v.height];
}

/** The world point under a page point on the plane through `through` facing the camera (what the drag aims at). */
function unproject(v: View, page: number[], through: number[]): number[] {
  const inv = mat4.invert(mat4.create(), v.viewProjection)!;
  const ndc = [(2 * (page[0] - v.left)) / v.width - 1, 1 - (2 * (page[1] - v.top)) / v.height];
  const near = vec3.transformMat4(vec3.create(), [ndc[0], ndc[1], -1], inv);
  const far = vec3.transformMat4(vec3.create(), [ndc[0], ndc[1], 1], inv);
  const dir = vec3.sub(vec3.create(), far, near);
  const n = vec3.fromValues(v.view[2], v.view[6], v.view[10]);
  const t = vec3.dot(vec3.sub(vec3.create(), through, near), n) / vec3.dot(dir, n);
  return Array.from(vec3.scaleAndAdd(vec3.create(), near, dir, t));
}

const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** Drags the left hand's IK handle to the page point of world point `goal`; returns the target it aimed at. */
async function dragHand(page: Page, goal: (v: View) => number[]): Promise<number[]> {
  const v = await viewOf(page, ['Hand.L', 'UpperArm.L']);
  const [hx, hy] = v.screen['Hand.L'];
  const to = project(v, goal(v));
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  await page.mouse.move((hx + to[0]) / 2, (hy + to[1]) / 2, { steps: 5 });
  await page.mouse.move(to[0], to[1], { steps: 5 });
  await page.mouse.up();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', 'Undo IK "Hand.L" (Ctrl+Z)');
  return unproject(v, to, v.joints['Hand.L']);
}

function objectOfNode(model: ThreeModel, node: number): Object3D {
  let found: Object3D | null = null;
  model.gltf.scene.traverse((o) => {
    if (model.nodeIndex(o) === node) found = o;
  });
  if (!found) throw new Error(`no object for node ${node}`);
  return found;
}

test('drag the left hand by IK, key, 12 frames on drag again, key, export: three.js puts the hand on both targets', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openEditor(page, APP);
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open…' }).click();
  await (await chooser).setFiles(MESH);
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
  await page.getByLabel('Add template…').selectOption({ label: 'Humanoid' });
  await expect(page.getByRole('treeitem', { name: 'Hand.L', exact: true })).toBeVisible();
  await page.getByRole('tab', { name: 'Pose' }).click();
  const panel = page.getByRole('region', { name: 'IK chains' });
  await expect(panel).toContainText('Hand.L (2 bones)');
  // The panel removes a chain and makes one from the selection (the active bone is its tip).
  await panel.getByRole('button', { name: 'Remove IK chain Hand.R' }).click();
  await expect(panel).not.toContainText('Hand.R');
  await page.getByRole('treeitem', { name: 'Hand.R', exact: true }).click();
  await panel.getByRole('button', { name: 'Add IK chain' }).click();
  await expect(panel).toContainText('Hand.R (2 bones)');
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute(
    'title',
    'Undo Add IK chain "Hand.R" (Ctrl+Z)',
  );

  // Pose in the front view (numpad 1: orthographic), as an animator would.
  // The handle's pixel is read from the front view's frame.
  await drawnAfter(page, () => page.keyboard.press('Numpad1'));
  await expect(page.getByRole('button', { name: 'Orthographic' })).toHaveAttribute('aria-pressed', 'true');
  const rest = await viewOf(page, ['Hand.L', 'UpperArm.L', 'Head', 'Toe.L']);
  // The hand's handle is drawn: green over everything at its joint.
  const image = await viewportImage(page, { scale: 1 });
  const [px, py] = [Math.round(rest.screen['Hand.L'][0] - rest.left), Math.round(rest.screen['Hand.L'][1] - rest.top)];
  const o = 4 * (py * image.width + px);
  const [r, g, b] = [image.data[o], image.data[o + 1], image.data[o + 2]];
  expect(g - Math.max(r, b), `handle pixel ${r},${g},${b}`).toBeGreaterThan(40);
  const height = rest.joints['Head'][1] - rest.joints['Toe.L'][1];
  const shoulder = rest.joints['UpperArm.L'];
  const reach = dist(shoulder, rest.joints['Hand.L']);

  // Frame 0: the hand out and down; frame 12: the hand raised, nearer the shoulder.
  const first = await dragHand(page, () => [shoulder[0] + 0.12 * height, shoulder[1] - 0.12 * height, shoulder[2]]);
  await insertKey(page, 'Rotation');
  await setField(page, 'Current frame', 12);
  const second = await dragHand(page, () => [shoulder[0] + 0.1 * height, shoulder[1] + 0.1 * height, shoulder[2]]);
  await insertKey(page, 'Rotation');
  for (const target of [first, second]) expect(dist(target, shoulder)).toBeLessThan(0.9 * reach); // reachable: bent

  const dir = mkdtempSync(join(tmpdir(), 'bonework-ik-'));
  try {
    const glb = await exportAs(page, 'Export GLB');
    const report = await validate(glb.bytes);
    expect(report.messages).toEqual([]);
    const file = join(dir, 'ik.glb');
    writeFileSync(file, glb.bytes);
    const model = await loadThree(file);
    const json = model.gltf.parser.json as { nodes: { name?: string }[]; extras?: any };
    const node = (name: string) => json.nodes.findIndex((n) => n.name === name);
    const hand = objectOfNode(model, node('Hand.L'));
    const elbow = objectOfNode(model, node('LowerArm.L'));
    const upper = objectOfNode(model, node('UpperArm.L'));
    const shoulderBone = objectOfNode(model, node('Shoulder.L'));
    const chain = json.extras.bonework.ikChains.find((c: { tip: string }) => c.tip === 'Hand.L');
    expect(chain.pole).toHaveLength(3);
    const clip = model.gltf.animations[0];
    for (const [time, target] of [
      [0, first],
      [0.5, second],
    ] as const) {
      model.resetToRest();
      const mixer = new AnimationMixer(model.gltf.scene);
      // Played once and held at its end, as threePose does: 0.5 s is the clip's last key, not its loop back to 0.
      const action = mixer.clipAction(clip);
      action.setLoop(LoopOnce, 1);
      action.clampWhenFinished = true;
      action.play();
      mixer.setTime(time);
      model.gltf.scene.updateMatrixWorld(true);
      const at = (o: Object3D) => o.getWorldPosition(new Vector3()).toArray();
      const h = at(hand);
      expect(dist(h, target) / height, `hand at ${time} s: ${h.join()} vs ${target.join()}`).toBeLessThan(0.01);
      // The elbow is on the pole's side of the shoulder→hand line.
      const pole = new Vector3(...(chain.pole as [number, number, number])).applyMatrix4(shoulderBone.matrixWorld);
      const s = new Vector3(...at(upper)),
        e = new Vector3(...at(elbow)),
        line = new Vector3(...h).sub(s).normalize();
      const side = (p: Vector3) => {
        const d = p.clone().sub(s);
        return d.sub(line.clone().multiplyScalar(d.dot(line)));
      };
      expect(side(e).length() / height).toBeGreaterThan(0.005); // bent
      expect(side(e).normalize().dot(side(pole).normalize()), `elbow toward the pole at ${time} s`).toBeGreaterThan(
        0.9,
      );
      mixer.stopAllAction();
      mixer.uncacheRoot(model.gltf.scene);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
