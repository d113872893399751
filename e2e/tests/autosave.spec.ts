// Autosave never loses work silently (issue 13 §2), on the built app: a second tab, a damaged session in storage,
// storage full, and the browser killed right after an edit.
import { test, expect, chromium, type Page } from '@playwright/test';
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';
import { RECORD_VERSION } from '../../apps/editor/src/files/sessionRecord';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;

const flush = (page: Page) =>
  page.evaluate(() => (window as unknown as { bonework: { flushAutosave(): Promise<void> } }).bonework.flushAutosave());

async function rename(page: Page, from: string, to: string): Promise<void> {
  await page.getByRole('treeitem', { name: from }).dblclick();
  const field = page.getByRole('textbox', { name: 'New name' });
  await field.fill(to);
  await field.press('Enter');
  await expect(page.getByRole('treeitem', { name: to })).toBeVisible();
}

/** Runs `change` on the stored records in the page's IndexedDB ('bonework' / 'session'); returns the keys after. */
async function storage(page: Page, change: string | null = null): Promise<{ keys: string[]; document: unknown }> {
  return page.evaluate(async (change) => {
    const db = await new Promise<IDBDatabase>((resolve, reject) => {
      const request = indexedDB.open('bonework');
      request.onsuccess = () => resolve(request.result);
      request.onerror = () => reject(request.error ?? new Error('IndexedDB failed'));
    });
    const run = <T>(mode: IDBTransactionMode, f: (s: IDBObjectStore) => IDBRequest<T>) =>
      new Promise<T>((resolve, reject) => {
        const request = f(db.transaction('session', mode).objectStore('session'));
        request.onsuccess = () => resolve(request.result);
        request.onerror = () => reject(request.error ?? new Error('IndexedDB failed'));
      });
    const doc = await run<any>('readonly', (s) => s.get('document'));
    if (change) {
      const damaged =
        change === 'string'
          ? 'not a session'
          : change === 'future version'
            ? { ...doc, version: doc.version + 1 }
            : change === 'edit: null'
              ? { ...doc, edit: null }
              : (() => {
                  doc.edit.rig.skeleton.bones[3].parent = 99; // 'bad parent'
                  return doc;
                })();
      await run('readwrite', (s) => s.put(damaged, 'document'));
    }
    const keys = (await run('readonly', (s) => s.getAllKeys())) as string[];
    const document = await run('readonly', (s) => s.get('document'));
    db.close();
    return { keys, document: JSON.parse(JSON.stringify(document ?? null)) };
  }, change);
}

test('a second tab says another tab edits, takes over on request, and no tab overwrites the other unknowingly', async ({
  context,
}) => {
  const first = await context.newPage();
  await openEditor(first, APP);
  await rename(first, 'b_Tail01_012', 'Tail_First');
  await flush(first);

  const second = await context.newPage();
  await second.goto(APP);
  const elsewhere = second.getByRole('alertdialog', { name: 'Bonework is open in another tab' });
  await expect(elsewhere).toBeVisible();
  await expect(second.locator('.statusbar')).toContainText('Not autosaved here: another tab is editing');
  await expect(first.locator('.statusbar')).toContainText('Autosaved at');

  // An edit in the first tab not yet written (the autosave waits for a pause) is written before it hands over.
  await rename(first, 'b_Tail02_013', 'Tail_Late');
  await elsewhere.getByRole('button', { name: 'Edit here instead' }).click();
  await expect(elsewhere).toHaveCount(0);
  await expect(second.getByRole('treeitem', { name: 'Tail_Late' })).toBeVisible();
  await expect(second.getByRole('treeitem', { name: 'Tail_First' })).toBeVisible();
  await expect(second.locator('.statusbar')).toContainText('Restored from autosave');

  const moved = first.getByRole('alertdialog', { name: 'Bonework is now editing in another tab' });
  await expect(moved).toBeVisible();
  await expect(first.locator('.statusbar')).toContainText('Not autosaved here: another tab is editing');
  // The first tab cannot edit meanwhile: its shortcuts do nothing (Shift+A would add a bone).
  const before = (await first.locator('.statusbar').textContent())!;
  await first.keyboard.press('Shift+a');
  await first.keyboard.press('Control+z');
  await expect(first.locator('.statusbar')).toHaveText(before);

  // The second tab edits and saves; taking over back in the first shows that, not the first tab's older state.
  await rename(second, 'Tail_Late', 'Tail_Second');
  await flush(second);
  expect(JSON.stringify((await storage(second)).document)).toContain('Tail_Second');
  await moved.getByRole('button', { name: 'Edit here instead' }).click();
  await expect(first.getByRole('treeitem', { name: 'Tail_Second' })).toBeVisible();
  await expect(second.getByRole('alertdialog', { name: 'Bonework is now editing in another tab' })).toBeVisible();
  await rename(first, 'Tail_Second', 'Tail_Third');
  await flush(first);
  // The second tab, no longer editing, never wrote over it.
  await second.waitForTimeout(1000);
  expect(JSON.stringify((await storage(first)).document)).toContain('Tail_Third');
});

