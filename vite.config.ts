import { defineConfig } from 'vitest/config';
import react from '@vitejs/plugin-react';
import { fileURLToPath } from 'node:url';

const here = (path: string) => fileURLToPath(new URL(path, import.meta.url));

// One config for the editor app (dev server and static build) and for the unit tests.
export default defineConfig({
  root: here('apps/editor'),
  publicDir: here('public'),
  // Relative asset paths: the built folder works when served from any sub-path.
  base: './',
  plugins: [react()],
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
