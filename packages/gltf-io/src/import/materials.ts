import type { Material as GltfMaterial, Texture } from '@gltf-transform/core';
import type { Image, Material } from '@bonework/skeleton';

/** The part of a glTF material the renderer draws with; the rest stays in the glTF-Transform Document. */
export function importMaterial(material: GltfMaterial, textureIndex: ReadonlyMap<Texture, number>): Material {
  const [r, g, b, a] = material.getBaseColorFactor();
  const texture = material.getBaseColorTexture();
  return {
    name: material.getName(),
    baseColorFactor: [r, g, b, a],
    baseColorTexture: texture ? (textureIndex.get(texture) ?? -1) : -1,
    doubleSided: material.getDoubleSided(),
  };
}

/** A glTF-Transform texture is an image with its MIME type; the model shares the bytes (read-only). */
export function importImage(texture: Texture): Image {
  return {
    name: texture.getName(),
    mimeType: texture.getMimeType(),
    data: plainBytes(texture.getImage()),
  };
}

/** glTF-Transform decodes data: URIs into Node Buffers; the model holds plain Uint8Arrays everywhere. */
function plainBytes(bytes: Uint8Array | null): Uint8Array {
  if (!bytes) return new Uint8Array(0);
  return bytes.constructor === Uint8Array ? bytes : new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength);
}
