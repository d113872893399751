// Retargeting a clip from one skeleton onto another, in world space:
//   target world rotation(t) = source world rotation(t) · source rest⁻¹ · target reference
// The target reference is the target's rest re-posed so that every mapped bone points where its source bone
// points at rest (each mapped bone turned, parents first, to carry its child joints onto the source's):
// a difference in where bones point (A-pose vs T-pose) is a pose and is removed this way, while the
// remaining constant source rest⁻¹ · reference keeps each skeleton's own bone axes (rolls, Y-along-the-bone).
// The hips follow the source's hips scaled by the ratio of leg lengths. Unmapped bones keep their rest
// relative to their parent. Optionally the feet are planted where the source's feet rest (footPlanting.ts).
import { mat4, quat, vec3 } from 'gl-matrix';
import type { Skeleton } from '../rig/skeleton.types';
import { compileSkeleton, type SkeletonLayout } from '../rig/layout';
import { Pose } from '../pose/pose';
import type { Clip, Track } from '../animation/clip.types';
import { compileClip, sampleClip } from '../animation/binding';
import { createClip } from '../animation/clip';
import { rotationOfMatrix } from '../math/transform';
import { humanoidRoles, type BoneMap } from './boneMap';
import { RetargetError } from './errors';
import { FootPlanter, legChain, type Leg } from './footPlanting';
import { continuousRotations } from '../animation/continuity';

export interface RetargetOptions {
  /** Name of the clip made (default: the source clip's). */
  readonly name?: string;
  /** Root motion removed: the hips keep their rest place across the ground (they still rise and fall). */
  readonly inPlace?: boolean;
  /** Feet held where the source's feet rest on the ground (two-bone IK on the target's legs). */
  readonly plantFeet?: boolean;
}

/** The prepared pair: build once per (source, target, map), retarget any number of the source's clips. */
export class Retargeter {
  readonly source: SkeletonLayout;
  readonly target: SkeletonLayout;
  /** Per target bone, the source bone that drives it, or -1. */
  readonly driver: Int32Array;
  /** The target bone that carries the motion across the ground (the mapped hips, else the topmost mapped bone). */
  readonly hips: number;
  private readonly sourceHips: number;
  /** Target hips travel / source hips travel: the ratio of the legs' lengths (1 without legs). */
  readonly scale: number;
  /** Per target bone: source rest world rotation⁻¹ · target reference world rotation (mapped bones). */
  private readonly offset: Float64Array;
  /** Per target bone: its rest rotation relative to its parent's, in world rotations (unmapped bones keep it). */
  private readonly restRelative: Float64Array;
  private readonly sourceGround: Float64Array;
  private readonly targetGround: Float64Array;
  private readonly legs: Leg[];

