// IK for a chain of any length (spine, tail, neck, finger): FABRIK (Aristidou & Lasenby 2011), with the
// forward pass done as forward kinematics so that every joint's limit is applied where it belongs.
//
// Why FABRIK and not damped CCD: CCD turns the joint nearest the tip first and most, so a spine curls at
// the top and a tail hooks at its end unless heavily damped (and then it needs many more iterations);
// FABRIK moves every joint a little along the whole chain each pass, so a spine or tail bends evenly, and
// it converges in a few passes. Limits are applied per joint on the local rotation (relative to rest, as
// Blender's IK limits are), which keeps them exact: a solved pose never breaks a limit.
import { quat, vec3 } from 'gl-matrix';
import type { SkeletonLayout } from '../rig/layout';
import type { Pose } from '../pose/pose';
import { aimRotation, boneDirection } from './aim';
import { chainBones, IkError } from './errors';
import { anyPerpendicular, normalizeSafe, perpendicularSafe, quatFromTo, solveLinear } from './rotation';
import { composeWorld, type IkStatus, parentWorld, refreshWorld, subtreeOf, writeRotation } from './world';

/** How one joint of a chain may turn, relative to its rest rotation. */
export interface JointLimit {
  /** A hinge: the axis, in the bone's rest frame, that the bone turns about (and about nothing else). */
  readonly hinge?: ArrayLike<number>;
  /** Hinge angles (radians) from rest about the axis, by the right-hand rule. Defaults −π, π. */
  readonly min?: number;
  readonly max?: number;
  /** A ball joint: the greatest angle (radians) between the bone's direction and its rest direction. */
  readonly cone?: number;
}

export interface ChainOptions {
  /** Per bone, root first; a missing entry is a free ball joint. */
  readonly joints?: readonly (JointLimit | null | undefined)[];
  /** How near the target counts as reached, as a fraction of the chain's length (default 1e-6). */
  readonly tolerance?: number;
  /** Most FABRIK passes per solve (default 32). */
  readonly iterations?: number;
}

const FREE = 0,
  HINGE = 1,
  CONE = 2;
const EPS = 1e-6;

export class Chain {
  /** The bones turned, root first; the tip's joint is put on the target. */
  readonly bones: Int32Array;
  readonly tip: number;
  readonly tolerance: number;
  readonly iterations: number;

  private readonly kind: Uint8Array;
  private readonly axis: Float64Array;
  private readonly min: Float64Array;
  private readonly max: Float64Array;
  private readonly below: Int32Array;
  /** Some joint has a limit (FABRIK alone may then stop short). */
  private readonly limited: boolean;

  // Scratch, so that solve allocates nothing.
  private readonly rotations: Float64Array;
  private readonly restRotations: Float64Array;
  private readonly rotationOf: Float64Array[];
  private readonly axisOf: Float64Array[];
  private readonly worlds: Float64Array[];
  private readonly joints: Float64Array;
  private readonly wanted: Float64Array;
  private readonly lengths: Float64Array;
  private readonly dir = new Float64Array(3);
  private readonly q = new Float64Array(4);
  private readonly rest = new Float64Array(4);
  private readonly rel = new Float64Array(4);
  private readonly swing = new Float64Array(4);
  private readonly own = new Float64Array(3);
  private readonly turned = new Float64Array(3);
  private readonly local = new Float64Array(3);
  private readonly spare = new Float64Array(3);

