// Foot planting: where the source's foot rests on the ground (low and still), the target's foot is held at
// one place, the mean of where the retargeted motion puts it over that contact, by the two-bone IK of the
// posing tools (ik/twoBone.ts) on thigh and shin; the foot keeps its retargeted world rotation. The hold
// eases in and out over a tenth of a second around each contact, so the leg never snaps.
import { quat, vec3 } from 'gl-matrix';
import type { SkeletonLayout } from '../rig/layout';
import { Pose } from '../pose/pose';
import { createTwoBoneChain, type TwoBoneChain } from '../ik/twoBone';
import { rotationOfMatrix } from '../math/transform';
import type { RoleAssignment } from './boneMap';
import type { Side } from './roles';

export interface Leg {
  readonly upper: number;
  readonly lower: number;
  readonly foot: number;
  readonly chain: TwoBoneChain;
}

/** A contact starts where the source foot is this close to its lowest, in leg lengths… */
const CONTACT_HEIGHT = 0.05;
/** …and moves slower than this, in leg lengths per second. */
const CONTACT_SPEED = 0.5;
/** Seconds over which a hold eases in before a contact and out after it. */
const EASE = 0.1;

/** The target's thigh → shin → foot on one side, all mapped and parent to child; null if it has none. */
export function legChain(
  target: SkeletonLayout,
  roles: ReadonlyMap<string, RoleAssignment>,
  side: Side,
  driver: Int32Array,
): Leg | null {
  const upper = roles.get(side + 'UpperLeg')?.bone;
  const lower = roles.get(side + 'LowerLeg')?.bone;
  const foot = roles.get(side + 'Foot')?.bone;
  if (upper === undefined || lower === undefined || foot === undefined) return null;
  if (target.parents[foot] !== lower || target.parents[lower] !== upper) return null;
  if (driver[upper] < 0 || driver[lower] < 0 || driver[foot] < 0) return null;
  // Knees bend toward the front: where the toes point, else +Z (glTF's forward for characters).
  const toes = roles.get(side + 'Toes')?.bone;
  const rest = new Pose(target);
  const bend = [0, 0, 1];
  if (toes !== undefined) {
    const w = rest.worldViews;
    const dx = w[toes][12] - w[foot][12];
    const dz = w[toes][14] - w[foot][14];
    if (Math.hypot(dx, dz) > 1e-9) [bend[0], bend[2]] = [dx, dz];
  }
  return { upper, lower, foot, chain: createTwoBoneChain(target, foot, { bendDirection: bend, softness: 0 }) };
}

export class FootPlanter {
  private readonly sourceFeet: Float64Array[];
  private readonly targetFeet: Float64Array[];
  private readonly knees: Float64Array[];
  private readonly sourceLegLength: number[];

  constructor(
    private readonly legs: readonly Leg[],
    source: SkeletonLayout,
    target: SkeletonLayout,
    frames: number,
    private readonly driver: Int32Array,
  ) {
    void target;
    this.sourceFeet = legs.map(() => new Float64Array(3 * frames));
    this.targetFeet = legs.map(() => new Float64Array(3 * frames));
    this.knees = legs.map(() => new Float64Array(3 * frames));
    const rest = new Pose(source);
    const at = (b: number) => rest.worldViews[b].subarray(12, 15);
    this.sourceLegLength = legs.map(
      (leg) =>
        vec3.distance(at(driver[leg.upper]), at(driver[leg.lower])) +
        vec3.distance(at(driver[leg.lower]), at(driver[leg.foot])),
    );
  }

  /** Remembers where the feet are at frame f (both poses' world matrices current). */
  record(f: number, sourcePose: Pose, targetPose: Pose): void {
    this.legs.forEach((leg, k) => {
      this.sourceFeet[k].set(sourcePose.worldViews[this.driver[leg.foot]].subarray(12, 15), 3 * f);
      this.targetFeet[k].set(targetPose.worldViews[leg.foot].subarray(12, 15), 3 * f);
      this.knees[k].set(targetPose.worldViews[leg.lower].subarray(12, 15), 3 * f);
    });
  }

