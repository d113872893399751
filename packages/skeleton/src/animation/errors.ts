// Typed errors of the animation module: callers branch on `code`, never on message text.

export type AnimationErrorCode =
  | 'unknown-path' // path is not translation, rotation, scale or weights
  | 'unknown-interpolation' // interpolation is not STEP, LINEAR or CUBICSPLINE
  | 'empty-track' // a track has no keys
  | 'times-not-increasing' // key times must be strictly increasing (and finite)
  | 'bad-value-count' // values.length does not match components × keys (× 3 for CUBICSPLINE)
  | 'bad-value' // a value is NaN or infinite
  | 'bad-compact' // the compact per-bone form is malformed
  | 'layout-mismatch'; // a binding is used with a pose of another skeleton layout

/** An invalid track or clip; `track` is the index of the offending track (-1 when not about one track). */
export class AnimationError extends Error {
  override readonly name = 'AnimationError';
  constructor(
    readonly code: AnimationErrorCode,
    message: string,
    readonly track: number = -1,
  ) {
    super(message);
  }
}
