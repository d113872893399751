// Typed errors of key editing: callers branch on `code`, never on message text.

export type KeyEditErrorCode =
  | 'bad-key-ref' // a (track, key) reference that the clip does not have
  | 'bad-value' // a key value of the wrong length for its track, or not finite
  | 'negative-time'; // a key would land before 0 s (glTF times are never negative)

export class KeyEditError extends Error {
  override readonly name = 'KeyEditError';
  constructor(
    readonly code: KeyEditErrorCode,
    message: string,
  ) {
    super(message);
  }
}