  /** Re-poses the legs over every contact, rewriting the keyed rotations of thigh, shin and foot. */
  plant(
    times: readonly number[],
    pose: Pose,
    rotations: Float32Array[],
    mapped: readonly number[],
    hipsTranslation: Float32Array,
    hips: number,
  ): void {
    const frames = times.length;
    const slot = new Map(mapped.map((bone, k) => [bone, k]));
    const holds = this.legs.map((_, k) => this.holds(k, times));
    const goal = vec3.create();
    const footWorld = new Float64Array(4);
    const lowerWorld = new Float64Array(4);
    const local = quat.create();
    for (let f = 0; f < frames; f++) {
      if (!holds.some((h) => h.weight[f] > 0)) continue;
      pose.resetToRest();
      for (let k = 0; k < mapped.length; k++)
        pose.rotations.set(rotations[k].subarray(4 * f, 4 * f + 4), 4 * mapped[k]);
      pose.translations.set(hipsTranslation.subarray(3 * f, 3 * f + 3), 3 * hips);
      pose.computeWorld();
      this.legs.forEach((leg, k) => {
        const w = holds[k].weight[f];
        if (w <= 0) return;
        const free = this.targetFeet[k].subarray(3 * f, 3 * f + 3);
        vec3.lerp(goal, free, holds[k].at.subarray(3 * f, 3 * f + 3), w);
        rotationOfMatrix(footWorld, pose.worldViews[leg.foot]);
        if (leg.chain.solve(pose, goal, this.knees[k].subarray(3 * f, 3 * f + 3)) === 'unchanged') return;
        // The foot keeps the world rotation the retargeted motion gave it.
        rotationOfMatrix(lowerWorld, pose.worldViews[leg.lower]);
        quat.multiply(local, quat.invert(local, lowerWorld), footWorld);
        quat.normalize(local, local);
        pose.rotations.set(local, 4 * leg.foot);
        for (const bone of [leg.upper, leg.lower, leg.foot])
          rotations[slot.get(bone)!].set(pose.rotations.subarray(4 * bone, 4 * bone + 4), 4 * f);
      });
    }
  }

  /** Per frame, how much the foot is held (0…1) and where. */
  private holds(k: number, times: readonly number[]): { weight: Float64Array; at: Float64Array } {
    const frames = times.length;
    const feet = this.sourceFeet[k];
    const legLength = this.sourceLegLength[k];
    let lowest = Infinity;
    for (let f = 0; f < frames; f++) lowest = Math.min(lowest, feet[3 * f + 1]);
    const step = (a: number, b: number) =>
      Math.hypot(feet[3 * b] - feet[3 * a], feet[3 * b + 1] - feet[3 * a + 1], feet[3 * b + 2] - feet[3 * a + 2]) /
      Math.max(1e-9, Math.abs(times[b] - times[a]));
    const contact = new Uint8Array(frames);
    for (let f = 0; f < frames; f++) {
      const speed = Math.min(f > 0 ? step(f - 1, f) : Infinity, f + 1 < frames ? step(f, f + 1) : Infinity);
      contact[f] = feet[3 * f + 1] <= lowest + CONTACT_HEIGHT * legLength && speed <= CONTACT_SPEED * legLength ? 1 : 0;
    }
    const weight = new Float64Array(frames);
    const at = new Float64Array(3 * frames);
    const free = this.targetFeet[k];
    for (let start = 0; start < frames;) {
      if (!contact[start]) {
        start++;
        continue;
      }
      let end = start;
      while (end + 1 < frames && contact[end + 1]) end++;
      if (end > start) {
        const mean = vec3.create();
        for (let f = start; f <= end; f++) vec3.add(mean, mean, free.subarray(3 * f, 3 * f + 3));
        vec3.scale(mean, mean, 1 / (end - start + 1));
        for (let f = 0; f < frames; f++) {
          const gap = f < start ? times[start] - times[f] : f > end ? times[f] - times[end] : 0;
          if (gap >= EASE) continue;
          const x = 1 - gap / EASE;
          const w = x * x * (3 - 2 * x);
          if (w > weight[f]) {
            weight[f] = w;
            at.set(mean, 3 * f);
          }
        }
      }
      start = end + 1;
    }
    return { weight, at };
  }
}
