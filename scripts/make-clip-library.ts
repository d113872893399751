// Writes the starter clip library the editor ships (public/clips/humanoid.json), keyed by the project on the
// humanoid template (packages/skeleton/src/library). CC0: made here from nothing but that code.
//
//   npx tsx scripts/make-clip-library.ts
//
// The keys are thinned within 0.05° and 0.1 mm of the baked ones (simplifyClip), their values rounded to 6 decimals.
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { clipLibraryToJson, humanoidClips, librarySkeleton, simplifyClip } from '@bonework/skeleton';

const out = fileURLToPath(new URL('../public/clips/humanoid.json', import.meta.url));
const clips = humanoidClips().map(
  (clip) => simplifyClip(clip, { tolerance: { rotation: 0.05, translation: 1e-4 } }).clip,
);
const file = clipLibraryToJson({
  name: 'Bonework starter clips (humanoid)',
  license: 'CC0-1.0',
  skeleton: librarySkeleton(),
  clips,
});
// Key values to 6 decimals (a hundredth of what the clips are held to); times stay exact (float32 as written).
for (const clip of file.clips)
  for (const track of clip.tracks) track.values = track.values.map((v) => Math.round(v * 1e6) / 1e6);
const text = JSON.stringify(file);
mkdirSync(fileURLToPath(new URL('../public/clips/', import.meta.url)), { recursive: true });
writeFileSync(out, text + '\n');
console.log(`wrote ${out}: ${clips.length} clips, ${(text.length / 1024).toFixed(0)} KiB`);
