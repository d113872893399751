// The document's IK chains as solvers on one skeleton layout: built once per layout, solved per pointer move
// or per frame. Chains that no longer fit the skeleton (a bone renamed away in an old file) are left out and
// listed in `problems`, never thrown at a frame.
import { mat4, vec3 } from 'gl-matrix';
import type { SkeletonLayout } from '../rig/layout';
import type { Pose } from '../pose/pose';
import { chainBones } from './errors';
import type { IkChainSpec } from './ikChain.types';
import { createChain } from './chain';
import { createPin, type IkChain } from './pin';
import { createTwoBoneChain } from './twoBone';
import type { IkStatus } from './world';
import { parentWorld } from './world';

export interface IkRigChain {
  readonly spec: IkChainSpec;
  readonly solver: IkChain;
  /** The bones the chain turns, root first. */
  readonly bones: Int32Array;
  readonly tip: number;
}

const inverse = mat4.create();

export class IkRig {
  readonly chains: readonly IkRigChain[];
  readonly problems: readonly string[];
  private readonly pole = new Float64Array(3);

  constructor(
    readonly layout: SkeletonLayout,
    specs: readonly IkChainSpec[],
  ) {
    const chains: IkRigChain[] = [];
    const problems: string[] = [];
    for (const spec of specs) {
      try {
        const tip = layout.indexOf(spec.tip);
        if (tip < 0) throw new Error(`"${spec.tip}" is not a bone of the skeleton`);
        const bones = chainBones(layout, tip, spec.length);
        const solver =
          spec.kind === 'two-bone' && spec.length === 2
            ? createTwoBoneChain(layout, tip)
            : createChain(layout, tip, spec.length);
        chains.push({ spec, solver, bones, tip });
      } catch (error) {
        problems.push(`IK chain "${spec.tip}": ${(error as Error).message}`);
      }
    }
    chains.sort((a, b) => a.bones[0] - b.bones[0]); // a chest's pin before the arm's
    this.chains = chains;
    this.problems = problems;
  }

  /** The chain ending at bone `tip` (by name), or null. */
  chainOf(tip: string): IkRigChain | null {
    return this.chains.find((c) => c.spec.tip === tip) ?? null;
  }

  /** The pole of a two-bone chain in world space (to `out`), false when it has none. World matrices must be current. */
  poleWorld(out: Float64Array | number[], pose: Pose, chain: IkRigChain): boolean {
    const { spec } = chain;
    if (spec.kind !== 'two-bone') return false;
    const poleBone = spec.poleBone !== null ? this.layout.indexOf(spec.poleBone) : -1;
    if (poleBone >= 0) {
      const w = pose.worldViews[poleBone];
      out[0] = w[12];
      out[1] = w[13];
      out[2] = w[14];
      return true;
    }
    if (!spec.pole) return false;
    vec3.transformMat4(this.pole, spec.pole, parentWorld(pose, chain.bones[0]));
    out[0] = this.pole[0];
    out[1] = this.pole[1];
    out[2] = this.pole[2];
    return Number.isFinite(out[0] + out[1] + out[2]);
  }

  /** A world point as a chain's stored pole: in the frame of its first bone's parent (null if that frame is singular). */
  poleLocal(pose: Pose, chain: IkRigChain, world: ArrayLike<number>): [number, number, number] | null {
    if (!mat4.invert(inverse, parentWorld(pose, chain.bones[0]))) return null;
    const p = vec3.transformMat4(vec3.create(), [world[0], world[1], world[2]], inverse);
    return Number.isFinite(p[0] + p[1] + p[2]) ? [p[0], p[1], p[2]] : null;
  }

  /** Puts the chain's tip on `target` (world), bending toward its pole. World matrices must be current. */
  solve(pose: Pose, chain: IkRigChain, target: ArrayLike<number>): IkStatus {
    const pole = this.poleWorld(this.pole, pose, chain) ? this.pole : null;
    return chain.solver.solve(pose, target, pole, chain.spec.poleAngle);
  }

  /**
   * Every pinned chain posed by IK puts its tip back on its pin (position and rotation), parents' chains first.
   * Call after the pose changed and computeWorld(); leaves the world matrices current.
   */
  solvePins(pose: Pose): void {
    for (const chain of this.chains) {
      const { pin, ik } = chain.spec;
      if (!pin || !ik) continue;
      const held = createPin(chain.solver, pose);
      held.position.set(pin.position);
      held.rotation.set(pin.rotation);
      const pole = new Float64Array(3);
      if (this.poleWorld(pole, pose, chain)) held.pole = pole;
      held.poleAngle = chain.spec.poleAngle;
      held.solve(pose);
    }
  }
}
