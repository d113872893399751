// Offline use of the built app, served from a sub-path: after one visit it loads with the network off, opens a
// shipped sample, binds it with automatic weights (the bind worker from the cache) and exports.
import { test, expect } from '@playwright/test';
import { STATIC_BASE, STATIC_PORT } from '../playwright.config';
import { exportAs, openEditor, validate } from './editorHelpers';

test.use({ serviceWorkers: 'allow' });

const APP = `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`;

test('after one visit the app loads, opens a sample, binds and exports with the network off', async ({
  page,
  context,
}) => {
  await openEditor(page, APP);
  // The service worker has installed and precached the app and controls the page.
  await page.waitForFunction(async () => {
    const registration = await navigator.serviceWorker.ready;
    return registration.active?.state === 'activated' && navigator.serviceWorker.controller !== null;
  });
  const manifest = await page.evaluate(async () => {
    const link = document.querySelector<HTMLLinkElement>('link[rel="manifest"]');
    return link ? ((await (await fetch(link.href)).json()) as { name: string; start_url: string }) : null;
  });
  expect(manifest).toMatchObject({ name: 'Bonework', start_url: './' });

  // Offline for real: the same server's file, under a URL the cache does not hold, is reachable before and not after.
  const uncached = `${APP}models/Fox.LICENSE.md?offline-check`;
  const reachable = () =>
    page.evaluate(
      (url) =>
        fetch(url).then(
          (r) => r.ok,
          () => false,
        ),
      uncached,
    );
  expect(await reachable()).toBe(true);
  await context.setOffline(true);
  expect(await reachable()).toBe(false);
  await page.reload();
  await page.waitForFunction(() => 'bonework' in window);
  await expect(page.getByRole('application', { name: 'Viewport' })).toHaveAttribute('data-frames', /^[1-9]/);

  await page.getByLabel('Open sample').selectOption({ label: 'Unrigged sample' });
  await expect(page.getByRole('status').filter({ hasText: 'Opened unrigged-humanoid' })).toBeVisible();
  await page.getByLabel('Add template…').selectOption({ label: 'Humanoid' });
  await page.getByRole('button', { name: 'Automatic weights' }).click();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /Bind: automatic weights/, {
    timeout: 90_000,
  });
  await expect(page.getByRole('alert')).toHaveCount(0);

  const { bytes } = await exportAs(page, 'Export GLB');
  expect((await validate(bytes)).errors).toBe(0);
  await context.setOffline(false);
});
