// Hostile and huge files (issue 13, section 3) opened in the built app: each one opens or gives a clear error,
// the import runs in a Web Worker, nothing throws on the page, and the page still answers afterwards. No timed
// asserts (the machine is noisy): the checks are structural.
import { expect, test, type Page } from '@playwright/test';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { HOSTILE_CASES } from '../../scripts/hostile/cases';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { nodeCount, openEditor } from './editorHelpers';

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;

/** Counts the messages the page posts to each Web Worker, by the worker's name (the import worker is "import"). */
async function recordWorkerMessages(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const posted: string[] = [];
    (window as unknown as { postedToWorkers: string[] }).postedToWorkers = posted;
    const Original = window.Worker;
    const names = new WeakMap<Worker, string>();
    window.Worker = class extends Original {
      constructor(url: string | URL, options?: WorkerOptions) {
        super(url, options);
        names.set(this, options?.name ?? String(url));
      }
    };
    const post = Original.prototype.postMessage as (...args: unknown[]) => void;
    Original.prototype.postMessage = function (this: Worker, ...args: unknown[]) {
      posted.push(names.get(this) ?? '');
      post.apply(this, args);
    } as Worker['postMessage'];
  });
}

const importRequests = (page: Page) =>
  page.evaluate(
    () => (window as unknown as { postedToWorkers: string[] }).postedToWorkers.filter((n) => n === 'import').length,
  );

for (const hostile of HOSTILE_CASES) {
  test(`${hostile.name}: opens or says what is wrong, off the main thread, and the page still answers`, async ({
    page,
  }, testInfo) => {
    test.setTimeout(180_000);
    // Files on disk: Playwright passes buffers over 50 MB only by path.
    const folder = testInfo.outputPath(hostile.name);
    mkdirSync(folder, { recursive: true });
    const paths = hostile.files().map((f) => {
      const path = join(folder, f.name);
      writeFileSync(path, f.bytes);
      return path;
    });
    const main = paths[0].replace(/^.*\//, '');
    const pageErrors: string[] = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    await recordWorkerMessages(page);
    await openEditor(page, APP);
    await expect(page.getByRole('status').filter({ hasText: 'Opened Fox' })).toBeVisible();
    const foxNodes = await nodeCount(page);
    const requestsBefore = await importRequests(page);

    await page.getByLabel('Import', { exact: true }).setInputFiles(paths);
    const opened = page.getByRole('status').filter({ hasText: `Opened ${main.replace(/\.[^.]+$/, '')}` });
    const alert = page.getByRole('alert');
    await expect(opened.or(alert).first()).toBeVisible({ timeout: 150_000 });

    // The import ran in its worker, not on the page.
    expect(await importRequests(page)).toBe(requestsBefore + 1);
    if (await alert.isVisible()) {
      await expect(alert).toContainText(main); // names the file, and gltf-io's message names the part
      expect(await nodeCount(page)).toBe(foxNodes); // the open document stays as it was
    } else {
      await expect(page.getByRole('progressbar', { name: 'Loading file' })).toHaveCount(0);
    }
    // The page answers: a script runs, a click opens a dialog, Escape closes it; nothing threw along the way.
    expect(await page.evaluate(() => 1 + 1)).toBe(2);
    await page.getByRole('button', { name: 'Shortcuts' }).click();
    const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
    await expect(help).toBeVisible();
    await page.keyboard.press('Escape');
    await expect(help).toHaveCount(0);
    await expect(page.getByRole('application', { name: 'Viewport' })).toHaveAttribute('data-frames', /^[1-9]/);
    expect(pageErrors).toEqual([]);
  });
}
