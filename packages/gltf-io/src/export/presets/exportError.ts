/**
 * A document that cannot be exported as asked: the one-line message names the part (a bone, a skin, a clip, a
 * mesh) and what is wrong or missing. Thrown before anything is written, so no file is ever half right.
 */
export type ExportErrorCode =
  /** A rest transform, inverse bind matrix or key value is NaN or infinite. */
  | 'not-finite'
  /** A skin lists no joints (glTF requires at least one). */
  | 'empty-skin'
  /** Two bones would be written under one name where the preset needs unique names. */
  | 'name-clash'
  /** A VRM avatar lacks humanoid bones VRM 1.0 requires. */
  | 'vrm-missing-bones'
  /** A VRM avatar of a rig that stands on four legs: VRM 1.0 avatars are humanoids. */
  | 'vrm-not-humanoid'
  /** A VRM humanoid bone map that breaks the spec's rules (a bone used twice, a child above its parent). */
  | 'vrm-bad-humanoid'
  /** A marked spring chain names a bone the VRM file does not have. */
  | 'vrm-bad-spring'
  /** Limiting the influences would change the deformation by more than the preset's tolerance. */
  | 'influence-loss'
  /** An option the preset does not take (an unknown preset or bone naming). */
  | 'bad-option';

export class ExportError extends Error {
  override readonly name = 'ExportError';
  constructor(
    readonly code: ExportErrorCode,
    /** The part, e.g. `bone "Hips"`, `skin "Armature"`, `clip "Walk"`; empty for the whole document. */
    readonly part: string,
    detail: string,
  ) {
    super(part ? `${part}: ${detail}` : detail);
  }
}

export function isExportError(error: unknown): error is ExportError {
  return error instanceof ExportError;
}
