// Analytic two-bone IK (upper arm + forearm, thigh + shin): the law of cosines places the middle joint,
// the pole (a world point, or an angle about the root→target axis) chooses the bend plane, and both bones
// are turned as hinges about that plane's normal. The result is written as ordinary local rotations.
//
// No flips: the bend side comes from the pole (or the rest bend carried by the parent), never from the
// current pose, so a target crossing the limb's line cannot turn the elbow over. Path-independent: the same
// target, pole and parent give the same rotations whatever the pose held before.
import { vec3 } from 'gl-matrix';
import type { SkeletonLayout } from '../rig/layout';
import { Pose } from '../pose/pose';
import { aimRotation, boneDirection } from './aim';
import { chainBones, IkError } from './errors';
import {
  anyPerpendicular,
  applyLinear,
  normalizeSafe,
  perpendicularSafe,
  quatFromFrames,
  solveLinear,
} from './rotation';
import { composeWorld, type IkStatus, parentWorld, refreshWorld, subtreeOf, writeRotation } from './world';

export interface TwoBoneOptions {
  /**
   * For a chain straight at rest: the world direction (in the rest pose) its middle joint points to,
   * e.g. [0, 0, 1] for a knee of a figure facing +Z. It fixes the bones' twist when no pole target is
   * given. A chain bent at rest takes its bend from the rest pose instead.
   */
  readonly bendDirection?: ArrayLike<number>;
  /**
   * Fraction of the full reach over which the chain eases into full extension (default 0.01). Targets
   * nearer than (1 − softness) of the reach are met exactly; beyond, the reach approaches full extension
   * smoothly instead of the middle joint snapping straight. 0 gives a hard clamp.
   */
  readonly softness?: number;
}

const EPS = 1e-6;

export class TwoBoneChain {
  /** The bones turned (upper, lower) and the bone whose joint is put on the target. */
  readonly upper: number;
  readonly lower: number;
  readonly tip: number;
  readonly softness: number;

  /** The upper bone and everything below it: the world matrices a solve refreshes. */
  private readonly below: Int32Array;
  /** The bend plane's normal in each bone's own frame (from the rest pose). */
  private readonly hingeUpper = new Float64Array(3);
  private readonly hingeLower = new Float64Array(3);
  /** Straight at rest with no bendDirection: the twist follows the pole target instead. */
  private readonly hingeFromPole: boolean;

  // Scratch, so that solve allocates nothing.
  private readonly refUpper = new Float64Array(16);
  private readonly refLower = new Float64Array(16);
  private readonly newUpper = new Float64Array(16);
  private readonly root = new Float64Array(3);
  private readonly dir = new Float64Array(3);
  private readonly side = new Float64Array(3);
  private readonly normal = new Float64Array(3);
  private readonly elbow = new Float64Array(3);
  private readonly reach = new Float64Array(3);
  private readonly v = new Float64Array(3);
  private readonly a = new Float64Array(3);
  private readonly hu = new Float64Array(3);
  private readonly hl = new Float64Array(3);
  private readonly A = new Float64Array(3);
  private readonly B = new Float64Array(3);
  private readonly qUpper = new Float64Array(4);
  private readonly qLower = new Float64Array(4);