for (const [damage, problem] of [
  ['bad parent', /edit\.rig\.skeleton\.bones\[3\]\.parent: expected an integer in -1\.\.2, got number 99/],
  ['edit: null', /edit: expected an object, got null/],
  ['string', /not a Bonework session: the record is a string \("not a session"\)/],
  [
    'future version',
    new RegExp(
      `version: written by a newer Bonework \\(session version ${RECORD_VERSION + 1}; this one reads up to ${RECORD_VERSION}\\)`,
    ),
  ],
] as const) {
  test(`a stored session with ${damage} is set aside: the app starts with the sample, says why and offers it for download`, async ({
    page,
  }) => {
    await openEditor(page, APP);
    await rename(page, 'b_Tail01_012', 'Tail_Damaged');
    await flush(page);
    await storage(page, damage);
    await page.reload();
    await page.waitForFunction(() => 'bonework' in window);

    const alert = page.getByRole('alert', { name: 'Autosaved session set aside' });
    await expect(alert).toContainText('The autosaved session could not be restored');
    await expect(alert).toContainText(problem);
    await expect(alert).toContainText('It was set aside, not overwritten');
    // The app started, with the sample.
    await expect(page.getByRole('treeitem', { name: 'b_Tail01_012' })).toBeVisible();
    await expect(page.getByRole('application', { name: 'Viewport' })).toHaveAttribute('data-frames', /^[1-9]/);

    // The damaged session downloads as it was stored.
    const download = page.waitForEvent('download');
    await alert.getByRole('button', { name: 'Download damaged session' }).click();
    const file = await download;
    expect(file.suggestedFilename()).toMatch(/^bonework-autosave-set-aside-.*\.json$/);
    const saved = JSON.parse(readFileSync(await file.path(), 'utf8'));
    expect(saved.problem).toMatch(problem);
    const text = JSON.stringify(saved.records.document);
    if (damage === 'string') expect(saved.records.document).toBe('not a session');
    else if (damage === 'edit: null')
      expect(saved.records.document).toMatchObject({ version: RECORD_VERSION, edit: null });
    else expect(text).toContain('Tail_Damaged');
    if (damage === 'bad parent') expect(saved.records.document.edit.rig.skeleton.bones[3].parent).toBe(99);
    expect(saved.records.files.origin.files[0].name).toBe('Fox.glb');

    // The next edits are autosaved beside it: the damaged session is kept, not overwritten.
    await rename(page, 'b_Tail01_012', 'Tail_After');
    await flush(page);
    const after = await storage(page);
    expect(after.keys.filter((k) => k.startsWith('aside:'))).toHaveLength(1);
    expect(JSON.stringify(after.document)).toContain('Tail_After');
    await alert.getByRole('button', { name: 'Dismiss' }).click();
    await expect(alert).toHaveCount(0);

    // A reload restores the new session, without a word about the damaged one.
    await page.reload();
    await page.waitForFunction(() => 'bonework' in window);
    await expect(page.getByRole('treeitem', { name: 'Tail_After' })).toBeVisible();
    await expect(page.getByRole('alert', { name: 'Autosaved session set aside' })).toHaveCount(0);
  });
}

