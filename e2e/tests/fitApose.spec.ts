// The automatic fit on an A-pose character, as issue 16 asks: open the unrigged A-pose sample (arms lowered
// 45°), Fit humanoid, Automatic weights, raise the left arm 60° in Pose mode and key it. The exported GLB,
// skinned by three.js, must bend the arm without tearing the chest: no triangle of the chest (the torso's
// surface above the waist, told apart by the sample's own construction, not by its weights) stretches any edge
// by more than 1.5×.
import { test, expect } from '@playwright/test';
import { join } from 'node:path';
import { Vector3, type Object3D } from 'three';
import { importGltf } from '@bonework/gltf-io';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, insertKey, openEditor, setField } from './editorHelpers';
import { REPO } from './journeyHelpers';
import { loadThreeBytes, threePose } from '../../packages/gltf-io/test/support/three-oracle';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const MESH = join(REPO, 'public/models/unrigged-humanoid-apose.glb');
// The sample's torso (scripts/make-unrigged-sample.ts): a capsule of radius 0.17 around x = z = 0 from
// y = 0.95 to 1.4. Its chest is the part above the waist.
const TORSO = { bottom: 0.95, top: 1.4, radius: 0.17 };
const WAIST = 1.1;

function onTorso(p: ArrayLike<number>, v: number): boolean {
  const y = Math.min(TORSO.top, Math.max(TORSO.bottom, p[3 * v + 1]));
  const d = Math.hypot(p[3 * v], p[3 * v + 1] - y, p[3 * v + 2]);
  return Math.abs(d - TORSO.radius) < 1e-4 && p[3 * v + 1] > WAIST;
}

const edge = (p: ArrayLike<number>, a: number, b: number) =>
  Math.hypot(p[3 * a] - p[3 * b], p[3 * a + 1] - p[3 * b + 1], p[3 * a + 2] - p[3 * b + 2]);

test('A-pose sample: Fit humanoid, Automatic weights, a 60° arm raise stretches no chest triangle over 1.5×', async ({
  page,
}) => {
  test.setTimeout(240_000);
  const undo = page.getByRole('button', { name: 'Undo' });
  await openEditor(page, APP);
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open…' }).click();
  await (await chooser).setFiles(MESH);
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid-apose' })).toBeVisible();

  await page.getByRole('button', { name: 'Fit humanoid' }).click();
  await expect(undo).toHaveAttribute('title', /Fit humanoid/, { timeout: 60_000 });
  await page.getByRole('button', { name: 'Automatic weights' }).click();
  await expect(undo).toHaveAttribute('title', /Bind: automatic weights/, { timeout: 90_000 });
  await expect(page.getByRole('alert')).toHaveCount(0);

  // Pose mode: the left upper arm turned 60° about Z (up, for an arm reaching to +X), keyed.
  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.getByRole('treeitem', { name: 'UpperArm.L', exact: true }).click();
  await setField(page, 'Pose rotation Z', 60);
  await expect(undo).toHaveAttribute('title', /Pose "UpperArm\.L"/);
  await insertKey(page, 'Rotation');
  await expect(page.getByRole('button', { name: 'Key UpperArm.L at 0.00 s' })).toBeVisible();

  const glb = new Uint8Array((await exportAs(page, 'Export GLB')).bytes);
  const { document } = await importGltf(glb);
  const body = document.meshes[document.instances[0].mesh].primitives[0];
  const model = await loadThreeBytes(glb);
  expect(model.gltf.animations).toHaveLength(1);
  const rest = threePose(model, null, 0)[0].positions;
  const posed = threePose(model, model.gltf.animations[0], 0)[0].positions;
  expect(rest.length).toBe(body.positions.length);

  // The arm did rise 60°: three.js's shoulder-to-hand direction turned by that much, upwards.
  const nodes = (model.gltf.parser.json as { nodes: { name: string }[] }).nodes;
  const named = new Map<string, Object3D>();
  model.gltf.scene.traverse((o) => {
    const i = model.nodeIndex(o);
    if (i !== undefined) named.set(nodes[i].name, o);
  });
  const armAt = (pose: 'rest' | 'posed') => {
    threePose(model, pose === 'rest' ? null : model.gltf.animations[0], 0);
    const at = (name: string) => new Vector3().setFromMatrixPosition(named.get(name)!.matrixWorld);
    return at('Hand.L').sub(at('UpperArm.L'));
  };
  const before = armAt('rest'),
    after = armAt('posed');
  expect((before.angleTo(after) * 180) / Math.PI).toBeCloseTo(60, 1);
  expect(after.y).toBeGreaterThan(before.y);

  // Every chest triangle: the largest stretch of any of its edges.
  let triangles = 0,
    worst = 0,
    worstAt = -1;
  const indices = body.indices!;
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
    if (!onTorso(rest, a) || !onTorso(rest, b) || !onTorso(rest, c)) continue;
    triangles++;
    for (const [u, v] of [
      [a, b],
      [b, c],
      [c, a],
    ]) {
      const stretch = edge(posed, u, v) / edge(rest, u, v);
      if (stretch > worst) [worst, worstAt] = [stretch, u];
    }
  }
  expect(triangles).toBeGreaterThan(200);
  expect(worst, `worst chest stretch, at vertex ${worstAt}`).toBeLessThanOrEqual(1.5);
  // The arm bent as a limb: its tip (the rest vertex farthest to +X) went where a 60° turn about Z around the
  // upper arm's joint (as three.js places it) puts it, within 1 % of the height.
  let tip = 0;
  for (let v = 0; v < rest.length; v += 3) if (rest[v] > rest[tip]) tip = v;
  threePose(model, null, 0);
  const shoulder = new Vector3().setFromMatrixPosition(named.get('UpperArm.L')!.matrixWorld);
  const [sx, sy] = [shoulder.x, shoulder.y],
    turn = Math.PI / 3;
  const [dx, dy] = [rest[tip] - sx, rest[tip + 1] - sy];
  const expected = [sx + Math.cos(turn) * dx - Math.sin(turn) * dy, sy + Math.sin(turn) * dx + Math.cos(turn) * dy];
  const miss = Math.hypot(posed[tip] - expected[0], posed[tip + 1] - expected[1], posed[tip + 2] - rest[tip + 2]);
  expect(miss / 1.8, 'the arm tip’s miss as a share of the height').toBeLessThan(0.01);
  console.log(
    `chest: ${triangles} triangles, worst edge stretch ${worst.toFixed(3)}×; arm tip off by ${miss.toFixed(4)}`,
  );
});
