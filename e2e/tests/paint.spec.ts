// Weight painting as a user does it: the Fox sample, Weight Paint mode, a bone from the outliner, one
// stroke with the real mouse across the model. The export differs from the original only near the
// stroke and still sums to 1 per vertex; Ctrl+Z brings the original weights back.
import { test, expect, type Page } from '@playwright/test';
import { importGltf } from '@bonework/gltf-io';
import type { Primitive } from '@bonework/skeleton';
import { EDITOR_PORT } from '../playwright.config';
import { asset, exportAs, openEditor, stablePixels } from './editorHelpers';

// PAINT_EDITOR_URL points the test at another dev server (e.g. one without HMR while others edit the repo).
const EDITOR = process.env.PAINT_EDITOR_URL ?? `http://localhost:${EDITOR_PORT}/`;
const BONE = 'b_Spine02_03';

function skinnedPrimitives(doc: Awaited<ReturnType<typeof importGltf>>['document']): Primitive[] {
  return doc.meshes.flatMap((m) => m.primitives.filter((p) => p.skin));
}

/** The per-vertex weight of each joint (summed over slots). */
function jointWeights(p: Primitive, v: number): Map<number, number> {
  const out = new Map<number, number>();
  const inf = p.skin!.influences;
  for (let k = 0; k < inf; k++) {
    const w = p.skin!.weights[v * inf + k];
    if (w > 0) out.set(p.skin!.joints[v * inf + k], (out.get(p.skin!.joints[v * inf + k]) ?? 0) + w);
  }
  return out;
}

function differs(a: Map<number, number>, b: Map<number, number>, tolerance: number): boolean {
  for (const j of new Set([...a.keys(), ...b.keys()]))
    if (Math.abs((a.get(j) ?? 0) - (b.get(j) ?? 0)) > tolerance) return true;
  return false;
}

async function strokeAcross(page: Page): Promise<void> {
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  // Across the fox's body (the stroke begins where the press first meets the mesh).
  const y = box.y + box.height * 0.45;
  await page.mouse.move(box.x + box.width * 0.33, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.56, y, { steps: 12 });
  await page.mouse.up();
}