test('storage full is an alert that says what to do, and the autosave retries until the space is back', async ({
  page,
}) => {
  // The browser refuses every write while window.storageFull is set, as a full quota does.
  await page.addInitScript(() => {
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['put']>) {
      if ((window as unknown as { storageFull?: boolean }).storageFull)
        throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      return put.apply(this, args);
    };
  });
  await openEditor(page, APP);
  await flush(page);
  await page.evaluate(() => ((window as unknown as { storageFull: boolean }).storageFull = true));
  await rename(page, 'b_Tail01_012', 'Tail_Full');
  await flush(page);

  const alert = page.getByRole('alert', { name: 'Autosave problem' });
  await expect(alert).toContainText("the browser's storage for this site is full");
  await expect(alert).toContainText('Export now to keep your work, and free space');
  await expect(alert.getByRole('button', { name: 'Export GLB now' })).toBeVisible();
  await expect(page.locator('.statusbar')).toContainText('Autosave failed: storage full');
  expect(JSON.stringify((await storage(page)).document)).not.toContain('Tail_Full');

  // Space is back: without another edit, the retry writes the rename and the alert goes.
  await page.evaluate(() => ((window as unknown as { storageFull: boolean }).storageFull = false));
  await expect(alert).toHaveCount(0, { timeout: 15_000 });
  await expect(page.locator('.statusbar')).toContainText('Autosaved at');
  expect(JSON.stringify((await storage(page)).document)).toContain('Tail_Full');
  await page.reload();
  await page.waitForFunction(() => 'bonework' in window);
  await expect(page.getByRole('treeitem', { name: 'Tail_Full' })).toBeVisible();
});

/** SIGKILLs the browser this test launched on `profile` (found by its own user-data-dir, killed by its id). */
function killBrowserOf(profile: string): void {
  for (const pid of readdirSync('/proc').filter((p) => /^\d+$/.test(p))) {
    let args: string[];
    try {
      args = readFileSync(`/proc/${pid}/cmdline`, 'utf8').split('\0');
    } catch {
      continue;
    }
    if (args.includes(`--user-data-dir=${profile}`) && !args.some((a) => a.startsWith('--type='))) {
      process.kill(Number(pid), 'SIGKILL');
      return;
    }
  }
  throw new Error('the browser process was not found');
}

test('the browser killed at any moment after an edit restarts on a consistent session', async () => {
  test.setTimeout(300_000);
  const profile = mkdtempSync(join(tmpdir(), 'bonework-kill-'));
  const launch = () =>
    chromium.launchPersistentContext(profile, {
      executablePath: test.info().project.use.launchOptions?.executablePath,
      args: test.info().project.use.launchOptions?.args,
      viewport: { width: 1280, height: 800 },
    });
  try {
    let context = await launch();
    let page = context.pages()[0] ?? (await context.newPage());
    await openEditor(page, APP);
    await flush(page);
    for (const [i, delay] of [0, 150, 400, 900].entries()) {
      const name = `Tail_Kill${i}`;
      const from = i === 0 ? 'b_Tail01_012' : `Tail_Kill${i - 1}`;
      await rename(page, from, name);
      await page.waitForTimeout(delay);
      // SIGKILL: no pagehide, no unload, whatever the autosave was doing.
      killBrowserOf(profile);
      await context.close().catch(() => undefined);
      context = await launch();
      page = context.pages()[0] ?? (await context.newPage());
      await openEditor(page, APP);
      // The session is the one before the edit or the one after it, never a damaged one.
      await expect(page.getByRole('alert', { name: 'Autosaved session set aside' })).toHaveCount(0);
      const restored = page.getByRole('treeitem', { name: name });
      const previous = page.getByRole('treeitem', { name: from });
      await expect(restored.or(previous)).toBeVisible();
      if (await previous.isVisible()) await rename(page, from, name);
      await flush(page);
    }
    await context.close();
  } finally {
    rmSync(profile, { recursive: true, force: true });
  }
});
