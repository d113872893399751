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

/** Records the name of every Web Worker the page starts (the import worker is named "import"). */
async function recordWorkers(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const started: string[] = [];
    (window as unknown as { startedWorkers: string[] }).startedWorkers = started;
    const Original = window.Worker;
    window.Worker = class extends Original {
      constructor(url: string | URL, options?: WorkerOptions) {
        super(url, options);
        started.push(options?.name ?? String(url));
      }
    };
  });
}

const startedWorkers = (page: Page) =>
  page.evaluate(() => (window as unknown as { startedWorkers: string[] }).startedWorkers.slice());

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
    await recordWorkers(page);
    await openEditor(page, APP);
    await expect(page.getByRole('status').filter({ hasText: 'Opened Fox' })).toBeVisible();
    const foxNodes = await nodeCount(page);
    const workersBefore = (await startedWorkers(page)).length;

    await page.getByLabel('Import', { exact: true }).setInputFiles(paths);
    const opened = page.getByRole('status').filter({ hasText: `Opened ${main.replace(/\.[^.]+$/, '')}` });
    const alert = page.getByRole('alert');
    await expect(opened.or(alert).first()).toBeVisible({ timeout: 150_000 });

    // The import ran in its worker, not on the page.
    expect((await startedWorkers(page)).slice(workersBefore)).toContain('import');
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
