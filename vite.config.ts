import { defineConfig } from 'vitest/config';
import react from '@vitejs/plugin-react';
import { VitePWA } from 'vite-plugin-pwa';
import { fileURLToPath } from 'node:url';

const here = (path: string) => fileURLToPath(new URL(path, import.meta.url));

// One config for the editor app (dev server and static build) and for the unit tests.
export default defineConfig({
  root: here('apps/editor'),
  publicDir: here('public'),
  // Relative asset paths: the built folder works when served from any sub-path.
  base: './',
  plugins: [
    react(),
    // Offline use (apps/editor/src/offline/): a Workbox service worker precaches everything the build writes —
    // the app, its on-demand chunks and workers, the sample models — and a new version waits for the user.
    VitePWA({
      registerType: 'prompt',
      injectRegister: false,
      includeManifestIcons: false,
      manifest: {
        name: 'Bonework',
        short_name: 'Bonework',
        description: 'A rigging studio in the browser: skeletons, automatic weights, weight painting, keys, glTF.',
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#3a3a40',
        theme_color: '#3a3a40',
        icons: [{ src: 'icon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' }],
      },
      workbox: {
        globPatterns: ['**/*.{html,js,css,wasm,glb,svg,png,md,json}'], // json: the clip library
        // The editor's chunk and the sample models are larger than Workbox's 2 MiB default allows for.
        maximumFileSizeToCacheInBytes: 16 * 2 ** 20,
        navigateFallback: 'index.html',
        cleanupOutdatedCaches: true,
        clientsClaim: true,
      },
    }),
  ],
  build: {
    // BONEWORK_DIST lets two test runs in one checkout build side by side without overwriting each other.
    outDir: process.env.BONEWORK_DIST ?? here('dist'),
    emptyOutDir: true,
  },
  worker: { format: 'es' },
  server: { fs: { allow: [here('.'), here('../shared')] } },
  test: {
    root: here('.'),
    include: ['packages/*/test/**/*.test.ts', 'apps/editor/test/**/*.test.{ts,tsx}'],
    environment: 'node',
    testTimeout: 60_000,
    hookTimeout: 60_000,
  },
});
