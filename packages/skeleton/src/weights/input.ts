// Checks on a bind's input, shared by every bind.
import { WeightsInputError } from './errors';
import type { BindInput } from './weights.types';

export interface PreparedBindInput {
  readonly input: BindInput;
  readonly vertexCount: number;
  /** Vertices whose position was not finite: moved to the centre of the others, without triangles. */
  readonly invalidVertices: number;
}

/**
 * Checks a bind's input and returns it ready to bind. What no bind can mean (no bones, ragged arrays,
 * indices out of range) throws a {@link WeightsInputError}. A vertex whose position is not finite (NaN
 * from a broken exporter) does not fail the bind: it moves to the centre of the finite vertices and its
 * triangles are left out, so it takes the bone nearest to the middle of the mesh and poisons nothing.
 */
export function prepareBindInput(input: BindInput): PreparedBindInput {
  const vertexCount = checkBindInput(input);
  const { positions } = input;
  const invalid: number[] = [];
  for (let v = 0; v < vertexCount; v++) {
    const o = 3 * v;
    if (!(Number.isFinite(positions[o]) && Number.isFinite(positions[o + 1]) && Number.isFinite(positions[o + 2])))
      invalid.push(v);
  }
  if (invalid.length === 0) return { input, vertexCount, invalidVertices: 0 };

  const isInvalid = new Uint8Array(vertexCount);
  for (const v of invalid) isInvalid[v] = 1;
  const centre = [0, 0, 0];
  const finiteCount = vertexCount - invalid.length;
  for (let v = 0; v < vertexCount; v++) {
    if (isInvalid[v]) continue;
    for (let k = 0; k < 3; k++) centre[k] += positions[3 * v + k] / finiteCount;
  }
  const fixed = positions.slice();
  for (const v of invalid) fixed.set(finiteCount > 0 ? centre : [0, 0, 0], 3 * v);
  const corners = input.indices ?? Uint32Array.from({ length: vertexCount - (vertexCount % 3) }, (_, i) => i);
  const kept: number[] = [];
  for (let t = 0; t + 2 < corners.length; t += 3) {
    if (!isInvalid[corners[t]] && !isInvalid[corners[t + 1]] && !isInvalid[corners[t + 2]])
      kept.push(corners[t], corners[t + 1], corners[t + 2]);
  }
  return {
    input: { ...input, positions: fixed, indices: Uint32Array.from(kept) },
    vertexCount,
    invalidVertices: invalid.length,
  };
}

/** Throws a {@link WeightsInputError} for input no bind can mean; returns the vertex count. */
function checkBindInput(input: BindInput): number {
  const { positions, indices, bones } = input;
  if (bones.length === 0) throw new WeightsInputError('no-bones', 'a bind needs at least one bone');
  if (bones.length > 65536)
    throw new WeightsInputError('too-many-bones', `${bones.length} bones: joint indices are 16-bit`);
  if (positions.length % 3 !== 0)
    throw new WeightsInputError('bad-positions', 'positions length is not a multiple of 3');
  const n = positions.length / 3;
  if (indices) {
    if (indices.length % 3 !== 0) throw new WeightsInputError('bad-indices', 'indices length is not a multiple of 3');
    for (let i = 0; i < indices.length; i++) {
      if (indices[i] >= n)
        throw new WeightsInputError('bad-indices', `index ${indices[i]} (at ${i}) is not below ${n}`);
    }
  }
  return n;
}
