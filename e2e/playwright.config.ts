import { defineConfig } from '@playwright/test';
import { existsSync } from 'node:fs';

// Debian's Chromium where it is installed (CI and these machines may not download browsers);
// otherwise the browser of a normal Playwright install. BONEWORK_CHROMIUM overrides both.
const systemChromium = process.env.BONEWORK_CHROMIUM ?? '/usr/bin/chromium';
const executablePath = existsSync(systemChromium) ? systemChromium : undefined;

// BONEWORK_E2E_PORT moves all three servers (e.g. to run a second checkout's tests beside a dev server).
const portBase = Number(process.env.BONEWORK_E2E_PORT ?? 5183);
export const EDITOR_PORT = portBase;
export const HARNESS_PORT = portBase + 1;
/** The built app (`npm run build` → dist/) served by a plain static server under a sub-path. */
export const STATIC_PORT = portBase + 2;
export const STATIC_BASE = '/some/sub/path/';

export default defineConfig({
  testDir: './tests',
  timeout: 120_000,
  expect: { timeout: 30_000 },
  fullyParallel: false,
  workers: 1,
  retries: 0,
  reporter: [['list']],
  use: {
    browserName: 'chromium',
    // The built app's service worker would answer requests that tests route or count: only the offline spec
    // lets it run.
    serviceWorkers: 'block',
    viewport: { width: 1280, height: 800 },
    launchOptions: {
      executablePath,
      args: [
        '--no-sandbox',
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
      ],
    },
  },
  webServer: [
    {
      command: `npx vite --port ${EDITOR_PORT} --strictPort --bypass-lock`,
      cwd: '..',
      port: EDITOR_PORT,
      reuseExistingServer: !process.env.CI,
      timeout: 120_000,
    },
    {
      command: `npx vite --config e2e/harness/vite.config.ts --port ${HARNESS_PORT} --strictPort --bypass-lock`,
      cwd: '..',
      port: HARNESS_PORT,
      reuseExistingServer: !process.env.CI,
      timeout: 120_000,
    },
    {
      command: `node scripts/serve-static.mjs ${process.env.BONEWORK_DIST ?? 'dist'} --base ${STATIC_BASE} --port ${STATIC_PORT}`,
      cwd: '..',
      url: `http://127.0.0.1:${STATIC_PORT}${STATIC_BASE}`,
      reuseExistingServer: !process.env.CI,
      timeout: 30_000,
    },
  ],
});
