// Writes the starter clip library the editor ships (public/clips/humanoid.json), keyed by the project on the
// humanoid template (packages/skeleton/src/library). CC0: made here from nothing but that code.
//
//   npx tsx scripts/make-clip-library.ts
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { clipLibraryText } from './clipLibrary';

const out = fileURLToPath(new URL('../public/clips/humanoid.json', import.meta.url));
const text = clipLibraryText();
mkdirSync(fileURLToPath(new URL('../public/clips/', import.meta.url)), { recursive: true });
writeFileSync(out, text);
console.log(`wrote ${out}: ${(text.length / 1024).toFixed(0)} KiB`);
