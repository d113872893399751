// The editor as a user drives it: by role and name.
import { test, expect } from '@playwright/test';
import { EDITOR_PORT, STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { asset, exportAs, nodeCount, openEditor, stablePixels, validate, viewportPixels } from './editorHelpers';

const EDITOR = `http://localhost:${EDITOR_PORT}/`;

test('starts with the Fox sample drawn and animated', async ({ page }) => {
  await openEditor(page, EDITOR);
  await expect(page.getByRole('treeitem', { name: 'b_Root_00' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  const first = await viewportPixels(page);
  expect(first.colours).toBeGreaterThan(50);
  expect(first.nonBackground).toBeGreaterThan(1000);
  await page.waitForTimeout(600);
  const later = await viewportPixels(page);
  expect(later.checksum).not.toBe(first.checksum);
  // Paused, the picture holds still.
  await page.getByRole('button', { name: 'Pause' }).click();
  const paused = await stablePixels(page);
  await page.waitForTimeout(400);
  expect((await viewportPixels(page)).checksum).toBe(paused.checksum);
});

const MODELS = [
  { label: 'RiggedFigure (GLB)', files: ['RiggedFigure/glTF-Binary/RiggedFigure.glb'], name: 'RiggedFigure' },
  {
    label: 'CesiumMan (.gltf + .bin + texture)',
    files: ['CesiumMan/glTF/CesiumMan.gltf', 'CesiumMan/glTF/CesiumMan_data.bin', 'CesiumMan/glTF/CesiumMan_img0.jpg'],
    name: 'CesiumMan',
  },
  { label: 'BrainStem (GLB, 59 primitives)', files: ['BrainStem/glTF-Binary/BrainStem.glb'], name: 'BrainStem' },
];

test('imports three sample models, exports each as a valid GLB (and .gltf) that imports again', async ({ page }) => {
  test.setTimeout(240_000);
  await openEditor(page, EDITOR);
  const importInput = page.getByLabel('Import', { exact: true });
  for (const model of MODELS) {
    await test.step(model.label, async () => {
      await importInput.setInputFiles(model.files.map(asset));
      await expect(page.getByRole('status').filter({ hasText: `Opened ${model.name}` })).toBeVisible();
      await expect(page.getByRole('alert')).toHaveCount(0);
      const nodes = await nodeCount(page);
      expect(nodes).toBeGreaterThan(2);

      const glb = await exportAs(page, 'Export GLB');
      expect(glb.name).toBe(`${model.name}.glb`);
      const report = await validate(glb.bytes);
      expect(report.messages).toEqual([]);
      expect(report.errors).toBe(0);

      const gltf = await exportAs(page, 'Export glTF');
      expect(gltf.name).toBe(`${model.name}.gltf`);
      expect((await validate(gltf.bytes)).messages).toEqual([]);

      await page.getByRole('button', { name: 'New' }).click(); // exported: nothing unsaved, so no question
      await expect(page.getByRole('treeitem')).toHaveCount(0);
      await importInput.setInputFiles({ name: glb.name, mimeType: 'model/gltf-binary', buffer: glb.bytes });
      await expect(page.getByRole('status').filter({ hasText: `Opened ${model.name}` })).toBeVisible();
      await expect(page.getByRole('alert')).toHaveCount(0);
      expect(await nodeCount(page)).toBe(nodes);
    });
  }
});

test('a broken file shows the error and leaves the open document as it was', async ({ page }) => {
  await openEditor(page, EDITOR);
  const fox = asset('Fox/glTF-Binary/Fox.glb');
  const before = await nodeCount(page);
  const importInput = page.getByLabel('Import', { exact: true });
  await importInput.setInputFiles({
    name: 'Truncated.glb',
    mimeType: 'model/gltf-binary',
    buffer: fox.buffer.subarray(0, 4000),
  });
  const alert = page.getByRole('alert');
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('Truncated.glb');
  // The exact cause, then what to do about it in plain words.
  await expect(alert).toContainText('download or export it again');
  await expect(page.getByRole('treeitem', { name: 'b_Root_00' })).toBeVisible();
  expect(await nodeCount(page)).toBe(before);
  // Not JSON at all.
  await importInput.setInputFiles({
    name: 'Garbage.gltf',
    mimeType: 'model/gltf+json',
    buffer: Buffer.from('{ not json'),
  });
  await expect(alert).toContainText('Garbage.gltf');
  await expect(page.getByRole('treeitem', { name: 'b_Root_00' })).toBeVisible();
  expect(await nodeCount(page)).toBe(before);
});

test('a .gltf whose texture file is missing opens without it, and a warning names the file', async ({ page }) => {
  await openEditor(page, EDITOR);
  await page
    .getByLabel('Import', { exact: true })
    .setInputFiles(['CesiumMan/glTF/CesiumMan.gltf', 'CesiumMan/glTF/CesiumMan_data.bin'].map(asset));
  await expect(page.getByRole('status').filter({ hasText: 'Opened CesiumMan with 1 warning' })).toBeVisible();
  await expect(page.getByRole('alert')).toHaveCount(0);
  const warnings = page.getByRole('region', { name: 'Warnings about the opened file' });
  await expect(warnings).toContainText('file "CesiumMan_img0.jpg" is missing');
  await expect(warnings).toContainText('open the model again together with CesiumMan_img0.jpg');
  expect(await nodeCount(page)).toBeGreaterThan(2);
  expect((await viewportPixels(page)).nonBackground).toBeGreaterThan(1000);
  await warnings.getByRole('button', { name: 'Dismiss warnings' }).click();
  await expect(warnings).toHaveCount(0);
});

test('rename a bone, undo, redo, and find the rename after a reload', async ({ page }) => {
  await openEditor(page, EDITOR);
  await page.getByRole('treeitem', { name: 'b_Tail01_012' }).dblclick();
  const field = page.getByRole('textbox', { name: 'New name' });
  await field.fill('Tail_Base');
  await field.press('Enter');
  await expect(page.getByRole('treeitem', { name: 'Tail_Base' })).toBeVisible();
  await expect(page.getByRole('treeitem', { name: 'b_Tail01_012' })).toHaveCount(0);

  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByRole('treeitem', { name: 'b_Tail01_012' })).toBeVisible();
  await expect(page.getByRole('treeitem', { name: 'Tail_Base' })).toHaveCount(0);
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(page.getByRole('treeitem', { name: 'Tail_Base' })).toBeVisible();

  // What the opened model looks like framed, held still (the clip plays; its first pose may differ a little).
  await page.getByRole('button', { name: 'Pause' }).click();
  const framed = await stablePixels(page);
  expect(framed.nonBackground).toBeGreaterThan(1000);

  await page.evaluate(() =>
    (window as unknown as { bonework: { flushAutosave(): Promise<void> } }).bonework.flushAutosave(),
  );
  await page.reload();
  await page.waitForFunction(() => 'bonework' in window);
  await expect(page.getByRole('treeitem', { name: 'Tail_Base' })).toBeVisible();
  await expect(page.getByRole('treeitem', { name: 'b_Tail01_012' })).toHaveCount(0);
  // The status bar tells it was restored from the autosave, not that nothing was saved.
  await expect(page.locator('.statusbar')).toContainText(/Restored from autosave \(saved at \d/);
  await expect(page.locator('.statusbar')).not.toContainText('Not autosaved');
  // And the restored model fills the view as it did after opening it (the first frame framed the empty
  // document, whose view shows the Fox far too big or too small).
  await page.getByRole('button', { name: 'Pause' }).click();
  const restored = await stablePixels(page);
  expect(restored.nonBackground).toBeGreaterThan(framed.nonBackground * 0.8);
  expect(restored.nonBackground).toBeLessThan(framed.nonBackground * 1.25);
});

test('keyboard: X deletes, Ctrl+Z undoes, Tab/Space/A/Alt+A, ? lists the shortcuts; New asks before losing work', async ({
  page,
}) => {
  await openEditor(page, EDITOR);
  const tail1 = page.getByRole('treeitem', { name: 'b_Tail01_012' });
  await page.getByRole('treeitem', { name: 'b_Tail02_013' }).click();
  await page.getByRole('application', { name: 'Viewport' }).focus();
  await page.keyboard.press('x');
  await expect(page.getByRole('treeitem', { name: 'b_Tail02_013' })).toHaveCount(0);
  // The child moved up to the deleted bone's parent.
  const childLevel = String(Number(await tail1.getAttribute('aria-level')) + 1);
  await expect(page.getByRole('treeitem', { name: 'b_Tail03_014' })).toHaveAttribute('aria-level', childLevel);
  await page.keyboard.press('Control+z');
  await expect(page.getByRole('treeitem', { name: 'b_Tail02_013' })).toBeVisible();
  await page.keyboard.press('Control+Shift+z');
  await expect(page.getByRole('treeitem', { name: 'b_Tail02_013' })).toHaveCount(0);

  // Tab on the viewport toggles Edit/Object; Edit mode shows the rest pose, so the clip stops there and
  // Space does not start it. Space plays and pauses in Object mode, A selects all, Alt+A none.
  await page.keyboard.press('Tab');
  await expect(page.getByRole('tab', { name: 'Edit' })).toHaveAttribute('aria-selected', 'true');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  const readout = await page.getByLabel('Current time').textContent();
  await page.keyboard.press('Space');
  await expect(page.getByRole('status').filter({ hasText: 'choose Object or Pose mode to play' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  await expect(page.getByLabel('Current time')).toHaveText(readout!);
  await page.keyboard.press('Tab');
  await expect(page.getByRole('tab', { name: 'Object' })).toHaveAttribute('aria-selected', 'true');
  // Shift+Tab is never a mode switch: it moves the focus off the viewport (no keyboard trap); a click brings it back.
  await page.keyboard.press('Shift+Tab');
  await expect(page.getByRole('application', { name: 'Viewport' })).not.toBeFocused();
  await expect(page.getByRole('tab', { name: 'Object' })).toHaveAttribute('aria-selected', 'true');
  await page.getByRole('application', { name: 'Viewport' }).focus();
  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  await page.keyboard.press('a');
  await expect(page.locator('[role="treeitem"][aria-selected="true"]')).toHaveCount(await nodeCount(page));
  await page.keyboard.press('Alt+a');
  await expect(page.locator('[role="treeitem"][aria-selected="true"]')).toHaveCount(0);

  await page.keyboard.press('?');
  const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(help).toBeVisible();
  await expect(help).toContainText('Ctrl+Z');
  await expect(help).toContainText('Alt+G / Alt+R / Alt+S');
  await page.keyboard.press('Escape');
  await expect(help).toHaveCount(0);

  await page.getByRole('button', { name: 'New' }).click();
  const confirm = page.getByRole('dialog', { name: 'Discard unsaved changes?' });
  await expect(confirm).toBeVisible();
  await confirm.getByRole('button', { name: 'Cancel' }).click();
  await expect(confirm).toHaveCount(0);
  await expect(page.getByRole('treeitem', { name: 'b_Root_00' })).toBeVisible();
  const frameRequest = () =>
    page.evaluate(
      () =>
        (
          window as unknown as { bonework: { store: { getState(): { frameRequest: { serial: number } } } } }
        ).bonework.store.getState().frameRequest.serial,
    );
  const framesBefore = await frameRequest();
  await page.getByRole('button', { name: 'New' }).click();
  await page.getByRole('dialog').getByRole('button', { name: 'Discard changes' }).click();
  await expect(page.getByRole('treeitem')).toHaveCount(0);
  expect(await frameRequest()).toBe(framesBefore + 1); // the empty grid is framed, not left where the model was
  // Revert to saved brings back the last opened file, as it was opened.
  await page.getByRole('button', { name: 'Revert to saved' }).click();
  await expect(page.getByRole('treeitem', { name: 'b_Tail02_013' })).toBeVisible();
});

test('properties: a rest field edit is one undo step; in Pose mode G drags a bone, Esc cancels, Enter confirms; Alt+G clears it, Alt+R says the clip sets the rotation', async ({
  page,
}) => {
  await openEditor(page, EDITOR);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('treeitem', { name: 'b_Neck_04' }).click();
  const rotX = page.getByRole('spinbutton', { name: 'Rest rotation X' });
  const original = await rotX.inputValue();
  await rotX.fill('45');
  await rotX.press('Enter');
  await expect(rotX).toHaveValue('45');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(rotX).toHaveValue(original);
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();

  await page.getByRole('tab', { name: 'Pose' }).click();
  await expect(page.getByRole('tab', { name: 'Pose' })).toHaveAttribute('aria-selected', 'true');
  const viewport = page.getByRole('application', { name: 'Viewport' });
  const box = (await viewport.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await viewport.focus();
  const before = await stablePixels(page);
  await page.keyboard.press('g');
  await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 - 40, { steps: 4 });
  await expect.poll(async () => (await viewportPixels(page)).checksum).not.toBe(before.checksum);
  await page.keyboard.press('Escape');
  await expect.poll(async () => (await viewportPixels(page)).checksum).toBe(before.checksum);
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();

  await page.keyboard.press('g');
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 4 });
  await page.keyboard.press('Enter');
  await expect(page.getByRole('button', { name: 'Undo' })).toBeEnabled();
  const restX = await page.getByRole('spinbutton', { name: 'Rest location X' }).inputValue();
  await expect(page.getByRole('spinbutton', { name: 'Pose location X' })).not.toHaveValue(restX);
  await expect(page.getByRole('button', { name: 'Clear pose' })).toBeVisible();

  // Alt+R: the rotation is the clip's, not a hand-made one, so the status bar says where to change it.
  const status = page.locator('.statusbar');
  await page.keyboard.press('Alt+r');
  await expect(status).toContainText(
    'No hand-made rotation to clear: the clip "Survey" sets the rotation of "b_Neck_04". Edit its keys on the timeline.',
  );
  await expect(page.getByRole('button', { name: 'Clear pose' })).toBeVisible();
  // Alt+G clears the hand-made location: the bone follows the clip again, and Reset pose says why it is off.
  await page.keyboard.press('Alt+g');
  await expect(status).toContainText('Clear location of "b_Neck_04"');
  await expect(page.getByRole('button', { name: 'Clear pose' })).toHaveCount(0);
  const reset = page.getByRole('button', { name: 'Reset pose' });
  await expect(reset).toBeDisabled();
  await expect(reset).toHaveAttribute('title', 'No hand-made pose to reset; the clip poses the bones');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByRole('button', { name: 'Clear pose' })).toBeVisible();
  await expect(reset).toBeEnabled();
});

test('drag a bone onto another in the outliner to reparent it; undo puts it back', async ({ page }) => {
  await openEditor(page, EDITOR);
  const tail3 = page.getByRole('treeitem', { name: 'b_Tail03_014' });
  const hip = page.getByRole('treeitem', { name: 'b_Hip_01' });
  const levelBefore = await tail3.getAttribute('aria-level');
  await tail3.dragTo(hip);
  const hipLevel = Number(await hip.getAttribute('aria-level'));
  await expect(tail3).toHaveAttribute('aria-level', String(hipLevel + 1));
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(tail3).toHaveAttribute('aria-level', levelBefore!);
});

test('a .glb dropped on the window opens', async ({ page }) => {
  await openEditor(page, EDITOR);
  const glb = asset('RiggedSimple/glTF-Binary/RiggedSimple.glb');
  const dataTransfer = await page.evaluateHandle(
    ({ bytes, name }) => {
      const transfer = new DataTransfer();
      transfer.items.add(new File([new Uint8Array(bytes)], name, { type: 'model/gltf-binary' }));
      return transfer;
    },
    { bytes: [...glb.buffer], name: glb.name },
  );
  await page.getByRole('tab', { name: 'Pose' }).click();
  await page.dispatchEvent('.workspace', 'dragenter', { dataTransfer });
  await page.dispatchEvent('.workspace', 'drop', { dataTransfer });
  await expect(page.getByRole('status').filter({ hasText: 'Opened RiggedSimple' })).toBeVisible();
  await expect(page.getByRole('treeitem', { name: 'b_Root_00' })).toHaveCount(0);
  // Another file starts in the mode for it (a rigged model: Object, its clip playing), not the last one's.
  await expect(page.getByRole('tab', { name: 'Object' })).toHaveAttribute('aria-selected', 'true');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
});

test('the built static folder works served under a sub-path', async ({ page }) => {
  await openEditor(page, `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`);
  await expect(page.getByRole('treeitem', { name: 'b_Root_00' })).toBeVisible();
  expect((await viewportPixels(page)).nonBackground).toBeGreaterThan(1000);
});

test('the toolbar fits one row at 1280×800, and narrower it wraps without spilling over', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openEditor(page, EDITOR);
  const layout = () =>
    page.getByRole('toolbar', { name: 'Main toolbar' }).evaluate((bar) => {
      const centres = [...bar.children]
        .map((c) => c.getBoundingClientRect())
        .filter((r) => r.width > 0)
        .map((r) => r.top + r.height / 2)
        .sort((a, b) => a - b);
      const rows = centres.filter((c, i) => i === 0 || c - centres[i - 1] > 10).length;
      return {
        rows,
        overflow: bar.scrollWidth - bar.clientWidth,
        pageOverflow: document.documentElement.scrollWidth - window.innerWidth,
      };
    });
  expect(await layout()).toEqual({ rows: 1, overflow: 0, pageOverflow: 0 });
  // The timeline's transport row too (a second line would take its height from the view).
  const transportRows = await page
    .locator('.timeline-bar')
    .first()
    .evaluate((bar) => {
      const centres = [...bar.children]
        .map((c) => c.getBoundingClientRect())
        .filter((r) => r.width > 0)
        .map((r) => r.top + r.height / 2)
        .sort((a, b) => a - b);
      return centres.filter((c, i) => i === 0 || c - centres[i - 1] > 10).length;
    });
  expect(transportRows).toBe(1);
  // Enter in the clip name renames and hands the keyboard back to the app (Space then plays, not types).
  const clipName = page.getByRole('textbox', { name: 'Clip name' });
  await clipName.fill('Survey 2');
  await clipName.press('Enter');
  await expect(clipName).not.toBeFocused();
  await expect(clipName).toHaveValue('Survey 2');
  await page.setViewportSize({ width: 960, height: 700 });
  const narrow = await layout();
  expect(narrow.overflow).toBe(0);
  expect(narrow.pageOverflow).toBe(0);
  expect(narrow.rows).toBeLessThanOrEqual(2);
  // At 800×600 the view options wrap rather than cut off Grid, Skinning and Frame all.
  await page.setViewportSize({ width: 800, height: 600 });
  await expect(page.getByRole('button', { name: 'Frame all' })).toBeInViewport();
  const options = await page
    .getByRole('group', { name: 'View options' })
    .evaluate((el) => el.scrollWidth - el.clientWidth);
  expect(options).toBe(0);
});

test('a 30-deep hierarchy stays readable in the outliner: narrow indents, named collapse toggles, the active bone in sight', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openEditor(page, EDITOR);
  await page
    .getByLabel('Import', { exact: true })
    .setInputFiles([asset('RecursiveSkeletons/glTF-Binary/RecursiveSkeletons.glb')]);
  await expect(page.getByRole('status').filter({ hasText: 'Opened RecursiveSkeletons' })).toBeVisible();
  const tree = page.getByRole('tree', { name: 'Outliner' });
  const deepest = await tree.evaluate((el) => {
    let best = { level: 0, name: '', indent: 0 };
    for (const row of el.querySelectorAll<HTMLElement>('[role="treeitem"]')) {
      const level = Number(row.getAttribute('aria-level'));
      if (level > best.level)
        best = { level, name: row.getAttribute('aria-label')!, indent: parseFloat(row.style.paddingLeft) };
    }
    return best;
  });
  expect(deepest.level).toBeGreaterThanOrEqual(30);
  expect(deepest.indent).toBeLessThan(220); // 14 px a level would be 420 px in a 240 px panel

  const all = await tree.getByRole('treeitem').count();
  await page.getByRole('button', { name: 'Collapse all' }).click();
  const root = tree.getByRole('treeitem').first();
  const rootName = (await root.getAttribute('aria-label'))!;
  await expect(root).toHaveAttribute('aria-expanded', 'false');
  expect(await tree.getByRole('treeitem').count()).toBeLessThan(all / 4); // the roots are left
  await tree.getByRole('button', { name: `Show children of ${rootName}` }).click();
  await expect(root).toHaveAttribute('aria-expanded', 'true');
  await tree.getByRole('button', { name: `Hide children of ${rootName}` }).click();
  await expect(root).toHaveAttribute('aria-expanded', 'false');

  // Selected elsewhere (the viewport), the deepest bone is revealed and scrolled into sight.
  await page.evaluate(
    (name) =>
      (window as unknown as { bonework: { store: { getState(): { select(b: string[]): void } } } }).bonework.store
        .getState()
        .select([name]),
    deepest.name,
  );
  await expect(tree.getByRole('treeitem', { name: deepest.name, exact: true })).toBeInViewport();
});

test('Properties: no empty Rigging heading in Object mode; a bind shows its progress at the top of a scrolled panel', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openEditor(page, EDITOR);
  const panel = page.getByRole('complementary', { name: 'Properties' });
  await expect(panel.getByRole('heading', { name: 'Bind' })).toBeVisible();
  await expect(panel.getByRole('heading', { name: 'Rigging' })).toHaveCount(0);

  await page.getByLabel('Open sample').selectOption({ label: 'Unrigged sample' });
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
  await expect(panel.getByRole('heading', { name: 'Rigging' })).toBeVisible();
  await page.getByLabel('Add template…').selectOption({ label: 'Humanoid' });
  await page.getByRole('treeitem', { name: 'Hips', exact: true }).click();
  // The bind buttons are at the bottom of the long panel: scrolled down to them, the progress still shows on top.
  await panel.evaluate((el) => (el.scrollTop = el.scrollHeight));
  await page.getByRole('button', { name: 'Automatic weights' }).click();
  const bar = page.getByRole('progressbar', { name: 'Binding' });
  // Read in one go as soon as the bar appears: the bind may well be done before a second look.
  const place = await bar.evaluate((el) => {
    const aside = el.closest('aside')!.getBoundingClientRect();
    const inside = (r: DOMRect) => r.top >= aside.top && r.bottom <= aside.bottom && r.width > 0;
    const cancel = [...el.parentElement!.querySelectorAll('button')].find((b) => b.textContent === 'Cancel')!;
    return {
      scrolled: el.closest('aside')!.scrollTop,
      fromTop: el.getBoundingClientRect().top - aside.top,
      barShown: inside(el.getBoundingClientRect()),
      cancelShown: inside(cancel.getBoundingClientRect()),
    };
  });
  expect(place.scrolled).toBeGreaterThan(0);
  expect(place).toMatchObject({ barShown: true, cancelShown: true });
  expect(place.fromTop).toBeLessThan(80);
  await expect(bar).toHaveCount(0, { timeout: 90_000 }); // done (or cancelled): the bar goes

  // Weight Paint mode puts its brush first, in sight without scrolling.
  await page.getByRole('tab', { name: 'Weight Paint' }).click();
  await panel.evaluate((el) => (el.scrollTop = 0));
  await expect(page.getByRole('region', { name: 'Weight paint' })).toBeInViewport();
  const order = await panel.evaluate((el) => {
    const paint = el.querySelector('[aria-label="Weight paint"]')!.getBoundingClientRect().top;
    const rest = el.querySelector('fieldset')?.getBoundingClientRect().top ?? Infinity;
    return paint < rest;
  });
  expect(order).toBe(true);
});

test('a file with thousands of nodes opens and scrolls: the outliner draws only the rows in view', async ({ page }) => {
  test.setTimeout(120_000);
  await openEditor(page, EDITOR);
  const gltf = JSON.parse(asset('RiggedSimple/glTF/RiggedSimple.gltf').buffer.toString('utf8'));
  const extra = 5000;
  for (let i = 0; i < extra; i++) gltf.scenes[0].nodes.push(gltf.nodes.push({ name: `Extra_${i}` }) - 1);
  await page
    .getByLabel('Import', { exact: true })
    .setInputFiles([
      { name: 'ManyNodes.gltf', mimeType: 'model/gltf+json', buffer: Buffer.from(JSON.stringify(gltf)) },
      asset('RiggedSimple/glTF/RiggedSimple0.bin'),
    ]);
  await expect(page.getByRole('status').filter({ hasText: 'Opened ManyNodes' })).toBeVisible({ timeout: 60_000 });
  expect(await nodeCount(page)).toBeGreaterThan(extra);
  const tree = page.getByRole('tree', { name: 'Outliner' });
  expect(await tree.getByRole('treeitem').count()).toBeLessThan(200);
  await page.getByRole('navigation', { name: 'Outliner panel' }).evaluate((el) => (el.scrollTop = el.scrollHeight));
  await expect(tree.getByRole('treeitem', { name: `Extra_${extra - 1}`, exact: true })).toBeInViewport();
  // Selected from elsewhere, a row far from the view is scrolled to.
  await page.evaluate(() =>
    (window as unknown as { bonework: { store: { getState(): { select(b: string[]): void } } } }).bonework.store
      .getState()
      .select(['Extra_10']),
  );
  await expect(tree.getByRole('treeitem', { name: 'Extra_10', exact: true })).toBeInViewport();
});