  constructor(sourceSkeleton: Skeleton, targetSkeleton: Skeleton, map: BoneMap) {
    const source = (this.source = compileSkeleton(sourceSkeleton));
    const target = (this.target = compileSkeleton(targetSkeleton));
    const driver = (this.driver = new Int32Array(target.count).fill(-1));
    for (const [t, s] of Object.entries(map)) {
      const ti = target.indexOf(t);
      const si = source.indexOf(s);
      if (ti < 0) throw new RetargetError('unknown-bone', `bone map: the target has no bone "${t}"`, t);
      if (si < 0) throw new RetargetError('unknown-bone', `bone map: the source has no bone "${s}"`, s);
      driver[ti] = si;
    }
    let mappedCount = 0;
    for (let t = 0; t < target.count; t++) if (driver[t] >= 0) mappedCount++;
    if (mappedCount === 0) throw new RetargetError('unmappable', 'no target bone is mapped to a source bone');

    const sourceRest = new Pose(source);
    const targetRest = new Pose(target);
    const sRot = worldRotations(sourceRest);
    const tRot = worldRotations(targetRest);
    const sPos = (b: number) => sourceRest.world.subarray(16 * b + 12, 16 * b + 15);
    const tPos = (b: number) => targetRest.world.subarray(16 * b + 12, 16 * b + 15);

    const targetRoles = humanoidRoles(targetSkeleton);
    const sourceRoles = humanoidRoles(sourceSkeleton);
    const roleHips = targetRoles.get('hips')?.bone ?? -1;
    this.hips = roleHips >= 0 && driver[roleHips] >= 0 ? roleHips : driver.findIndex((s) => s >= 0);
    this.sourceHips = driver[this.hips];
    const tLeg = legLength(targetRoles, tPos);
    const sLeg = legLength(sourceRoles, sPos);
    this.scale = tLeg > 0 && sLeg > 0 ? tLeg / sLeg : 1;
    // The hips keep their own rest height and rise and fall by the source's, scaled: where the hip joint sits in
    // the body is the build (the Fox's is below its legs' tops), so its height is not the source's scaled.
    this.sourceGround = Float64Array.from(sPos(this.sourceHips));
    this.targetGround = Float64Array.from(tPos(this.hips));

    // Rest rotations relative to the parent, and the reference pose, parents first.
    const restRelative = (this.restRelative = new Float64Array(4 * target.count));
    const reference = new Float64Array(4 * target.count);
    const offset = (this.offset = new Float64Array(4 * target.count));
    const inv = quat.create();
    const q = new Float64Array(4);
    const swing = new Float64Array(4);
    const directChildren = mappedChildren(target, driver);
    const roleOf = new Map([...targetRoles].map(([role, { bone }]) => [bone, role]));
    for (let t = 0; t < target.count; t++) {
      const p = target.parents[t];
      const rel = restRelative.subarray(4 * t, 4 * t + 4);
      const ref = reference.subarray(4 * t, 4 * t + 4);
      if (p < 0) quat.copy(rel, tRot.subarray(4 * t, 4 * t + 4));
      else quat.multiply(rel, quat.invert(inv, tRot.subarray(4 * p, 4 * p + 4)), tRot.subarray(4 * t, 4 * t + 4));
      if (p < 0) quat.copy(ref, rel);
      else quat.multiply(ref, reference.subarray(4 * p, 4 * p + 4), rel);
      const s = driver[t];
      if (s < 0) continue;
      // Where the mapped child joints are in the reference so far: the rest offsets, turned with this bone.
      quat.multiply(q, ref, quat.invert(inv, tRot.subarray(4 * t, 4 * t + 4)));
      // Where limbs branch off in a mirror pair (the hips, the chest), where the children's joints are is the
      // build, not a pose (the Fox's hip joint sits below its spine's root, its fore legs hang well forward of
      // its last spine joint): such a bone keeps its rest and only turns as its source does.
      if (branchesLimbs(directChildren[t], roleOf)) {
        quat.multiply(offset.subarray(4 * t, 4 * t + 4), quat.invert(inv, sRot.subarray(4 * s, 4 * s + 4)), ref);
        continue;
      }
      const kids = directChildren[t];
      const from = kids.map((c) => vec3.transformQuat(vec3.create(), vec3.sub(vec3.create(), tPos(c), tPos(t)), q));
      const to = kids.map((c) => vec3.sub(vec3.create(), sPos(driver[c]), sPos(s)));
      alignRotation(swing, from, to);
      quat.multiply(ref, swing, ref);
      quat.normalize(ref, ref);
      // offset = source rest⁻¹ · reference
      quat.multiply(offset.subarray(4 * t, 4 * t + 4), quat.invert(inv, sRot.subarray(4 * s, 4 * s + 4)), ref);
    }
    this.legs = (['left', 'right'] as const).flatMap((side) => {
      const leg = legChain(target, targetRoles, side, driver);
      return leg ? [leg] : [];
    });
  }

