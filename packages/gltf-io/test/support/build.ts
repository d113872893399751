// Small glTF files built in the test with glTF-Transform, for cases the sample models do not cover.
import { Accessor, Document, Primitive } from '@gltf-transform/core';
import { gltfIO } from '../../src/io';
import { dropUnusedBuffers } from '../../src/export/exportGltf';

export { Accessor, Document, Primitive };

/** A document with one buffer, handed to `fill`, written as GLB bytes. */
export async function buildGlb(fill: (doc: Document) => void): Promise<Uint8Array> {
  const doc = new Document();
  doc.createBuffer();
  fill(doc);
  dropUnusedBuffers(doc);
  return gltfIO().writeBinary(doc);
}

export function accessor(
  doc: Document,
  type: 'SCALAR' | 'VEC2' | 'VEC3' | 'VEC4' | 'MAT4',
  array: Accessor['getArray'] extends () => infer A ? NonNullable<A> : never,
) {
  return doc.createAccessor().setType(type).setArray(array).setBuffer(doc.getRoot().listBuffers()[0]);
}

/** A triangle, in three vertices. */
export function triangle(doc: Document): Primitive {
  return doc
    .createPrimitive()
    .setAttribute('POSITION', accessor(doc, 'VEC3', new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0])));
}
