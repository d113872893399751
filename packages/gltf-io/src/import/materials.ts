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
    name: texture.getName() || texture.getURI(),
    mimeType: texture.getMimeType(),
    data: texture.getImage() ?? new Uint8Array(0),
  };
}
