// Spring bones swung after the pose, by VRMC_springBone 1.0's rule (the verlet step of its reference, which
// @pixiv/three-vrm implements; springSimulator.test.ts holds ours to three-vrm's), so that the viewport's
// preview is what a VRM viewer plays. World space, no colliders (none are exported). Pure and allocation-free
// per step: it reads the animated pose and writes the spring bones' local rotations into it.
//
// Each bone of a chain but the tip is a joint: its tail (the next bone's joint) is a point mass moved by its
// own inertia (less drag), a pull back toward the bone's direction in the pose it started in (stiffness) and
// gravity, then put back at the bone's length; the bone turns to point at it.
import { mat4, quat, vec3 } from 'gl-matrix';
import type { Pose } from '../pose/pose';
import type { SkeletonLayout } from '../rig/layout';
import type { SpringChainSpec } from './springChain.types';

interface Joint {
  readonly bone: number;
  readonly parent: number;
  readonly child: number;
  readonly stiffness: number;
  readonly gravityPower: number;
  readonly gravity: vec3;
  readonly dragForce: number;
  /** The bone's local matrix and rotation when the state was reset (the pose it swings about). */
  readonly initialLocal: mat4;
  readonly initialRotation: quat;
  /** Unit direction from the bone's joint to its child's, in the bone's frame. */
  readonly axis: vec3;
  /** The child's local translation (the tail in the bone's frame). */
  readonly tailLocal: vec3;
  readonly currentTail: vec3;
  readonly prevTail: vec3;
}

export class SpringSimulator {
  private readonly joints: Joint[];
  // Scratch, made once.
  private readonly next = vec3.create();
  private readonly velocity = vec3.create();
  private readonly worldAxis = vec3.create();
  private readonly head = vec3.create();
  private readonly toTail = vec3.create();
  private readonly local = mat4.create();
  private readonly inverse = mat4.create();
  private readonly turn = quat.create();
  private readonly r = quat.create();
  private readonly t = vec3.create();
  private readonly s = vec3.create();

  /** Chains whose bones are not all in `layout` are left out (the editor may hold a chain being renamed). */
  constructor(
    readonly layout: SkeletonLayout,
    chains: readonly SpringChainSpec[],
  ) {
    this.joints = chains
      .flatMap((chain) => {
        const bones = chain.bones.map((name) => layout.indexOf(name));
        if (bones.some((b) => b < 0)) return [];
        return bones.slice(0, -1).map((bone, k): Joint => ({
          bone,
          parent: layout.parents[bone],
          child: bones[k + 1],
          stiffness: chain.stiffness,
          gravityPower: chain.gravityPower,
          gravity: vec3.fromValues(...chain.gravityDir),
          dragForce: chain.dragForce,
          initialLocal: mat4.create(),
          initialRotation: quat.create(),
          axis: vec3.create(),
          tailLocal: vec3.create(),
          currentTail: vec3.create(),
          prevTail: vec3.create(),
        }));
      })
      // Parents before children (the layout's order), so that a joint reads its parent's swung frame.
      .sort((a, b) => a.bone - b.bone);
  }

  private parentWorld(pose: Pose, joint: Joint): mat4 {
    return joint.parent < 0 ? pose.root : pose.worldMatrix(joint.parent);
  }

  /** Starts at rest in `pose` (its world computed): tails where the pose has them, no velocity. */
  reset(pose: Pose): this {
    for (const j of this.joints) {
      const { bone, child } = j;
      quat.set(
        j.initialRotation,
        pose.rotations[4 * bone],
        pose.rotations[4 * bone + 1],
        pose.rotations[4 * bone + 2],
        pose.rotations[4 * bone + 3],
      );
      this.localOf(pose, bone, j.initialLocal);
      vec3.set(
        j.tailLocal,
        pose.translations[3 * child],
        pose.translations[3 * child + 1],
        pose.translations[3 * child + 2],
      );
      vec3.normalize(j.axis, j.tailLocal);
      vec3.transformMat4(j.currentTail, j.tailLocal, pose.worldMatrix(bone));
      vec3.copy(j.prevTail, j.currentTail);
    }
    return this;
  }