  constructor(layout: SkeletonLayout, tip: number, length: number, options: ChainOptions = {}) {
    this.bones = chainBones(layout, tip, length);
    this.tip = tip;
    const name = layout.names[tip];
    this.tolerance = options.tolerance ?? 1e-6;
    this.iterations = options.iterations ?? 32;
    if (!(this.tolerance > 0) || !Number.isInteger(this.iterations) || this.iterations < 1)
      throw new IkError('bad-option', `IK tolerance must be > 0 and iterations a whole number ≥ 1`, name);
    this.kind = new Uint8Array(length);
    this.axis = new Float64Array(3 * length);
    this.min = new Float64Array(length).fill(-Math.PI);
    this.max = new Float64Array(length).fill(Math.PI);
    (options.joints ?? []).forEach((limit, k) => {
      if (!limit || k >= length) return;
      const bad = (what: string) =>
        new IkError('bad-option', `IK limit of "${layout.names[this.bones[k]]}": ${what}`, name);
      if (limit.hinge) {
        const h = this.axis.subarray(3 * k, 3 * k + 3);
        vec3.set(h, limit.hinge[0], limit.hinge[1], limit.hinge[2]);
        if (!normalizeSafe(h)) throw bad('the hinge axis must be three finite numbers, not all zero');
        this.kind[k] = HINGE;
        this.min[k] = limit.min ?? -Math.PI;
        this.max[k] = limit.max ?? Math.PI;
        if (!(this.min[k] <= this.max[k])) throw bad('min must be a number ≤ max');
      } else if (limit.cone !== undefined) {
        if (!(limit.cone >= 0)) throw bad('cone must be an angle ≥ 0');
        this.kind[k] = CONE;
        this.max[k] = limit.cone;
      }
    });
    this.below = subtreeOf(layout, this.bones[0]);
    this.limited = this.kind.some((kind) => kind !== FREE);
    this.rotations = new Float64Array(4 * length);
    this.restRotations = new Float64Array(4 * length);
    this.bones.forEach((bone, k) => {
      const q = this.restRotations.subarray(4 * k, 4 * k + 4);
      q.set(layout.restRotations.subarray(4 * bone, 4 * bone + 4));
      quat.normalize(q, q);
    });
    this.rotationOf = Array.from({ length }, (_, k) => this.rotations.subarray(4 * k, 4 * k + 4));
    this.axisOf = Array.from({ length }, (_, k) => this.axis.subarray(3 * k, 3 * k + 3));
    this.worlds = Array.from({ length }, () => new Float64Array(16));
    this.joints = new Float64Array(3 * (length + 1));
    this.wanted = new Float64Array(3 * (length + 1));
    this.lengths = new Float64Array(length);
  }

  /**
   * Turns the chain's bones so that the tip's joint reaches `target` (world); a target out of reach gets
   * the chain pointing straight at it (as straight as the limits allow). Starts from the pose's rotations,
   * so it keeps their twist and moves little from frame to frame. Reads the world matrix of the root's
   * parent (call pose.computeWorld() after changing the pose), writes local rotations, and leaves the world
   * matrices of the chain and everything below it up to date. Allocates nothing.
   */
  solve(pose: Pose, target: ArrayLike<number>): IkStatus {
    const { bones, rotations, joints, wanted, lengths } = this;
    const n = bones.length;
    if (!Number.isFinite(target[0]) || !Number.isFinite(target[1]) || !Number.isFinite(target[2])) return 'unchanged';
    for (let k = 0; k < n; k++) {
      for (let c = 0; c < 4; c++) rotations[4 * k + c] = pose.rotations[4 * bones[k] + c];
      quat.normalize(this.quatAt(k), this.quatAt(k));
    }
    this.forwardKinematics(pose);
    let total = 0;
    for (let k = 0; k < n; k++) {
      lengths[k] = Math.hypot(
        joints[3 * k + 3] - joints[3 * k],
        joints[3 * k + 4] - joints[3 * k + 1],
        joints[3 * k + 5] - joints[3 * k + 2],
      );
      total += lengths[k];
    }
    if (!(total > 0) || !Number.isFinite(total)) return 'unchanged';
    const tolerance = this.tolerance * total;
    const reach = Math.hypot(target[0] - joints[0], target[1] - joints[1], target[2] - joints[2]);

    // Start from the even arc through the target (a straight line out of reach), then refine by FABRIK.
    this.arc(pose, target, Math.min(reach, total));
    this.forwardPass(pose, total);
    if (reach < total) {
      // Limits can leave FABRIK (which moves joints, not angles) short: then CCD passes finish within them.
      const fabrik = this.limited ? Math.min(8, this.iterations) : this.iterations;
      for (let pass = 0; pass < fabrik && this.error(target) > tolerance; pass++) {
        // Backward: the tip on the target, each joint pulled toward where it was, at its bone's length.
        for (let c = 0; c < 3; c++) wanted[3 * n + c] = target[c];
        for (let k = n - 1; k >= 0; k--) {
          vec3.set(
            this.dir,
            joints[3 * k] - wanted[3 * k + 3],
            joints[3 * k + 1] - wanted[3 * k + 4],
            joints[3 * k + 2] - wanted[3 * k + 5],
          );
          // A joint that lands on its child keeps its old direction from the child.
          if (!normalizeSafe(this.dir)) {
            vec3.set(
              this.dir,
              joints[3 * k] - joints[3 * k + 3],
              joints[3 * k + 1] - joints[3 * k + 4],
              joints[3 * k + 2] - joints[3 * k + 5],
            );
            normalizeSafe(this.dir);
          }
          for (let c = 0; c < 3; c++) wanted[3 * k + c] = wanted[3 * k + 3 + c] + this.dir[c] * lengths[k];
        }
        // Forward: from the fixed root, each bone turned toward its child's wanted joint, within its limit.
        this.forwardPass(pose, total);
      }
      for (let pass = fabrik; pass < this.iterations && this.error(target) > tolerance; pass++)
        this.ccdPass(pose, target, total);
    }

    for (let k = 0; k < n; k++) {
      for (let c = 0; c < 4; c++) if (!Number.isFinite(rotations[4 * k + c])) return 'unchanged';
    }
    for (let k = 0; k < n; k++) writeRotation(pose, bones[k], this.quatAt(k));
    refreshWorld(pose, this.below);
    return this.error(target) <= tolerance ? 'reached' : 'out-of-reach';
  }

