import { defineConfig } from 'vite';
import { readFile } from 'node:fs/promises';
import { join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = (path: string) => fileURLToPath(new URL(path, import.meta.url));

// Test pages that drive the packages directly in a real browser (no editor UI).
// Sample models are served from ../shared/assets/gltf under /assets/.
export default defineConfig({
  root: here('.'),
  publicDir: false,
  server: { fs: { allow: [here('../..'), here('../../../shared')] } },
  plugins: [
    {
      name: 'serve-shared-assets',
      configureServer(server) {
        const assets = here('../../../shared/assets/gltf');
        server.middlewares.use('/assets', (req, res, next) => {
          const path = normalize(decodeURIComponent((req.url ?? '/').split('?')[0]));
          if (path.includes('..')) return next();
          readFile(join(assets, path)).then(
            (bytes) => {
              res.setHeader('Content-Type', 'application/octet-stream');
              res.end(bytes);
            },
            () => next(),
          );
        });
      },
    },
  ],
});
