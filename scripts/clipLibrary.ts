// The starter clip libraries as the editor ships them (public/clips/humanoid.json and quadruped.json), made
// from the templates (packages/skeleton/src/library): the script writes them, a test checks each committed
// file is what this makes. The keys are thinned within 0.05° and 0.1 mm of the baked ones (simplifyClip),
// their values rounded to 6 decimals.
import {
  clipLibraryToJson,
  humanoidClips,
  librarySkeleton,
  quadrupedClips,
  quadrupedLibrarySkeleton,
  simplifyClip,
} from '@bonework/skeleton';

export type LibraryKind = 'humanoid' | 'quadruped';

export const LIBRARY_KINDS: readonly LibraryKind[] = ['humanoid', 'quadruped'];

export function clipLibraryText(kind: LibraryKind = 'humanoid'): string {
  const clips = (kind === 'humanoid' ? humanoidClips() : quadrupedClips()).map(
    (clip) => simplifyClip(clip, { tolerance: { rotation: 0.05, translation: 1e-4 } }).clip,
  );
  const file = clipLibraryToJson({
    name: `Bonework starter clips (${kind})`,
    license: 'CC0-1.0',
    skeleton: kind === 'humanoid' ? librarySkeleton() : quadrupedLibrarySkeleton(),
    clips,
  });
  // Key values to 6 decimals (a hundredth of what the clips are held to); times stay exact (float32 as written).
  for (const clip of file.clips)
    for (const track of clip.tracks) track.values = track.values.map((v) => Math.round(v * 1e6) / 1e6);
  return JSON.stringify(file) + '\n';
}
