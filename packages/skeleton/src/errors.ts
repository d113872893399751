// Typed errors of @bonework/skeleton: callers branch on `code` (or on `path` for files), never on message text.

export type SkeletonErrorCode =
  | 'duplicate-name' // two bones would share a name
  | 'empty-name' // a bone name must be a non-empty string
  | 'unknown-bone' // the named bone does not exist
  | 'unknown-parent' // the named parent does not exist
  | 'cycle' // the edit would make a bone its own ancestor
  | 'singular-rest'; // a zero-scale rest transform cannot be inverted (reparenting under it)

/** A skeleton edit or look-up that cannot be done; `bone` names the bone concerned. */
export class SkeletonError extends Error {
  override readonly name = 'SkeletonError';
  constructor(
    readonly code: SkeletonErrorCode,
    message: string,
    readonly bone: string | null = null,
  ) {
    super(message);
  }
}

export type SkinWeightsErrorCode =
  | 'nan' // a weight is NaN or infinite
  | 'negative' // a weight is below zero
  | 'all-zero' // every weight of a vertex is zero
  | 'index-out-of-range' // a joint index is not below the skin's joint count
  | 'bad-length'; // joints/weights arrays do not match vertexCount * influences

/** Invalid per-vertex skin data; `vertex` is the first offending vertex (-1 for whole-array problems). */
export class SkinWeightsError extends Error {
  override readonly name = 'SkinWeightsError';
  constructor(
    readonly code: SkinWeightsErrorCode,
    message: string,
    readonly vertex: number,
  ) {
    super(message);
  }
}

/** A skin names a joint that the skeleton does not have. */
export class SkinBindError extends Error {
  override readonly name = 'SkinBindError';
  readonly code = 'missing-joint';
  constructor(
    readonly skin: string,
    readonly joint: string,
  ) {
    super(`skin "${skin}": joint "${joint}" is not a bone of the skeleton`);
  }
}

/** A malformed file; `path` names the field, e.g. `bones[3].rest.rotation`. */
export class SerializeError extends Error {
  override readonly name = 'SerializeError';
  constructor(
    readonly path: string,
    readonly problem: string,
  ) {
    super(path ? `${path}: ${problem}` : problem);
  }
}