  /** The clip retargeted onto the target: keys at the source's key times, rotations of the mapped bones, the hips' translation. */
  retarget(clip: Clip, options: RetargetOptions = {}): Clip {
    const { source, target, driver } = this;
    const binding = compileClip(clip, source);
    if (!binding.tracks.some((b) => b.path === 'rotation' || b.path === 'translation'))
      throw new RetargetError('empty-clip', `clip "${clip.name}" animates no bone of the source skeleton`);
    const times = keyTimes(clip);
    const frames = times.length;
    const sPose = new Pose(source);
    const tPose = new Pose(target);
    const mapped: number[] = [];
    for (let t = 0; t < target.count; t++) if (driver[t] >= 0) mapped.push(t);
    const rotations = mapped.map(() => new Float32Array(4 * frames));
    const hipsTranslation = new Float32Array(3 * frames);
    const planter =
      options.plantFeet && this.legs.length > 0 ? new FootPlanter(this.legs, source, target, frames, driver) : null;

    const sRot = new Float64Array(4 * source.count);
    const world = new Float64Array(4 * target.count);
    // Views made once: the frame loop below allocates nothing.
    const view = (a: Float64Array, n: number) => Array.from({ length: n }, (_, i) => a.subarray(4 * i, 4 * i + 4));
    const sQ = view(sRot, source.count);
    const wQ = view(world, target.count);
    const offsetQ = view(this.offset, target.count);
    const restQ = view(this.restRelative, target.count);
    const drivers = [...new Set(mapped.map((t) => driver[t]))];
    const inv = quat.create();
    const local = quat.create();
    const h = vec3.create();
    const p = vec3.create();
    // The hips' parent moves only if a mapped bone is above it; otherwise its rest world is inverted once.
    const hipsParent = target.parents[this.hips];
    let movingParent = false;
    for (let a = hipsParent; a >= 0; a = target.parents[a]) if (driver[a] >= 0) movingParent = true;
    const parentInverse = mat4.create();
    if (hipsParent >= 0 && !mat4.invert(parentInverse, tPose.worldViews[hipsParent])) mat4.identity(parentInverse);
    for (let f = 0; f < frames; f++) {
      sPose.resetToRest();
      sampleClip(binding, times[f], sPose);
      sPose.computeWorld();
      for (const s of drivers) rotationOfMatrix(sQ[s], sPose.worldViews[s]);
      tPose.resetToRest();
      for (let t = 0; t < target.count; t++) {
        const w = wQ[t];
        const parent = target.parents[t];
        const s = driver[t];
        if (s >= 0) quat.multiply(w, sQ[s], offsetQ[t]);
        else if (parent < 0) quat.copy(w, restQ[t]);
        else quat.multiply(w, wQ[parent], restQ[t]);
        if (s < 0) continue;
        if (parent < 0) quat.copy(local, w);
        else quat.multiply(local, quat.invert(inv, wQ[parent]), w);
        quat.normalize(local, local);
        tPose.rotations.set(local, 4 * t);
      }
      // The hips: the source's travel over the ground, scaled; written in the hips' parent's frame.
      const sh = sPose.worldViews[this.sourceHips];
      vec3.set(h, sh[12], sh[13], sh[14]);
      if (options.inPlace) vec3.set(h, this.sourceGround[0], h[1], this.sourceGround[2]);
      vec3.sub(h, h, this.sourceGround);
      vec3.scaleAndAdd(h, this.targetGround, h, this.scale);
      if (hipsParent >= 0) {
        if (movingParent) {
          tPose.computeWorld();
          if (!mat4.invert(parentInverse, tPose.worldViews[hipsParent])) mat4.identity(parentInverse);
        }
        vec3.transformMat4(p, h, parentInverse);
      } else vec3.copy(p, h);
      tPose.translations.set(p, 3 * this.hips);
      if (planter) {
        tPose.computeWorld();
        planter.record(f, sPose, tPose);
      }
      for (let k = 0; k < mapped.length; k++)
        rotations[k].set(tPose.rotations.subarray(4 * mapped[k], 4 * mapped[k] + 4), 4 * f);
      hipsTranslation.set(p, 3 * f);
    }
    if (planter) planter.plant(times, tPose, rotations, mapped, hipsTranslation, this.hips);
    const keyTimesArray = Float32Array.from(times);
    const tracks: Track[] = mapped.map((t, k) => ({
      target: target.names[t],
      path: 'rotation',
      interpolation: 'LINEAR',
      times: keyTimesArray,
      values: continuousRotations(rotations[k]),
    }));
    tracks.push({
      target: target.names[this.hips],
      path: 'translation',
      interpolation: 'LINEAR',
      times: keyTimesArray,
      values: hipsTranslation,
    });
    return createClip(options.name ?? clip.name, tracks, Math.max(clip.duration, times[frames - 1]));
  }
}

