// Textures that will not draw: an image file the input did not give, or bytes that are not the image they
// claim to be. Neither refuses the model (its shape, skin and clips do not depend on them); each is a warning
// naming the image and the file, so the user knows which file to add or export again.
import type { Image } from '@bonework/skeleton';
import type { MissingImage } from '../read';

/** The first bytes of each core glTF image type (and WebP, EXT_texture_webp). */
const SIGNATURES: Readonly<Record<string, { readonly name: string; readonly test: (b: Uint8Array) => boolean }>> = {
  'image/png': { name: 'PNG', test: (b) => startsWith(b, [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]) },
  'image/jpeg': { name: 'JPEG', test: (b) => startsWith(b, [0xff, 0xd8, 0xff]) },
  'image/webp': {
    name: 'WebP',
    test: (b) => startsWith(b, [0x52, 0x49, 0x46, 0x46]) && startsWith(b.subarray(8), [0x57, 0x45, 0x42, 0x50]),
  },
};

export function imageWarnings(images: readonly Image[], missing: readonly MissingImage[]): string[] {
  const missingAt = new Map(missing.map((m) => [m.index, m.uri]));
  const warnings: string[] = [];
  images.forEach((image, i) => {
    const label = `images[${i}]${image.name ? ` "${image.name}"` : ''}`;
    const uri = missingAt.get(i);
    if (uri !== undefined) {
      warnings.push(
        `${label}: file "${uri}" is missing; the model is shown without this texture and exported without it`,
      );
      return;
    }
    const kind = SIGNATURES[image.mimeType];
    if (!kind || kind.test(image.data)) return;
    // The bytes themselves are never shown: the file may be anything, a secret included.
    const what = image.data.length === 0 ? 'the file is empty' : `${image.data.length} bytes without its signature`;
    warnings.push(`${label}: is not a ${kind.name} image (${what}); the model is shown without this texture`);
  });
  return warnings;
}

function startsWith(bytes: Uint8Array, prefix: readonly number[]): boolean {
  return bytes.length >= prefix.length && prefix.every((value, i) => bytes[i] === value);
}