test('a stroke paints the active bone under the mouse only, keeps sums at 1, and undoes as one step', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openEditor(page, EDITOR);
  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  await page.getByRole('treeitem', { name: BONE }).click();
  await expect(page.getByRole('region', { name: 'Weight paint' })).toContainText(BONE);
  await page.getByRole('radio', { name: 'Mix' }).click();
  await page.getByLabel('Brush radius').fill('60');
  await page.getByLabel('Brush radius').press('Enter');
  await page.getByLabel('Brush strength').fill('1');
  await page.getByLabel('Brush strength').press('Enter');
  await page.getByLabel('Brush weight').fill('1');
  await page.getByLabel('Brush weight').press('Enter');

  const before = await stablePixels(page);
  await strokeAcross(page);
  await expect(page.getByText('Paint stroke').first()).toBeVisible();
  const after = await stablePixels(page);
  expect(after.checksum).not.toBe(before.checksum);

  const original = await importGltf(new Uint8Array(asset('Fox/glTF-Binary/Fox.glb').buffer));
  const exported = await importGltf(new Uint8Array((await exportAs(page, 'Export GLB')).bytes));
  const [a] = skinnedPrimitives(original.document);
  const [b] = skinnedPrimitives(exported.document);
  expect(b.vertexCount).toBe(a.vertexCount);
  const joint = original.document.skins[0].joints.indexOf(BONE);

  const changed: number[] = [];
  let raised = 0;
  for (let v = 0; v < a.vertexCount; v++) {
    const wa = jointWeights(a, v),
      wb = jointWeights(b, v);
    let sum = 0;
    for (const w of wb.values()) sum += w;
    expect(Math.abs(sum - 1), `vertex ${v} sums to ${sum}`).toBeLessThan(1e-3);
    if (differs(wa, wb, 2e-3)) changed.push(v);
    if ((wb.get(joint) ?? 0) > (wa.get(joint) ?? 0) + 0.05) raised++;
  }
  expect(changed.length).toBeGreaterThan(10);
  expect(raised).toBeGreaterThan(10);

  // Far from every changed vertex (a fifth of the model's size), nothing changed.
  const P = a.positions;
  const min = [Infinity, Infinity, Infinity],
    max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < P.length; i++) {
    min[i % 3] = Math.min(min[i % 3], P[i]);
    max[i % 3] = Math.max(max[i % 3], P[i]);
  }
  const diag = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
  const far = 0.2 * diag;
  let farChecked = 0;
  for (let v = 0; v < a.vertexCount; v++) {
    let nearest = Infinity;
    for (const c of changed)
      nearest = Math.min(
        nearest,
        Math.hypot(P[3 * v] - P[3 * c], P[3 * v + 1] - P[3 * c + 1], P[3 * v + 2] - P[3 * c + 2]),
      );
    if (nearest <= far) continue;
    farChecked++;
    expect(differs(jointWeights(a, v), jointWeights(b, v), 1e-4), `far vertex ${v} changed`).toBe(false);
  }
  expect(farChecked).toBeGreaterThan(100);

  // One undo step brings the original weights back.
  await page.getByRole('application', { name: 'Viewport' }).focus();
  await page.keyboard.press('Control+z');
  const undone = skinnedPrimitives(
    (await importGltf(new Uint8Array((await exportAs(page, 'Export GLB')).bytes))).document,
  )[0];
  for (let v = 0; v < a.vertexCount; v++)
    expect(differs(jointWeights(a, v), jointWeights(undone, v), 1e-4), `vertex ${v} after undo`).toBe(false);

  // F drags the brush radius: 30 px to the right, a click confirms.
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  const cx = box.x + box.width * 0.45,
    cy = box.y + box.height * 0.45;
  await page.mouse.move(cx, cy);
  await page.keyboard.press('f');
  await page.mouse.move(cx + 30, cy, { steps: 3 });
  await page.mouse.down();
  await page.mouse.up();
  await expect(page.getByLabel('Brush radius')).toHaveValue('90');

  // Alt+click inspects the vertex under the cursor; typing a weight is one undo step that keeps the sum at 1.
  await page.keyboard.down('Alt');
  await page.mouse.down();
  await page.mouse.up();
  await page.keyboard.up('Alt');
  const inspector = page.getByRole('region', { name: 'Vertex inspector' });
  await expect(inspector).toBeVisible();
  const vertex = Number(/Vertex (\d+)/.exec(await inspector.getByRole('heading').innerText())![1]);
  // The tail bone does not reach the middle of the body: it is listed with weight 0 beside the vertex's own.
  const bone = 'b_Tail01_012';
  await page.getByRole('treeitem', { name: bone }).click();
  const field = inspector.getByLabel(`Weight of ${bone}`);
  await expect(field).toHaveValue('0');
  await field.fill('0.25');
  await field.press('Enter');
  const edited = await page.evaluate(
    ({ vertex, bone }) => {
      const s = (window as unknown as { bonework: { store: { getState(): any } } }).bonework.store.getState();
      const skin = s.edit.rig.meshes[0].primitives[0].skin;
      const joint = s.edit.rig.skins[0].joints.indexOf(bone);
      let sum = 0,
        weight = 0;
      for (let k = 0; k < skin.influences; k++) {
        sum += skin.weights[vertex * skin.influences + k];
        if (skin.joints[vertex * skin.influences + k] === joint) weight += skin.weights[vertex * skin.influences + k];
      }
      return { sum, weight, label: s.history.past.at(-1)?.label as string };
    },
    { vertex, bone },
  );
  expect(edited.label).toContain(`Set weight of "${bone}"`);
  expect(edited.weight).toBeCloseTo(0.25, 4);
  expect(edited.sum).toBeCloseTo(1, 4);
});

test('"Paint in rest pose" shows the rest pose for painting, and the pose at the playhead again when cleared', async ({
  page,
}) => {
  await openEditor(page, EDITOR);
  await page.getByRole('tab', { name: 'Weight Paint' }).click(); // pauses the clip mid-pose
  await page.getByRole('treeitem', { name: BONE }).click();
  const posed = await stablePixels(page);
  await page.getByRole('checkbox', { name: 'Paint in rest pose' }).check();
  const rest = await stablePixels(page);
  expect(rest.checksum).not.toBe(posed.checksum);
  await page.getByRole('checkbox', { name: 'Paint in rest pose' }).uncheck();
  expect((await stablePixels(page)).checksum).toBe(posed.checksum);
});

test('a stroke on a mesh that is not bound yet says what to do instead of doing nothing', async ({ page }) => {
  test.setTimeout(90_000);
  await openEditor(page, EDITOR);
  await page.getByLabel('Open sample').selectOption({ label: 'Unrigged sample' });
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
  const box = (await page.getByRole('application', { name: 'Viewport' }).boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height * 0.45); // a bone in the chest (Edit mode)
  await expect(page.getByRole('treeitem', { name: 'Bone', exact: true })).toBeVisible();
  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  await expect(page.getByRole('region', { name: 'Weight paint' })).toContainText('Nothing is bound yet');
  await page.mouse.move(box.x + box.width / 2 - 20, box.y + box.height * 0.45);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 20, box.y + box.height * 0.45, { steps: 4 });
  await page.mouse.up();
  await expect(
    page
      .getByRole('status')
      .filter({ hasText: 'Nothing is bound yet, so there are no weights to paint: add bones in Edit mode, then bind' }),
  ).toBeVisible();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Add bone "Bone"/);
});
