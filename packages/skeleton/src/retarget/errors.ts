// Typed errors of retargeting: callers branch on `code`; `bone` names the bone concerned, if any.
export type RetargetErrorCode =
  | 'unknown-bone' // a bone map names a bone the skeleton does not have
  | 'bad-map' // a bone map that is not an object of bone names, or maps two bones onto one
  | 'unmappable' // too few bones in common to move the target at all
  | 'empty-clip'; // the clip animates none of the mapped source bones

export class RetargetError extends Error {
  override readonly name = 'RetargetError';
  constructor(
    readonly code: RetargetErrorCode,
    message: string,
    readonly bone: string | null = null,
  ) {
    super(message);
  }
}