/** Retargets one clip (see {@link Retargeter} to retarget several between the same pair). */
export function retargetClip(
  source: Skeleton,
  target: Skeleton,
  clip: Clip,
  map: BoneMap,
  options: RetargetOptions = {},
): Clip {
  return new Retargeter(source, target, map).retarget(clip, options);
}

function worldRotations(pose: Pose): Float64Array {
  const out = new Float64Array(4 * pose.layout.count);
  const q = new Float64Array(4);
  for (let b = 0; b < pose.layout.count; b++) {
    rotationOfMatrix(q, pose.worldViews[b]);
    out.set(q, 4 * b);
  }
  return out;
}

/** Per bone, the mapped bones whose nearest mapped ancestor it is, largest subtree first. */
function mappedChildren(layout: SkeletonLayout, driver: Int32Array): number[][] {
  const out: number[][] = Array.from({ length: layout.count }, () => []);
  const size = new Int32Array(layout.count).fill(1);
  for (let i = layout.count - 1; i >= 0; i--) if (layout.parents[i] >= 0) size[layout.parents[i]] += size[i];
  for (let b = 0; b < layout.count; b++) {
    if (driver[b] < 0) continue;
    let a = layout.parents[b];
    while (a >= 0 && driver[a] < 0) a = layout.parents[a];
    if (a >= 0) out[a].push(b);
  }
  for (const list of out) list.sort((a, b) => size[b] - size[a]);
  return out;
}

/** True if a left and a right limb (not fingers) hang from the bone: its mapped children include both sides. */
function branchesLimbs(children: readonly number[], roleOf: ReadonlyMap<number, string>): boolean {
  const sides = new Set(
    children.map((c) => /^(left|right)(Shoulder|UpperArm|UpperLeg)$/.exec(roleOf.get(c) ?? '')?.[1]),
  );
  return sides.has('left') && sides.has('right');
}

/**
 * The rotation carrying the directions `from` onto `to`: the first pair exactly (the smallest turn), then
 * the turn about it that brings the next pair not along it into line. Identity with no pairs.
 */
function alignRotation(out: Float64Array, from: vec3[], to: vec3[]): void {
  quat.identity(out);
  const first = from.findIndex((v, k) => vec3.length(v) > 1e-9 && vec3.length(to[k]) > 1e-9);
  if (first < 0) return;
  const a = vec3.normalize(vec3.create(), from[first]);
  const b = vec3.normalize(vec3.create(), to[first]);
  quat.rotationTo(out, a, b);
  for (let k = first + 1; k < from.length; k++) {
    const u = vec3.transformQuat(vec3.create(), from[k], out);
    const v = vec3.clone(to[k]);
    // The parts across the axis b.
    vec3.scaleAndAdd(u, u, b, -vec3.dot(u, b));
    vec3.scaleAndAdd(v, v, b, -vec3.dot(v, b));
    if (vec3.length(u) < 1e-3 * vec3.length(from[k]) || vec3.length(v) < 1e-3 * vec3.length(to[k])) continue;
    vec3.normalize(u, u);
    vec3.normalize(v, v);
    const angle = Math.atan2(vec3.dot(vec3.cross(vec3.create(), u, v), b), vec3.dot(u, v));
    const twist = quat.setAxisAngle(quat.create(), b, angle);
    quat.multiply(out, twist, out);
    return;
  }
}

type Position = (bone: number) => ArrayLike<number>;

/** Hip joint → knee → ankle, averaged over the legs found (0 without legs). */
function legLength(roles: ReturnType<typeof humanoidRoles>, at: Position): number {
  const lengths: number[] = [];
  for (const side of ['left', 'right']) {
    const bones = ['UpperLeg', 'LowerLeg', 'Foot'].map((part) => roles.get(side + part)?.bone);
    if (bones.some((b) => b === undefined)) continue;
    const [a, b, c] = bones.map((x) => at(x!));
    lengths.push(distance(a, b) + distance(b, c));
  }
  return lengths.length === 0 ? 0 : lengths.reduce((x, y) => x + y) / lengths.length;
}

function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** The clip's key times, every track's merged (sorted, distinct). */
function keyTimes(clip: Clip): number[] {
  const all = new Set<number>();
  for (const track of clip.tracks) for (const t of track.times) all.add(t);
  if (all.size === 0) all.add(0);
  return [...all].sort((a, b) => a - b);
}
