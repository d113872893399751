// A `.gltf` export names its files after itself, never after the URIs the input used: those may climb out of
// the folder, name the output itself, or collide with another model's files in the same folder.
import type { Document } from '@gltf-transform/core';

/** Image file extensions by MIME type; any other type (a file may say anything) gets `.bin`. */
const IMAGE_EXTENSIONS: Readonly<Record<string, string>> = {
  'image/png': 'png',
  'image/jpeg': 'jpg',
  'image/webp': 'webp',
  'image/ktx2': 'ktx2',
  'image/avif': 'avif',
};

/** `<basename>.bin` (`<basename>_<i>.bin` for several buffers) and `<basename>_img<i>.<ext>` for images. */
export function nameFilesAfter(gltf: Document, basename: string): void {
  const buffers = gltf.getRoot().listBuffers();
  buffers.forEach((buffer, i) => buffer.setURI(buffers.length === 1 ? `${basename}.bin` : `${basename}_${i}.bin`));
  gltf
    .getRoot()
    .listTextures()
    .forEach((texture, i) => texture.setURI(`${basename}_img${i}.${IMAGE_EXTENSIONS[texture.getMimeType()] ?? 'bin'}`));
}