  /**
   * Wanted joints on an arc of equal bends that ends `reach` from the root toward the target, in the
   * plane of the target and the chain's rest direction (so the chain bends the way it leans at rest).
   */
  private arc(pose: Pose, target: ArrayLike<number>, reach: number): void {
    const { bones, joints, wanted, lengths, dir, own: e2, local: restDir } = this;
    const n = bones.length;
    // The rest chain under the current parent: its chord gives the direction it leans.
    const r = this.restRotations;
    this.forwardKinematicsWith(pose, r);
    vec3.set(restDir, joints[3 * n] - joints[0], joints[3 * n + 1] - joints[1], joints[3 * n + 2] - joints[2]);
    const leans = normalizeSafe(restDir); // false for a rest chain folded back onto its root
    this.forwardKinematics(pose);
    vec3.set(dir, target[0] - joints[0], target[1] - joints[1], target[2] - joints[2]);
    if (!normalizeSafe(dir)) {
      if (leans) vec3.copy(dir, restDir);
      else vec3.set(dir, 0, 1, 0);
    }
    vec3.copy(e2, restDir);
    if (!leans || !perpendicularSafe(e2, dir)) {
      // Target along the rest chord: bend in the plane of the current first bone, or any plane.
      vec3.set(e2, joints[3] - joints[0], joints[4] - joints[1], joints[5] - joints[2]);
      if (!perpendicularSafe(e2, dir)) anyPerpendicular(e2, dir);
    }
    // The equal bend θ whose arc spans `reach` (its chord shrinks as θ grows, up to a closed loop at 2π/n).
    let lo = 0,
      hi = (2 * Math.PI) / n;
    for (let step = 0; step < 40 && hi - lo > 1e-9; step++) {
      const mid = 0.5 * (lo + hi);
      if (this.chord(mid) > reach) lo = mid;
      else hi = mid;
    }
    const theta = 0.5 * (lo + hi);
    // The chord leans ψ from the first bone; turn the arc so the chord points at the target.
    let x = 0,
      y = 0;
    for (let k = 0; k < n; k++) {
      x += lengths[k] * Math.cos(k * theta);
      y += lengths[k] * Math.sin(k * theta);
    }
    const psi = Math.atan2(y, x);
    for (let c = 0; c < 3; c++) wanted[c] = joints[c];
    for (let k = 0; k < n; k++) {
      const cos = Math.cos(psi - k * theta) * lengths[k],
        sin = Math.sin(psi - k * theta) * lengths[k];
      for (let c = 0; c < 3; c++) wanted[3 * k + 3 + c] = wanted[3 * k + c] + cos * dir[c] + sin * e2[c];
    }
  }

  /** Length of the chord of the chain bent by θ at every joint. */
  private chord(theta: number): number {
    let x = 0,
      y = 0;
    for (let k = 0; k < this.lengths.length; k++) {
      x += this.lengths[k] * Math.cos(k * theta);
      y += this.lengths[k] * Math.sin(k * theta);
    }
    return Math.hypot(x, y);
  }

  private quatAt(k: number): Float64Array {
    return this.rotationOf[k];
  }

