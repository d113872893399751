// The starter clip library as the editor ships it (public/clips/humanoid.json), made from the humanoid template
// (packages/skeleton/src/library): the script writes it, a test checks the committed file is what this makes.
// The keys are thinned within 0.05° and 0.1 mm of the baked ones (simplifyClip), their values rounded to 6 decimals.
import { clipLibraryToJson, humanoidClips, librarySkeleton, simplifyClip } from '@bonework/skeleton';

export function clipLibraryText(): string {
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
  return JSON.stringify(file) + '\n';
}