  constructor(layout: SkeletonLayout, tip: number, options: TwoBoneOptions = {}) {
    const [upper, lower] = chainBones(layout, tip, 2);
    this.upper = upper;
    this.lower = lower;
    this.tip = tip;
    const softness = options.softness ?? 0.01;
    if (!(softness >= 0 && softness < 1))
      throw new IkError('bad-option', `IK softness ${softness} must be in [0, 1)`, layout.names[tip]);
    this.softness = softness;
    this.below = subtreeOf(layout, upper);

    // The rest bend plane: its normal (elbow − root) × (tip − root), in world, then in each bone's frame.
    const rest = new Pose(layout);
    const p = (bone: number) => rest.worldViews[bone].subarray(12, 15);
    const toElbow = new Float64Array(3);
    const toTip = new Float64Array(3);
    const n = new Float64Array(3);
    vec3.sub(toElbow, p(lower), p(upper));
    vec3.sub(toTip, p(tip), p(upper));
    vec3.cross(n, toElbow, toTip);
    const bent = vec3.length(n) > 1e-3 * vec3.length(toElbow) * vec3.length(toTip);
    let fromPole = false;
    if (!bent) {
      if (!normalizeSafe(toTip)) vec3.copy(toTip, toElbow);
      normalizeSafe(toTip);
      const bend = options.bendDirection;
      if (bend && ![0, 1, 2].every((k) => Number.isFinite(bend[k])))
        throw new IkError('bad-option', `IK bendDirection must be three finite numbers`, layout.names[tip]);
      const w = Float64Array.from(bend ? [bend[0], bend[1], bend[2]] : [0, 0, 0]);
      if (!bend || !perpendicularSafe(w, toTip)) {
        anyPerpendicular(w, toTip);
        fromPole = !bend;
      }
      vec3.cross(n, w, toTip);
    }
    this.hingeFromPole = fromPole;
    if (
      !normalizeSafe(n) ||
      !solveLinear(this.hingeUpper, rest.worldViews[upper], n) ||
      !normalizeSafe(this.hingeUpper) ||
      !solveLinear(this.hingeLower, rest.worldViews[lower], n) ||
      !normalizeSafe(this.hingeLower)
    ) {
      // A rest pose through zero-length or zero-scale bones: any hinge; solve turns such chains straight.
      vec3.set(this.hingeUpper, 0, 0, 1);
      vec3.set(this.hingeLower, 0, 0, 1);
    }
  }

  /**
   * Turns the upper and lower bones so that the tip's joint reaches `target` (world), bending toward `pole`
   * (a world point) or, without one, toward the rest bend; `poleAngle` (radians) then turns the bend plane
   * about the root→target axis. Reads the world matrix of the upper bone's parent (call pose.computeWorld()
   * after changing the pose), writes local rotations, and leaves the world matrices of the chain and
   * everything below it up to date. Exact under uniform scale; allocates nothing.
   */
  solve(pose: Pose, target: ArrayLike<number>, pole: ArrayLike<number> | null = null, poleAngle = 0): IkStatus {
    const { upper, lower, tip, refUpper, refLower, root, dir, side, normal, elbow, reach, v } = this;
    if (!finite3(target) || !Number.isFinite(poleAngle)) return 'unchanged';
    const parent = parentWorld(pose, upper);
    // The chain at rest under the current parent gives the root, the bone lengths and the rest bend.
    const rest = pose.layout.restRotations;
    composeWorld(refUpper, parent, pose, upper, rest);
    composeWorld(refLower, refUpper, pose, lower, rest);
    vec3.set(root, refUpper[12], refUpper[13], refUpper[14]);
    const l1 = Math.hypot(refLower[12] - root[0], refLower[13] - root[1], refLower[14] - root[2]);
    applyLinear(v, refLower, pose.translations, 3 * tip);
    const l2 = Math.hypot(v[0], v[1], v[2]);
    const full = l1 + l2;
    if (!finite3(root) || !(full > 0) || !Number.isFinite(full)) return 'unchanged';
    if (l1 < EPS * full || l2 < EPS * full) return this.solveStraight(pose, target, l1 < EPS * full);

    // Direction to the target; a target at the root keeps the rest direction.
    vec3.sub(dir, target as Float64Array, root);
    const distance = Math.hypot(dir[0], dir[1], dir[2]);
    if (!(distance > EPS * full)) {
      vec3.set(dir, refLower[12] + v[0] - root[0], refLower[13] + v[1] - root[1], refLower[14] + v[2] - root[2]);
      if (!normalizeSafe(dir)) return 'unchanged';
    } else vec3.scale(dir, dir, 1 / distance);

    // The side the middle joint goes to: toward the pole, else the rest bend carried by the parent.
    let poleUsed = false;
    if (pole && finite3(pole)) {
      vec3.sub(side, pole as Float64Array, root);
      poleUsed = perpendicularSafe(side, dir, EPS * full);
    }
    if (!poleUsed) {
      applyLinear(normal, refUpper, this.hingeUpper);
      vec3.cross(side, dir, normal);
      if (!perpendicularSafe(side, dir)) anyPerpendicular(side, dir);
    }
    if (poleAngle !== 0) {
      vec3.cross(normal, dir, side);
      vec3.scale(side, side, Math.cos(poleAngle));
      vec3.scaleAndAdd(side, side, normal, Math.sin(poleAngle));
    }
    vec3.cross(normal, side, dir);

    // Reach: exact up to the soft zone, then easing toward full extension; never shorter than |l1 − l2|.
    const soft = this.softness * full;
    let d = distance;
    if (soft > 0 && d > full - soft) d = full - soft + soft * (1 - Math.exp(-(d - full + soft) / soft));
    d = Math.max(Math.min(d, full), Math.abs(l1 - l2), EPS * full);
    const along = (l1 * l1 - l2 * l2 + d * d) / (2 * d);
    const height = Math.sqrt(Math.max(0, l1 * l1 - along * along));
    vec3.scaleAndAdd(elbow, root, dir, along);
    vec3.scaleAndAdd(elbow, elbow, side, height);
    vec3.scaleAndAdd(reach, root, dir, d);

    // Twist: from the rest hinge, or (straight at rest, pole given) the hinge the pole asks for seen from rest.
    const { hu, hl } = this;
    if (this.hingeFromPole && poleUsed) {
      if (!solveLinear(hu, refUpper, normal) || !solveLinear(hl, refLower, normal)) return 'unchanged';
    } else {
      vec3.copy(hu, this.hingeUpper);
      vec3.copy(hl, this.hingeLower);
    }

    // Upper bone: toward the elbow with its hinge on the bend normal, solved in its parent's frame.
    vec3.sub(this.A, elbow, root);
    if (!this.orient(this.qUpper, parent, pose, upper, lower, this.A, hu)) return 'unchanged';
    composeWorld(this.newUpper, parent, pose, upper, this.qUpper, 0);
    vec3.sub(this.A, reach, elbow);
    if (!this.orient(this.qLower, this.newUpper, pose, lower, tip, this.A, hl)) return 'unchanged';
    if (!writeRotation(pose, upper, this.qUpper) || !writeRotation(pose, lower, this.qLower)) return 'unchanged';
    refreshWorld(pose, this.below);
    return distance <= d + EPS * full && distance >= d - EPS * full ? 'reached' : 'out-of-reach';
  }

