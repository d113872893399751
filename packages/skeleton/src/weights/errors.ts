// Typed errors of the weights module: callers branch on the class or on `code`, never on message text.

/** A bind stopped because its cancel signal was set. Nothing was written. */
export class CancelledError extends Error {
  override readonly name = 'CancelledError';
  readonly code = 'cancelled';
  constructor(
    /** Bones fully solved before the stop. */
    readonly bonesDone: number,
  ) {
    super(`automatic weights cancelled after ${bonesDone} bone(s)`);
  }
}

export type WeightsInputErrorCode =
  | 'no-bones' // a bind needs at least one bone segment
  | 'too-many-bones' // joint indices are 16-bit
  | 'bad-positions' // positions length is not a multiple of 3 (a coordinate that is not finite is repaired, not refused)
  | 'bad-indices' // an index is not below the vertex count, or the length is not a multiple of 3
  | 'bad-weights' // a weight transfer's source weights are not one set per source vertex
  | 'no-surface'; // a weight transfer's source has no triangle to take weights from

/** The input of a bind is malformed (a programming error, not a property of the mesh). */
export class WeightsInputError extends Error {
  override readonly name = 'WeightsInputError';
  constructor(
    readonly code: WeightsInputErrorCode,
    message: string,
  ) {
    super(message);
  }
}
