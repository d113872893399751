// The one error an FBX file that cannot be read gives: its code, and the part of the file it names.

export type FbxErrorCode =
  | 'bad-magic'
  | 'unsupported-version'
  | 'truncated'
  | 'bad-structure'
  | 'too-large'
  | 'bad-number'
  | 'no-skeleton'
  | 'unreadable';

/** An FBX file that cannot be read; `part` names where (header, node "Objects" at byte 1234, model "Hips" …). */
export class FbxError extends Error {
  override readonly name = 'FbxError';
  constructor(
    readonly code: FbxErrorCode,
    readonly part: string,
    message: string,
  ) {
    super(`FBX ${part}: ${message}`);
  }
}
