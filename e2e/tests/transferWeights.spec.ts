// Weight transfer through the UI (issue 19 §2): open a bound character (CesiumMan), add an unbound second mesh
// from another file (a shell 2 % larger than the body: a jacket's stand-in), Transfer weights, bend a bone in
// Pose mode: the shell follows the body (each posed shell vertex stays on the posed body's surface, and the
// bent arm's part of it moves). Undo restores the unbound shell; a refused transfer changes nothing.
import { test, expect, type Page } from '@playwright/test';
import { exportGltf, importGltf } from '@bonework/gltf-io';
import {
  createSurfacePoint,
  edits,
  IDENTITY_TRANSFORM,
  RigRuntime,
  TriangleBvh,
  type RigDocument,
  type Transform,
} from '@bonework/skeleton';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { asset, exportAs, openEditor } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const CHARACTER = 'CesiumMan/glTF-Binary/CesiumMan.glb';
const BONE = 'Skeleton_arm_joint_L__3_';
const undo = (page: Page) => page.getByRole('button', { name: 'Undo' });

/** The character's bound mesh at rest, scaled by 1.02 about its centre, as an unbound mesh named Shell in a GLB. */
async function shellOf(character: RigDocument): Promise<Buffer> {
  const from = character.instances.findIndex((i) => i.skin >= 0);
  const primitives = edits.restShape(character, from).map((p) => ({ ...p, skin: null, material: -1 }));
  const centre = [0, 0, 0];
  let count = 0;
  for (const p of primitives)
    for (let v = 0; v < p.vertexCount; v++, count++) for (let a = 0; a < 3; a++) centre[a] += p.positions[3 * v + a];
  for (let a = 0; a < 3; a++) centre[a] /= count;
  for (const p of primitives)
    for (let v = 0; v < p.vertexCount; v++)
      for (let a = 0; a < 3; a++) p.positions[3 * v + a] = centre[a] + 1.02 * (p.positions[3 * v + a] - centre[a]);
  const doc: RigDocument = {
    name: 'shell',
    skeleton: { bones: [{ name: 'Shell', parent: -1, rest: IDENTITY_TRANSFORM }] },
    skins: [],
    meshes: [{ name: 'Shell', primitives, morphWeights: [] }],
    instances: [{ node: 'Shell', mesh: 0, skin: -1, morphWeights: null }],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Shell'] }],
    scene: 0,
  };
  const result = await exportGltf(doc, null, { format: 'glb', basename: 'shell' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  return Buffer.from(result.glb);
}

/** World positions of every primitive of an instance, posed with the editor's pose edits (bone → local TRS). */
function posed(doc: RigDocument, pose: Record<string, Transform>, instance: number): Float32Array[] {
  const runtime = new RigRuntime(doc).evaluate(null, 0);
  for (const [name, t] of Object.entries(pose)) {
    const i = runtime.pose.layout.index.get(name);
    if (i === undefined) continue;
    runtime.pose.translations.set(t.translation, 3 * i);
    runtime.pose.rotations.set(t.rotation, 4 * i);
    runtime.pose.scales.set(t.scale, 3 * i);
  }
  runtime.pose.computeWorld();
  return doc.meshes[doc.instances[instance].mesh].primitives.map((p, k) => {
    const out = new Float32Array(3 * p.vertexCount);
    runtime.skinPrimitive(instance, k, out, null);
    return out;
  });
}

test('Transfer weights: the added shell follows the bent arm in one undo step; Undo leaves it unbound', async ({
  page,
}) => {
  test.setTimeout(240_000);
  const character = asset(CHARACTER);
  const shell = await shellOf((await importGltf(new Uint8Array(character.buffer))).document);
  await openEditor(page, APP);
  await page.getByLabel('Import', { exact: true }).setInputFiles(character);
  await expect(page.getByRole('status').filter({ hasText: 'Opened CesiumMan' })).toBeVisible();

  await test.step('a transfer onto itself is refused with the document unchanged', async () => {
    const before = await undo(page).getAttribute('title');
    await page.getByLabel('Transfer to mesh').selectOption({ index: 0 });
    await page.getByRole('button', { name: 'Transfer weights' }).click();
    await expect(page.getByRole('alert')).toContainText('cannot take weights from itself');
    await expect(undo(page)).toHaveAttribute('title', before ?? '');
  });

  await test.step('Add meshes from file brings the unbound shell in, one undo step', async () => {
    await page.getByLabel('Add meshes from file').setInputFiles({
      name: 'shell.glb',
      mimeType: 'model/gltf-binary',
      buffer: shell,
    });
    await expect(page.getByRole('treeitem', { name: 'Shell (mesh)' })).toBeVisible();
    await expect(undo(page)).toHaveAttribute('title', /Add meshes from "shell"/);
  });

  await test.step('Transfer weights binds the shell to the character’s skeleton as one undo step', async () => {
    // The pair from the outliner: the shell, then Ctrl+click the body; the bound body is the one copied from.
    await page.getByRole('treeitem', { name: 'Shell (mesh)' }).click();
    await page
      .getByRole('treeitem', { name: /\(mesh\)$/ })
      .filter({ hasNotText: 'Shell' })
      .click({ modifiers: ['Control'] });
    await expect(page.getByRole('treeitem', { name: 'Shell (mesh)' })).toHaveAttribute('aria-selected', 'true');
    await expect(page.getByLabel('Transfer from mesh')).toHaveValue('0');
    await expect(page.getByLabel('Transfer to mesh')).toHaveValue('1');
    await page.getByRole('button', { name: 'Transfer weights' }).click();
    await expect(undo(page)).toHaveAttribute('title', /Transfer weights from ".*" to "Shell"/, { timeout: 60_000 });
    await expect(page.getByRole('group', { name: 'Transferring in progress' })).toHaveCount(0);
  });

  await test.step('bending the arm in Pose mode moves the shell with the body', async () => {
    await page.getByRole('tab', { name: 'Pose' }).click();
    await page.getByRole('treeitem', { name: BONE, exact: true }).click();
    const viewport = page.getByRole('application', { name: 'Viewport' });
    const box = (await viewport.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.keyboard.press('r');
    for (const k of ['x', '6', '0']) await page.keyboard.press(k);
    await page.keyboard.press('Enter');
    await expect(undo(page)).toHaveAttribute('title', new RegExp(`Rotate "${BONE}"`));
    const pose = await page.evaluate(
      () =>
        (
          window as unknown as { bonework: { store: { getState(): { edit: { pose: unknown } } } } }
        ).bonework.store.getState().edit.pose as Record<string, Transform>,
    );
    expect(Object.keys(pose)).toContain(BONE);
    const { document } = await importGltf(new Uint8Array((await exportAs(page, 'Export GLB')).bytes));
    const body = document.instances.findIndex((i) => document.meshes[i.mesh].name !== 'Shell');
    const shellAt = document.instances.findIndex((i) => document.meshes[i.mesh].name === 'Shell');
    expect(document.instances[shellAt].skin).toBeGreaterThanOrEqual(0);
    const bodyPrims = document.meshes[document.instances[body].mesh].primitives;
    const bodyRest = posed(document, {}, body);
    const bodyNow = posed(document, pose, body);
    const shellRest = posed(document, {}, shellAt)[0];
    const shellNow = posed(document, pose, shellAt)[0];
    let lo = Infinity,
      hi = -Infinity;
    for (let v = 1; v < bodyRest[0].length; v += 3)
      [lo, hi] = [Math.min(lo, bodyRest[0][v]), Math.max(hi, bodyRest[0][v])];
    const height = hi - lo;
    // The posed body's surface, and how far the shell is from it at rest (2 % larger) and after the bend.
    const surfaceDistance = (positions: Float32Array, shellPositions: Float32Array) => {
      const bvh = new TriangleBvh(positions, bodyPrims[0].indices);
      const point = createSurfacePoint();
      let worst = 0;
      for (let v = 0; v < shellPositions.length; v += 3) {
        point.distanceSquared = Infinity;
        bvh.closestPoint(shellPositions[v], shellPositions[v + 1], shellPositions[v + 2], point);
        worst = Math.max(worst, Math.sqrt(point.distanceSquared));
      }
      return worst / height;
    };
    const atRest = surfaceDistance(bodyRest[0], shellRest);
    const bent = surfaceDistance(bodyNow[0], shellNow);
    expect(bent).toBeLessThan(atRest + 0.01);
    let moved = 0;
    for (let v = 0; v < shellNow.length; v += 3)
      moved = Math.max(
        moved,
        Math.hypot(shellNow[v] - shellRest[v], shellNow[v + 1] - shellRest[v + 1], shellNow[v + 2] - shellRest[v + 2]),
      );
    expect(moved / height).toBeGreaterThan(0.05);
  });

  await test.step('Undo twice: the bend, then the transfer; the shell is unbound again', async () => {
    await undo(page).click();
    await undo(page).click();
    await expect(undo(page)).toHaveAttribute('title', /Add meshes from "shell"/);
    const skin = await page.evaluate(() => {
      const state = (
        window as unknown as {
          bonework: {
            store: {
              getState(): {
                edit: { rig: { instances: { mesh: number; skin: number }[]; meshes: { name: string }[] } };
              };
            };
          };
        }
      ).bonework.store.getState().edit.rig;
      return state.instances.find((i) => state.meshes[i.mesh].name === 'Shell')?.skin;
    });
    expect(skin).toBe(-1);
  });
});
