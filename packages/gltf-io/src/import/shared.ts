// Pieces both readers (glTF-Transform and direct) share.

/** 16 floats per matrix, column-major identity: what a skin without inverseBindMatrices means. */
export function identityMatrices(count: number): Float32Array {
  const out = new Float32Array(16 * count);
  for (let j = 0; j < count; j++) for (let k = 0; k < 4; k++) out[16 * j + 5 * k] = 1;
  return out;
}

/** Strips and fans as a triangle list, in the winding the glTF spec (3.7.2.1) defines for them. */
export function toTriangleList(indices: Uint32Array | null, vertexCount: number, mode: number): Uint32Array {
  const count = indices ? indices.length : vertexCount;
  const at = (i: number) => (indices ? indices[i] : i);
  const triangles = Math.max(count - 2, 0);
  const out = new Uint32Array(triangles * 3);
  for (let i = 0; i < triangles; i++) {
    if (mode === 6) out.set([at(i + 1), at(i + 2), at(0)], i * 3);
    else if (i % 2 === 0) out.set([at(i), at(i + 1), at(i + 2)], i * 3);
    else out.set([at(i), at(i + 2), at(i + 1)], i * 3);
  }
  return out;
}