  /**
   * One step of `delta` seconds on `pose`, which holds this frame's animated locals with its world computed:
   * the spring bones' rotations are replaced by the swung ones and the world is computed again.
   */
  step(pose: Pose, delta: number): void {
    if (!(delta > 0)) return;
    const { next, velocity, worldAxis, head, toTail, local, inverse, turn } = this;
    for (const j of this.joints) {
      const parentWorld = this.parentWorld(pose, j);
      const world = pose.worldMatrix(j.bone) as mat4;
      // The bone's world matrix from the parent's (maybe swung) frame and its pose locals.
      this.localOf(pose, j.bone, local);
      mat4.multiply(world, parentWorld, local);
      mat4.getTranslation(head, world);
      // The bone's length in world space (scale included), to the child's joint as it is now.
      const c = 3 * j.child;
      vec3.set(toTail, pose.translations[c], pose.translations[c + 1], pose.translations[c + 2]);
      vec3.transformMat4(toTail, toTail, world);
      const length = vec3.distance(head, toTail);
      // The pull back toward the initial direction, in world space: VRM normalizes it (scale ignored).
      transformDirection(worldAxis, j.axis, j.initialLocal);
      transformDirection(worldAxis, worldAxis, parentWorld);
      vec3.subtract(velocity, j.currentTail, j.prevTail);
      vec3.scaleAndAdd(next, j.currentTail, velocity, 1 - j.dragForce);
      vec3.scaleAndAdd(next, next, worldAxis, j.stiffness * delta);
      vec3.scaleAndAdd(next, next, j.gravity, j.gravityPower * delta);
      vec3.subtract(toTail, next, head);
      vec3.normalize(toTail, toTail);
      vec3.scaleAndAdd(next, head, toTail, length);
      vec3.copy(j.prevTail, j.currentTail);
      vec3.copy(j.currentTail, next);
      // Turn from the initial direction to the tail's, in the frame the bone started in.
      mat4.multiply(inverse, parentWorld, j.initialLocal);
      mat4.invert(inverse, inverse);
      vec3.transformMat4(toTail, next, inverse);
      vec3.normalize(toTail, toTail);
      quat.rotationTo(turn, j.axis, toTail);
      quat.multiply(turn, j.initialRotation, turn);
      pose.rotations.set(turn, 4 * j.bone);
      this.localOf(pose, j.bone, local);
      mat4.multiply(world, parentWorld, local);
      // The child's world follows at once: the next joint reads it as its parent.
      this.localOf(pose, j.child, local);
      mat4.multiply(pose.worldMatrix(j.child), world, local);
    }
    pose.computeWorld();
  }

  /** The bone's local matrix in `pose`. */
  private localOf(pose: Pose, bone: number, out: mat4): void {
    const { r, t, s } = this;
    quat.set(
      r,
      pose.rotations[4 * bone],
      pose.rotations[4 * bone + 1],
      pose.rotations[4 * bone + 2],
      pose.rotations[4 * bone + 3],
    );
    vec3.set(t, pose.translations[3 * bone], pose.translations[3 * bone + 1], pose.translations[3 * bone + 2]);
    vec3.set(s, pose.scales[3 * bone], pose.scales[3 * bone + 1], pose.scales[3 * bone + 2]);
    mat4.fromRotationTranslationScale(out, r, t, s);
  }
}

/** The direction of `v` under `m`'s upper 3×3, normalized (three.js's Vector3.transformDirection). */
function transformDirection(out: vec3, v: vec3, m: mat4): vec3 {
  const [x, y, z] = [v[0], v[1], v[2]];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return vec3.normalize(out, out);
}
