import { Accessor } from '@gltf-transform/core';

const { ComponentType } = Accessor;

/**
 * The accessor's elements as floats, a fresh copy the model owns. Normalized integers are dequantized as
 * glTF defines it (unsigned: c / max, signed: max(c / max, -1)); glTF-Transform has already densified sparse data.
 */
export function readFloats(accessor: Accessor): Float32Array {
  const array = accessor.getArray();
  if (!array) return new Float32Array(accessor.getCount() * accessor.getElementSize());
  if (array instanceof Float32Array) return array.slice();
  if (!accessor.getNormalized()) return new Float32Array(array);
  const scale = 1 / normalizedMax(accessor.getComponentType());
  const out = new Float32Array(array.length);
  for (let i = 0; i < array.length; i++) out[i] = Math.max(array[i] * scale, -1);
  return out;
}

/** Integer elements (indices, joints) widened to 32 bits. */
export function readUint32(accessor: Accessor): Uint32Array {
  const array = accessor.getArray();
  return array ? new Uint32Array(array) : new Uint32Array(accessor.getCount() * accessor.getElementSize());
}

function normalizedMax(componentType: number): number {
  switch (componentType) {
    case ComponentType.UNSIGNED_BYTE:
      return 255;
    case ComponentType.BYTE:
      return 127;
    case ComponentType.UNSIGNED_SHORT:
      return 65535;
    case ComponentType.SHORT:
      return 32767;
    case ComponentType.UNSIGNED_INT:
      return 4294967295;
    default:
      return 1;
  }
}
