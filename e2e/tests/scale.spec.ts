// Scale (issue 20 §6): a generated 100k-vertex model (a 3 m column, 128 × 780 quads, with a 30-bone chain up
// its axis; 1M vertices takes minutes under SwiftShader on this shared 2-core machine, too slow for CI) is
// opened, drawn, bound with automatic weights (progress shown) and painted in the built app while a
// PerformanceObserver records the page's long tasks. The page must never freeze for more than 1 s at a time.
// Measured as a timing, so it is loose (the target is the issue's, 1 s, not a tuned figure).
// FAILS TODAY (2026-12-18, built app, load ~22): the longest task is 6.3 s while the model opens and draws,
// 0.77 s during the bind (in its worker), 3.0 s on the first paint stroke. It is the check for that fix.
import { test, expect } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { exportGltf } from '@bonework/gltf-io';
import { IDENTITY_TRANSFORM, type Bone, type RigDocument } from '@bonework/skeleton';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;
const AROUND = 128;
const RINGS = 780;
const BONES = 30;
const HEIGHT = 3;

/** The column as a GLB: an unbound mesh, and a chain of bones up its axis. */
async function columnGlb(): Promise<{ bytes: Buffer; vertices: number }> {
  const positions: number[] = [];
  const indices: number[] = [];
  for (let r = 0; r <= RINGS; r++)
    for (let k = 0; k < AROUND; k++) {
      const t = (2 * Math.PI * k) / AROUND;
      const radius = 0.12 + 0.03 * Math.sin((r / RINGS) * 12);
      positions.push(radius * Math.cos(t), (HEIGHT * r) / RINGS, radius * Math.sin(t));
    }
  for (let r = 0; r < RINGS; r++)
    for (let k = 0; k < AROUND; k++) {
      const a = r * AROUND + k,
        b = r * AROUND + ((k + 1) % AROUND);
      indices.push(a, b, a + AROUND, b, b + AROUND, a + AROUND);
    }
  const vertexCount = positions.length / 3;
  const bones: Bone[] = [{ name: 'Column', parent: -1, rest: IDENTITY_TRANSFORM }];
  for (let j = 0; j < BONES; j++)
    bones.push({
      name: `b${j}`,
      parent: j === 0 ? -1 : j,
      rest: { ...IDENTITY_TRANSFORM, translation: [0, j === 0 ? 0 : HEIGHT / BONES, 0] },
    });
  const doc: RigDocument = {
    name: 'column',
    skeleton: { bones },
    skins: [],
    meshes: [
      {
        name: 'Column',
        primitives: [
          {
            vertexCount,
            positions: Float32Array.from(positions),
            normals: null,
            uvs: null,
            indices: Uint32Array.from(indices),
            skin: null,
            morphTargets: [],
            material: -1,
          },
        ],
        morphWeights: [],
      },
    ],
    instances: [{ node: 'Column', mesh: 0, skin: -1, morphWeights: null }],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Column', 'b0'] }],
    scene: 0,
  };
  const result = await exportGltf(doc, null, { format: 'glb', basename: 'column' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  return { bytes: Buffer.from(result.glb), vertices: vertexCount };
}

test('a 100k-vertex model opens, draws, binds with progress and paints without a long task over 1 s', async ({
  page,
}, testInfo) => {
  test.setTimeout(300_000);
  const { bytes, vertices } = await columnGlb();
  expect(vertices).toBeGreaterThan(99_000);
  await page.addInitScript(() => {
    const tasks: number[] = [];
    (window as unknown as { longTasks: number[] }).longTasks = tasks;
    new PerformanceObserver((list) => list.getEntries().forEach((e) => tasks.push(e.duration))).observe({
      type: 'longtask',
      buffered: true,
    });
  });
  await openEditor(page, APP);
  const longTasks = () => page.evaluate(() => (window as unknown as { longTasks: number[] }).longTasks.splice(0));
  await longTasks(); // the sample the editor opens with is not part of the measurement
  const report: Record<string, number> = {};
  const step = async (name: string, work: () => Promise<void>) => {
    await test.step(name, work);
    report[name] = Math.max(0, ...(await longTasks()));
  };
  const viewport = page.getByRole('application', { name: 'Viewport' });

  await step('open and draw', async () => {
    const frames = Number(await viewport.getAttribute('data-frames'));
    // Handed over as a file on disk: a buffer would be sent base64 and decoded by Playwright inside the page,
    // a long task of the harness's own (about 0.5 s at 3.6 MB), not the editor's.
    const file = testInfo.outputPath('column.glb');
    writeFileSync(file, bytes);
    await page.getByLabel('Import', { exact: true }).setInputFiles(file);
    await expect(page.getByRole('status').filter({ hasText: 'Opened column' })).toBeVisible({ timeout: 120_000 });
    await expect
      .poll(async () => Number(await viewport.getAttribute('data-frames')), { timeout: 60_000 })
      .toBeGreaterThan(frames);
    // The viewport draws on demand: two more animation frames let the model's first draw finish inside the step.
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  });

  await step('bind with progress', async () => {
    await page.getByRole('button', { name: 'Automatic weights' }).click();
    await expect(page.getByRole('progressbar', { name: 'Binding' })).toBeVisible();
    await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Bind: automatic weights/, {
      timeout: 240_000,
    });
    await expect(page.getByRole('alert')).toHaveCount(0);
  });

  await step('paint', async () => {
    await page.getByRole('tab', { name: 'Weight Paint' }).click();
    await page.getByRole('treeitem', { name: 'b15', exact: true }).click();
    const box = (await viewport.boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.5, { steps: 10 });
    await page.mouse.up();
    await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Paint stroke/, {
      timeout: 60_000,
    });
  });

  console.log(`longest task per step (ms): ${JSON.stringify(report)}`);
  for (const [name, longest] of Object.entries(report)) expect(longest, name).toBeLessThanOrEqual(1000);
});
