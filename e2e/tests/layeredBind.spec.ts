// Issue 19's two-part character in the built app, through the UI: the shipped layered sample (a body, a jacket
// and eyes, each a mesh of its own) is fitted with the humanoid template and bound with Automatic weights. The
// meshes bind together, so no jacket vertex takes weight from a leg bone (bound alone, the jacket's hem went to
// the thighs), and with the left elbow bent the jacket's sleeve follows the forearm under it: three.js, playing
// the exported GLB, keeps every sleeve vertex on the posed arm.
import { test, expect, type Page } from '@playwright/test';
import { join } from 'node:path';
import { importGltf } from '@bonework/gltf-io';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, insertKey, openEditor, setField } from './editorHelpers';
import { REPO } from './journeyHelpers';
import { loadThreeBytes, threePose } from '../../packages/gltf-io/test/support/three-oracle';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const SAMPLE = join(REPO, 'public/models/layered-humanoid.glb');
const LEG = /^(UpperLeg|LowerLeg|Foot|Toe)\./;
const undoTitle = (page: Page) => page.getByRole('button', { name: 'Undo' });

/** The nearest of `points` (xyz) to point i of `from`, and its distance. */
function nearest(from: Float32Array, i: number, points: Float32Array): { index: number; distance: number } {
  let index = -1,
    distance = Infinity;
  for (let p = 0; p < points.length; p += 3) {
    const d = Math.hypot(points[p] - from[3 * i], points[p + 1] - from[3 * i + 1], points[p + 2] - from[3 * i + 2]);
    if (d < distance) [index, distance] = [p / 3, d];
  }
  return { index, distance };
}

test('the layered sample binds its meshes together: no jacket vertex on a leg, and the sleeve follows the bent elbow', async ({
  page,
}) => {
  test.setTimeout(300_000);
  await openEditor(page, APP);
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open…' }).click();
  await (await chooser).setFiles(SAMPLE);
  await expect(page.getByRole('status').filter({ hasText: 'Opened layered-humanoid' })).toBeVisible();

  await page.getByRole('button', { name: 'Fit humanoid' }).click();
  await expect(undoTitle(page)).toHaveAttribute('title', /Fit humanoid/, { timeout: 60_000 });
  // One bind for the three meshes: the progress bar counts the bones once, not once per mesh. The bar may come and
  // go between two polls: its total is recorded while it is there.
  await page.evaluate(() => {
    const seen = window as unknown as { bindProgressMax?: string | null };
    seen.bindProgressMax = null;
    const observer = new MutationObserver(() => {
      const progress = window.document.querySelector('progress[aria-label="Binding"]');
      if (progress) seen.bindProgressMax = progress.getAttribute('max');
      else if (seen.bindProgressMax !== null) observer.disconnect();
    });
    observer.observe(window.document.body, {
      childList: true,
      subtree: true,
      attributes: true,
      attributeFilter: ['max'],
    });
  });
  await page.getByRole('button', { name: 'Automatic weights' }).click();
  await expect(undoTitle(page)).toHaveAttribute('title', /Bind: automatic weights/, { timeout: 180_000 });
  const progressMax = await page.evaluate(
    () => (window as unknown as { bindProgressMax?: string | null }).bindProgressMax,
  );
  await expect(page.getByRole('alert')).toHaveCount(0);

  // Bend the left elbow by 70° and key it, so that the exported file carries the pose.
  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.getByRole('treeitem', { name: 'LowerArm.L', exact: true }).click();
  await setField(page, 'Pose rotation Z', 70);
  await expect(undoTitle(page)).toHaveAttribute('title', /Pose "LowerArm\.L"/);
  await insertKey(page, 'Rotation');
  await expect(page.getByRole('button', { name: 'Key LowerArm.L at 0.00 s' })).toBeVisible();
  const glb = new Uint8Array((await exportAs(page, 'Export GLB')).bytes);

  const { document } = await importGltf(glb);
  const instanceOf = (node: string) => document.instances.find((i) => i.node === node)!;
  const jacket = instanceOf('Jacket');
  const body = instanceOf('Body');
  expect(jacket.skin, 'the jacket is skinned').toBeGreaterThanOrEqual(0);
  expect(body.skin, 'the body is skinned').toBeGreaterThanOrEqual(0);
  expect(Number(progressMax), 'a step per bone, for all meshes at once').toBe(
    document.skins[jacket.skin].joints.length,
  );

  await test.step('no jacket vertex has weight on a leg bone', async () => {
    const joints = document.skins[jacket.skin].joints;
    const legJoints = new Set(joints.flatMap((name, j) => (LEG.test(name) ? [j] : [])));
    expect(legJoints.size, 'the skin lists the leg bones').toBeGreaterThanOrEqual(8);
    const skin = document.meshes[jacket.mesh].primitives[0].skin!;
    let onLeg = 0;
    for (let s = 0; s < skin.joints.length; s++) if (skin.weights[s] > 0 && legJoints.has(skin.joints[s])) onLeg++;
    expect(onLeg).toBe(0);
  });

  await test.step('three.js: the sleeve follows the bent forearm and stays on it', async () => {
    const model = await loadThreeBytes(glb);
    const nodes = (model.gltf.parser.json as { nodes: { name: string }[] }).nodes;
    const meshOf = (poses: ReturnType<typeof threePose>, name: string) =>
      poses.find((p) => nodes[p.node].name === name)!.positions;
    const rest = threePose(model, null, 0);
    const posed = threePose(model, model.gltf.animations[0], 0);
    const [jacketRest, jacketPosed] = [meshOf(rest, 'Jacket'), meshOf(posed, 'Jacket')];
    const [bodyRest, bodyPosed] = [meshOf(rest, 'Body'), meshOf(posed, 'Body')];

    // The forearm: body vertices the bend moved by more than 5 cm. The sleeve: jacket vertices whose nearest
    // body vertex at rest is one of those.
    const moved = (a: Float32Array, b: Float32Array, i: number) =>
      Math.hypot(b[3 * i] - a[3 * i], b[3 * i + 1] - a[3 * i + 1], b[3 * i + 2] - a[3 * i + 2]);
    let forearm = 0;
    for (let i = 0; i < bodyRest.length / 3; i++) if (moved(bodyRest, bodyPosed, i) > 0.05) forearm++;
    expect(forearm, 'the bend moves the forearm').toBeGreaterThan(50);
    let sleeve = 0,
      worstGap = 0,
      sleeveMove = 0,
      armMove = 0;
    for (let i = 0; i < jacketRest.length / 3; i++) {
      const under = nearest(jacketRest, i, bodyRest);
      if (moved(bodyRest, bodyPosed, under.index) <= 0.05) continue;
      sleeve++;
      // It moves with the arm under it (left behind, it would not) and stays on the posed arm (left behind or
      // dragged elsewhere, its gap to the posed body would open by the forearm's move, 5 cm or more).
      sleeveMove += moved(jacketRest, jacketPosed, i);
      armMove += moved(bodyRest, bodyPosed, under.index);
      worstGap = Math.max(worstGap, nearest(jacketPosed, i, bodyPosed).distance - under.distance);
    }
    expect(sleeve, 'the sleeve reaches over the forearm').toBeGreaterThan(20);
    expect(sleeveMove / armMove, 'the sleeve moves as far as the arm under it').toBeGreaterThan(0.9);
    expect(worstGap, 'the sleeve stays on the arm').toBeLessThan(0.015);
  });
});
