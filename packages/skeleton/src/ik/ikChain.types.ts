import type { Quat, Vec3 } from '../rig/transform';

/** Two-bone: analytic, with a pole (arms, legs). Chain: FABRIK over any length (spine, tail). */
export type IkChainKind = 'two-bone' | 'chain';

/** Where a pinned tip is held, in world space: its joint's position and its world rotation. */
export interface IkPin {
  readonly position: Vec3;
  readonly rotation: Quat;
}

/**
 * An IK chain of the document, as plain data (glTF has no IK: what is keyed and exported is rotations; the
 * chains travel in the file's `extras` so that Bonework reopens them). One chain per tip bone.
 */
export interface IkChainSpec {
  /** The bone whose joint is put on the target (a hand, a foot); the chain turns the `length` bones above it. */
  readonly tip: string;
  readonly length: number;
  readonly kind: IkChainKind;
  /**
   * Two-bone: the point the middle joint bends toward, in the frame of the chain's first bone's parent (so it
   * moves with the hips or the shoulder); null bends as at rest. A `poleBone`, when set, is used instead.
   */
  readonly pole: Vec3 | null;
  readonly poleBone: string | null;
  /** Radians the bend plane turns about the root→target axis. */
  readonly poleAngle: number;
  /** Whether the chain is posed by IK (its handle drags the tip); false: by FK, one bone at a time. */
  readonly ik: boolean;
  /** A pinned tip stays here while the body above it moves; null: free. */
  readonly pin: IkPin | null;
}
