// Writes the starter clip libraries the editor ships (public/clips/humanoid.json and quadruped.json), keyed
// by the project on the templates (packages/skeleton/src/library). CC0: made here from nothing but that code.
//
//   npx tsx scripts/make-clip-library.ts
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { clipLibraryText, LIBRARY_KINDS } from './clipLibrary';

mkdirSync(fileURLToPath(new URL('../public/clips/', import.meta.url)), { recursive: true });
for (const kind of LIBRARY_KINDS) {
  const out = fileURLToPath(new URL(`../public/clips/${kind}.json`, import.meta.url));
  const text = clipLibraryText(kind);
  writeFileSync(out, text);
  console.log(`wrote ${out}: ${(text.length / 1024).toFixed(0)} KiB`);
}
