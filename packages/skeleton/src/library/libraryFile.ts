// The clip library as shipped (public/clips/humanoid.json): the skeleton the clips were keyed on and the
// clips, each in the clip file format (serialize/clip.ts), with the licence. The editor fetches it on demand
// and retargets a clip from that skeleton onto the user's rig, as it does any other file's clips.
import { clipFromJson, clipToJson, type ClipFile } from '../serialize/clip';
import { skeletonFromJson, skeletonToJson, type SkeletonFile } from '../serialize/skeleton';
import { at, fail, member, parseJson, readArray, readHeader, readString } from '../serialize/json';
import type { Clip } from '../animation/clip.types';
import type { Skeleton } from '../rig/skeleton.types';

export const CLIP_LIBRARY_FORMAT = 'bonework.clip-library';
export const CLIP_LIBRARY_VERSION = 1;

export interface ClipLibrary {
  readonly name: string;
  readonly license: string;
  readonly skeleton: Skeleton;
  readonly clips: readonly Clip[];
}

export interface ClipLibraryFile {
  format: typeof CLIP_LIBRARY_FORMAT;
  version: typeof CLIP_LIBRARY_VERSION;
  name: string;
  license: string;
  skeleton: SkeletonFile;
  clips: ClipFile[];
}

export function clipLibraryToJson(library: ClipLibrary): ClipLibraryFile {
  return {
    format: CLIP_LIBRARY_FORMAT,
    version: CLIP_LIBRARY_VERSION,
    name: library.name,
    license: library.license,
    skeleton: skeletonToJson(library.skeleton),
    clips: library.clips.map(clipToJson),
  };
}

/** Reads a library; a bad file throws naming the part (clips[3].tracks[2].times …). */
export function clipLibraryFromJson(value: unknown): ClipLibrary {
  const file = readHeader(value, CLIP_LIBRARY_FORMAT, CLIP_LIBRARY_VERSION);
  const skeleton = skeletonFromJson(member(file, 'skeleton', ''));
  const bones = new Set(skeleton.bones.map((b) => b.name));
  const clips = readArray(member(file, 'clips', ''), 'clips').map((c, i) => {
    const clip = clipFromJson(c);
    clip.tracks.forEach((t, k) => {
      if (!bones.has(t.target)) fail(at(at(at('clips', i), 'tracks'), k), `no bone "${t.target}" in the skeleton`);
    });
    return clip;
  });
  return {
    name: readString(member(file, 'name', ''), 'name'),
    license: readString(member(file, 'license', ''), 'license'),
    skeleton,
    clips,
  };
}

export function parseClipLibrary(text: string): ClipLibrary {
  return clipLibraryFromJson(parseJson(text));
}
