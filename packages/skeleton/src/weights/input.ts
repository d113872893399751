// Checks on a bind's input, shared by every bind.
import { WeightsInputError } from './errors';
import type { BindInput } from './weights.types';

/** Throws a {@link WeightsInputError} for malformed input; returns the vertex count. */
export function checkBindInput(input: BindInput): number {
  const { positions, indices, bones } = input;
  if (bones.length === 0) throw new WeightsInputError('no-bones', 'a bind needs at least one bone');
  if (bones.length > 65536) throw new WeightsInputError('too-many-bones', `${bones.length} bones: joint indices are 16-bit`);
  if (positions.length % 3 !== 0) throw new WeightsInputError('bad-positions', 'positions length is not a multiple of 3');
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) throw new WeightsInputError('bad-positions', `vertex ${(i / 3) | 0} is not finite`);
  }
  const n = positions.length / 3;
  if (indices) {
    if (indices.length % 3 !== 0) throw new WeightsInputError('bad-indices', 'indices length is not a multiple of 3');
    for (let i = 0; i < indices.length; i++) {
      if (indices[i] >= n) throw new WeightsInputError('bad-indices', `index ${indices[i]} (at ${i}) is not below ${n}`);
    }
  }
  return n;
}