  private error(target: ArrayLike<number>): number {
    const o = 3 * this.bones.length;
    const j = this.joints;
    return Math.hypot(target[0] - j[o], target[1] - j[o + 1], target[2] - j[o + 2]);
  }

  /** World matrices and joints of the chain from the working rotations (the root's parent as the pose has it). */
  private forwardKinematics(pose: Pose): void {
    this.forwardKinematicsWith(pose, this.rotations);
  }

  /** The same from other rotations: per chain bone (`rotations` of chain length) or per skeleton bone. */
  private forwardKinematicsWith(pose: Pose, rotations: Float64Array): void {
    const n = this.bones.length;
    for (let k = 0; k < n; k++) this.place(pose, k, rotations);
    this.placeTip(pose);
  }

  private place(pose: Pose, k: number, rotations = this.rotations): void {
    const parent = k === 0 ? parentWorld(pose, this.bones[0]) : this.worlds[k - 1];
    const w = this.worlds[k];
    composeWorld(w, parent, pose, this.bones[k], rotations, 4 * k);
    this.joints[3 * k] = w[12];
    this.joints[3 * k + 1] = w[13];
    this.joints[3 * k + 2] = w[14];
  }

  private placeTip(pose: Pose): void {
    const n = this.bones.length;
    const w = this.worlds[n - 1];
    const T = pose.translations;
    const o = 3 * this.tip;
    for (let c = 0; c < 3; c++)
      this.joints[3 * n + c] = w[c] * T[o] + w[4 + c] * T[o + 1] + w[8 + c] * T[o + 2] + w[12 + c];
  }

  /** Each bone, root first, turned toward the wanted position of its child's joint, then limited. */
  private forwardPass(pose: Pose, total: number): void {
    const { bones, joints, wanted, dir, q } = this;
    const n = bones.length;
    for (let k = 0; k < n; k++) {
      this.place(pose, k);
      const parent = k === 0 ? parentWorld(pose, bones[0]) : this.worlds[k - 1];
      const child = k + 1 < n ? bones[k + 1] : this.tip;
      vec3.set(
        dir,
        wanted[3 * k + 3] - joints[3 * k],
        wanted[3 * k + 4] - joints[3 * k + 1],
        wanted[3 * k + 5] - joints[3 * k + 2],
      );
      // A zero-length bone has no direction to give: it keeps its rotation.
      if (this.lengths[k] > EPS * total && normalizeSafe(dir)) {
        const turned =
          this.kind[k] === HINGE
            ? this.hingeRotation(q, parent, pose, k, child)
            : aimRotation(q, parent, pose, bones[k], child, dir, this.rotations, 4 * k);
        if (turned) {
          if (this.kind[k] === CONE) this.limitCone(q, pose, k, child);
          this.quatAt(k).set(q);
          this.place(pose, k);
        }
      }
    }
    this.placeTip(pose);
  }

  /**
   * One CCD pass, tip to root: each joint turned (within its limit) so that the line from it to the tip
   * swings onto the line from it to the target.
   */
  private ccdPass(pose: Pose, target: ArrayLike<number>, total: number): void {
    const { bones, joints, own: a, local: b, turned: axis, rest, rel, q } = this;
    const n = bones.length;
    for (let k = n - 1; k >= 0; k--) {
      if (!(this.lengths[k] > EPS * total)) continue;
      const parent = k === 0 ? parentWorld(pose, bones[0]) : this.worlds[k - 1];
      for (let c = 0; c < 3; c++) {
        this.dir[c] = joints[3 * n + c] - joints[3 * k + c];
        this.spare[c] = target[c] - joints[3 * k + c];
      }
      if (!solveLinear(a, parent, this.dir) || !solveLinear(b, parent, this.spare)) continue;
      if (!normalizeSafe(a) || !normalizeSafe(b)) continue;
      const current = this.quatAt(k);
      if (this.kind[k] === HINGE) {
        // Turning about the hinge axis (in the parent frame: rest · axis) adds to the hinge angle.
        this.restOf(pose, bones[k]);
        vec3.transformQuat(axis, this.axisOf[k], rest);
        if (!perpendicularSafe(a, axis) || !perpendicularSafe(b, axis)) continue;
        vec3.cross(this.dir, a, b);
        const delta = Math.atan2(vec3.dot(this.dir, axis), vec3.dot(a, b));
        quat.conjugate(rel, rest);
        quat.multiply(rel, rel, current);
        let angle =
          2 * Math.atan2(rel[0] * this.axisOf[k][0] + rel[1] * this.axisOf[k][1] + rel[2] * this.axisOf[k][2], rel[3]);
        angle += delta;
        while (angle > Math.PI) angle -= 2 * Math.PI;
        while (angle < -Math.PI) angle += 2 * Math.PI;
        angle = Math.min(this.max[k], Math.max(this.min[k], angle));
        quat.setAxisAngle(rel, this.axisOf[k], angle);
        quat.multiply(q, rest, rel);
      } else {
        quatFromTo(this.swing, a, b, this.spare);
        quat.multiply(q, this.swing, current);
        quat.normalize(q, q);
        const child = k + 1 < n ? bones[k + 1] : this.tip;
        if (this.kind[k] === CONE) this.limitCone(q, pose, k, child);
      }
      current.set(q);
      for (let j = k; j < n; j++) this.place(pose, j);
      this.placeTip(pose);
    }
  }

