// Errors of IK chain creation (solving never throws: bad targets leave the pose as it was).
import type { SkeletonLayout } from '../rig/layout';

export type IkErrorCode =
  | 'unknown-bone' // the tip is not a bone of the layout
  | 'chain-too-long' // the tip has fewer ancestors than the chain needs
  | 'bad-option'; // a length, limit or axis is not a finite number of the right kind

/** An IK chain that cannot be built; `bone` names the tip. */
export class IkError extends Error {
  override readonly name = 'IkError';
  constructor(
    readonly code: IkErrorCode,
    message: string,
    readonly bone: string | null = null,
  ) {
    super(message);
  }
}

/** The `length` bones above `tip`, root first (the bones a chain turns; the tip's joint is the effector). */
export function chainBones(layout: SkeletonLayout, tip: number, length: number): Int32Array {
  if (!Number.isInteger(tip) || tip < 0 || tip >= layout.count)
    throw new IkError('unknown-bone', `IK tip ${tip} is not a bone of this skeleton`);
  const name = layout.names[tip];
  if (!Number.isInteger(length) || length < 1)
    throw new IkError('bad-option', `IK chain length ${length} at "${name}" must be a whole number ≥ 1`, name);
  const bones = new Int32Array(length);
  let bone = tip;
  for (let k = length - 1; k >= 0; k--) {
    bone = layout.parents[bone];
    if (bone < 0)
      throw new IkError('chain-too-long', `"${name}" has fewer than ${length} bones above it for an IK chain`, name);
    bones[k] = bone;
  }
  return bones;
}
