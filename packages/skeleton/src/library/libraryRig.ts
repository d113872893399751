// What the starter clips are keyed with, for any template: a pose is authored as the root's place, plain
// turns, and where each foot goes; the legs then reach their feet by the posing tools' two-bone IK with each
// foot kept flat, and the poses are sampled at 30 fps into one clip. The humanoid and quadruped libraries
// (humanoidClips.ts, quadrupedClips.ts) differ only in what they author.
import { quat } from 'gl-matrix';
import { createClip } from '../animation/clip';
import type { Clip, Track } from '../animation/clip.types';
import { createTwoBoneChain, type TwoBoneChain } from '../ik/twoBone';
import { compileSkeleton, type SkeletonLayout } from '../rig/layout';
import { Pose } from '../pose/pose';
import { rotationOfMatrix } from '../math/transform';
import { continuousRotations } from '../animation/continuity';
import type { Skeleton } from '../rig/skeleton.types';

export const LIBRARY_FPS = 30;
export const DEG = Math.PI / 180;

export type Vec3 = [number, number, number];

/** A pose at one time: what the author sets before the legs are solved. */
export interface Frame {
  /** The root bone's translation. */
  root: Vec3;
  /** Turns (radians) about X, Y and Z per bone, applied to the rest: Z first, then Y, then X. */
  turns: Record<string, Vec3>;
  /** Ankle targets by foot bone, world; a foot left out keeps its leg as turned. */
  feet: Partial<Record<string, Vec3>>;
}

/** A leg: its foot (the chain's tip, two bones below the leg's root) and which way its middle joint bends. */
export interface LegSpec {
  readonly foot: string;
  /** For a leg straight at rest: the world direction its middle joint goes (a knee of a figure facing +Z: +Z). */
  readonly bend: readonly number[];
}

export class LibraryRig {
  readonly layout: SkeletonLayout;
  readonly pose: Pose;
  readonly root: number;
  private readonly legs: readonly { readonly foot: number; readonly chain: TwoBoneChain }[];

  constructor(skeleton: Skeleton, legs: readonly LegSpec[], root = 'Hips') {
    this.layout = compileSkeleton(skeleton);
    this.pose = new Pose(this.layout);
    this.root = this.index(root);
    this.legs = legs.map(({ foot, bend }) => ({
      foot: this.index(foot),
      chain: createTwoBoneChain(this.layout, this.index(foot), { bendDirection: bend, softness: 0.02 }),
    }));
  }

  index(name: string): number {
    const i = this.layout.indexOf(name);
    if (i < 0) throw new Error(`the library template has no bone "${name}"`);
    return i;
  }

  /** A joint's world position at rest. */
  restJoint(name: string): Vec3 {
    const w = new Pose(this.layout).resetToRest().computeWorld().world;
    const i = 16 * this.index(name);
    return [w[i + 12], w[i + 13], w[i + 14]];
  }

  /** Poses the frame: root, turns, then each leg onto its foot target with the foot kept flat. */
  apply(frame: Frame): void {
    const { pose } = this;
    pose.resetToRest();
    pose.translations.set(frame.root, 3 * this.root);
    const q = quat.create();
    for (const [name, [x, y, z]] of Object.entries(frame.turns)) {
      // Z first, then Y, then X (about the parent's axes): an arm is lowered, then swung.
      quat.fromEuler(q, x / DEG, y / DEG, z / DEG, 'xyz');
      pose.rotations.set(q, 4 * this.index(name));
    }
    pose.computeWorld();
    for (const { foot, chain } of this.legs) {
      const target = frame.feet[this.layout.names[foot]];
      if (!target) continue;
      chain.solve(pose, target);
      // The foot's world rotation back to its rest (flat on the ground): undo what its parents turned.
      const parent = pose.worldViews[this.layout.parents[foot]];
      const m = new Float32Array(4);
      rotationOfMatrix(m, parent); // columns normalised: solves may leave 1e-7 of scale
      quat.invert(m, m);
      pose.rotations.set(m, 4 * foot);
    }
    pose.computeWorld();
  }
}

/** Samples `at` over `duration` seconds (both ends keyed) into one clip of the template's bones. */
export function bake(rig: LibraryRig, name: string, duration: number, at: (t: number) => Frame): Clip {
  const frames = Math.round(duration * LIBRARY_FPS) + 1;
  const n = rig.layout.count;
  const times = Float32Array.from({ length: frames }, (_, k) => k / LIBRARY_FPS);
  const rotations = Array.from({ length: n }, () => new Float32Array(4 * frames));
  const root = new Float32Array(3 * frames);
  for (let k = 0; k < frames; k++) {
    rig.apply(at(times[k]));
    for (let b = 0; b < n; b++) {
      rotations[b].set(rig.pose.rotations.subarray(4 * b, 4 * b + 4), 4 * k);
    }
    root.set(rig.pose.translations.subarray(3 * rig.root, 3 * rig.root + 3), 3 * k);
  }
  const tracks: Track[] = [
    { target: rig.layout.names[rig.root], path: 'translation', interpolation: 'LINEAR', times, values: root },
  ];
  rig.layout.names.forEach((bone, b) =>
    tracks.push({
      target: bone,
      path: 'rotation',
      interpolation: 'LINEAR',
      times,
      values: continuousRotations(rotations[b]),
    }),
  );
  return createClip(name, tracks);
}

export const smooth = (s: number) => s * s * (3 - 2 * s);

/** A foot's gait: where it is in the cycle, and where it stands at mid-stance when the body is at 0. */
export interface FootPlan {
  /** Share of the cycle by which this foot is ahead of the cycle's start (0 for the first to plant). */
  readonly offset: number;
  /** The ankle's place under the body at mid-stance (x and z), and its height on the ground. */
  readonly x: number;
  readonly z: number;
  readonly y: number;
}

export interface GaitTiming {
  /** Metres the body travels per cycle. */
  readonly stride: number;
  /** Share of the cycle a foot is on the ground. */
  readonly duty: number;
  readonly lift: number;
}

/**
 * Where a foot is at cycle phase `phase` (0..1 and on): its ankle in world, and whether it is planted. It stays
 * put through its stance, under its place at mid-stance (the body is at stride · phase), then swings forward.
 */
export function footAt(g: GaitTiming, foot: FootPlan, phase: number): { at: Vec3; planted: boolean } {
  const cycle = phase + foot.offset;
  const n = Math.floor(cycle);
  const p = cycle - n;
  const planted = p < g.duty;
  const s = planted ? 0 : (p - g.duty) / (1 - g.duty);
  const z = foot.z + g.stride * (n + (planted ? 0 : smooth(s)) + g.duty / 2 - foot.offset);
  const y = foot.y + (planted ? 0 : g.lift * Math.sin(Math.PI * s));
  return { at: [foot.x, y, z], planted };
}
