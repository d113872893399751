// The starter clip library: clips keyed by the project on the humanoid template, and their file.
export { humanoidClips, librarySkeleton, LIBRARY_HEIGHT } from './humanoidClips';
export { LIBRARY_FPS } from './libraryRig';
export {
  clipLibraryFromJson,
  clipLibraryToJson,
  parseClipLibrary,
  CLIP_LIBRARY_FORMAT,
  CLIP_LIBRARY_VERSION,
  type ClipLibrary,
  type ClipLibraryFile,
} from './libraryFile';