  /** The rotation of `bone` (to q) that points it along world `toward` with its own `hinge` on the bend normal. */
  private orient(
    q: Float64Array,
    parent: ArrayLike<number>,
    pose: Pose,
    bone: number,
    child: number,
    toward: Float64Array,
    hinge: Float64Array,
  ): boolean {
    const { a, A, B } = this;
    return (
      boneDirection(a, pose, bone, child) &&
      solveLinear(A, parent, toward) &&
      normalizeSafe(A) &&
      solveLinear(B, parent, this.normal) &&
      quatFromFrames(q, a, hinge, A, B)
    );
  }

  /** One bone has no length: point the other straight at the target (a one-bone chain). */
  private solveStraight(pose: Pose, target: ArrayLike<number>, upperIsEmpty: boolean): IkStatus {
    const bone = upperIsEmpty ? this.lower : this.upper;
    const child = upperIsEmpty ? this.tip : this.lower;
    const parent = parentWorld(pose, bone);
    // The upper bone's world is current: refresh it (the lower bone's parent) before reading.
    refreshWorld(pose, this.below);
    vec3.set(this.root, pose.worldViews[bone][12], pose.worldViews[bone][13], pose.worldViews[bone][14]);
    vec3.sub(this.dir, target as Float64Array, this.root);
    if (!normalizeSafe(this.dir)) return 'unchanged';
    if (!aimRotation(this.qUpper, parent, pose, bone, child, this.dir)) return 'unchanged';
    if (!writeRotation(pose, bone, this.qUpper)) return 'unchanged';
    refreshWorld(pose, this.below);
    return 'out-of-reach';
  }
}

function finite3(p: ArrayLike<number>): boolean {
  return Number.isFinite(p[0]) && Number.isFinite(p[1]) && Number.isFinite(p[2]);
}

/** A two-bone chain ending at `tip` (a hand, a foot): turns its parent and grandparent. Built once, solved per frame. */
export function createTwoBoneChain(layout: SkeletonLayout, tip: number, options: TwoBoneOptions = {}): TwoBoneChain {
  return new TwoBoneChain(layout, tip, options);
}
