// The starter clip libraries: clips keyed by the project on the humanoid and quadruped templates, and their file.
export { humanoidClips, librarySkeleton, LIBRARY_HEIGHT } from './humanoidClips';
export { quadrupedClips, quadrupedLibrarySkeleton, QUADRUPED_FEET, QUADRUPED_LIBRARY_LENGTH } from './quadrupedClips';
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
