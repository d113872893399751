// A pin: a hand or foot held where it is in world space (position and orientation) while the body above it
// moves. Capture once; after every pose change (the hips dragged, a clip frame sampled) and computeWorld,
// solve puts the tip back through its chain. The result is ordinary local rotations, so baking is keying.
import { quat } from 'gl-matrix';
import { rotationOfMatrix } from '../math/transform';
import type { Pose } from '../pose/pose';
import { type IkStatus, refreshWorld, subtreeOf, writeRotation } from './world';

/** What a pin needs of a chain: its tip and a solve toward a world point. */
export interface IkChain {
  readonly tip: number;
  solve(pose: Pose, target: ArrayLike<number>, pole?: ArrayLike<number> | null, poleAngle?: number): IkStatus;
}

export class Pin {
  /** Where the tip's joint is held (world). */
  readonly position = new Float64Array(3);
  /** The tip's held world rotation. */
  readonly rotation = new Float64Array(4);
  /** For a two-bone chain: the pole (world) and pole angle its solve bends toward. */
  pole: Float64Array | null = null;
  poleAngle = 0;

  private readonly below: Int32Array;
  private readonly parentRotation = new Float64Array(4);
  private readonly local = new Float64Array(4);

  constructor(
    readonly chain: IkChain,
    pose: Pose,
  ) {
    this.below = subtreeOf(pose.layout, chain.tip);
    this.capture(pose);
  }

  /** Holds the tip where it is now in `pose` (its world matrices must be current). */
  capture(pose: Pose): this {
    const w = pose.worldViews[this.chain.tip];
    this.position[0] = w[12];
    this.position[1] = w[13];
    this.position[2] = w[14];
    rotationOfMatrix(this.rotation, w);
    return this;
  }

  /** Puts the tip back on its pin: the chain solved to the held position, the tip turned to its held rotation. */
  solve(pose: Pose): IkStatus {
    const status = this.chain.solve(pose, this.position, this.pole, this.poleAngle);
    if (status === 'unchanged') return status;
    const parent = pose.layout.parents[this.chain.tip];
    rotationOfMatrix(this.parentRotation, parent < 0 ? pose.root : pose.worldViews[parent]);
    quat.conjugate(this.local, this.parentRotation);
    quat.multiply(this.local, this.local, this.rotation);
    if (writeRotation(pose, this.chain.tip, this.local)) refreshWorld(pose, this.below);
    return status;
  }
}

/** Pins the tip of `chain` where it is in `pose`. */
export function createPin(chain: IkChain, pose: Pose): Pin {
  return new Pin(chain, pose);
}