  /** The hinge angle that brings the bone nearest `dir`, clamped to its range: rest · (axis, angle). */
  private hingeRotation(out: Float64Array, parent: ArrayLike<number>, pose: Pose, k: number, child: number): boolean {
    const { own, local, rest } = this;
    const bone = this.bones[k];
    if (!boneDirection(own, pose, bone, child) || !solveLinear(local, parent, this.dir)) return false;
    const h = this.axisOf[k];
    // The wanted direction seen in the rest frame: rest⁻¹ · local.
    this.restOf(pose, bone);
    quat.conjugate(rest, rest);
    vec3.transformQuat(local, local, rest);
    quat.conjugate(rest, rest);
    let angle: number;
    if (perpendicularSafe(own, h) && perpendicularSafe(local, h)) {
      vec3.cross(this.turned, own, local);
      angle = Math.atan2(vec3.dot(this.turned, h), vec3.dot(own, local));
    } else {
      // Wanted along the axis: no hinge angle does better than another; keep the current one.
      quat.conjugate(this.rel, rest);
      quat.multiply(this.rel, this.rel, this.quatAt(k));
      angle = 2 * Math.atan2(this.rel[0] * h[0] + this.rel[1] * h[1] + this.rel[2] * h[2], this.rel[3]);
      if (angle > Math.PI) angle -= 2 * Math.PI;
      else if (angle < -Math.PI) angle += 2 * Math.PI;
    }
    angle = Math.min(this.max[k], Math.max(this.min[k], angle));
    quat.setAxisAngle(this.rel, h, angle);
    quat.multiply(out, rest, this.rel);
    return true;
  }

  /** Brings the bone's direction back within its cone about the rest direction, keeping its twist. */
  private limitCone(q: Float64Array, pose: Pose, k: number, child: number): void {
    const { own, turned, rest, rel } = this;
    const bone = this.bones[k];
    if (!boneDirection(own, pose, bone, child)) return;
    this.restOf(pose, bone);
    quat.conjugate(rel, rest);
    quat.multiply(rel, rel, q); // rotation relative to rest
    vec3.transformQuat(turned, own, rel);
    const angle = Math.acos(Math.min(1, Math.max(-1, vec3.dot(own, turned))));
    if (angle <= this.max[k]) return;
    // rel = swing · twist; the swing (own → turned) shortened to the cone's angle.
    const swing = this.swing;
    quatFromTo(swing, own, turned, this.spare);
    quat.conjugate(swing, swing);
    quat.multiply(rel, swing, rel); // the twist
    quat.conjugate(swing, swing);
    vec3.set(this.spare, swing[0], swing[1], swing[2]);
    if (!normalizeSafe(this.spare)) return;
    quat.setAxisAngle(swing, this.spare, this.max[k]);
    quat.multiply(rel, swing, rel);
    quat.multiply(q, rest, rel);
  }

  private restOf(pose: Pose, bone: number): void {
    const r = pose.layout.restRotations;
    quat.set(this.rest, r[4 * bone], r[4 * bone + 1], r[4 * bone + 2], r[4 * bone + 3]);
    quat.normalize(this.rest, this.rest);
  }
}

/** An IK chain of `length` bones ending at `tip` (whose joint is the effector). Built once, solved per frame. */
export function createChain(layout: SkeletonLayout, tip: number, length: number, options: ChainOptions = {}): Chain {
  return new Chain(layout, tip, length, options);
}
