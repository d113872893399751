// The quadruped starter clips, keyed by the project itself on the quadruped template (CC0), as the humanoid's
// are (libraryRig.ts): each foot's path is planned first, the body rides as high as every leg allows, and the
// legs reach their feet by two-bone IK, so planted feet stay put by construction. The footfalls are the
// textbook ones: the walk is a lateral-sequence walk (left hind, left fore, right hind, right fore, a quarter
// cycle apart, three or four feet down at any time), the trot moves diagonal pairs together half a cycle apart.
import type { Clip } from '../animation/clip.types';
import type { Skeleton } from '../rig/skeleton.types';
import { templateSkeleton } from '../templates';
import { bake, footAt, LibraryRig, smooth, type FootPlan, type GaitTiming, type Vec3 } from './libraryRig';

/** The template the library is keyed on: 1 m from tail root to nose, back 0.55 m up, feet on y = 0, facing +Z. */
export const QUADRUPED_LIBRARY_LENGTH = 1;

export function quadrupedLibrarySkeleton(): Skeleton {
  return templateSkeleton('quadruped', { length: QUADRUPED_LIBRARY_LENGTH });
}

/** The four feet, hind legs first (a walk starts from a hind foot). */
export const QUADRUPED_FEET = ['BackFoot.L', 'FrontFoot.L', 'BackFoot.R', 'FrontFoot.R'] as const;
type Foot = (typeof QUADRUPED_FEET)[number];

/** Each leg's root joint (where it hangs from the body), by foot. */
const LEG_ROOT: Record<Foot, string> = {
  'BackFoot.L': 'BackUpperLeg.L',
  'BackFoot.R': 'BackUpperLeg.R',
  'FrontFoot.L': 'FrontUpperLeg.L',
  'FrontFoot.R': 'FrontUpperLeg.R',
};

class QuadrupedRig {
  readonly rig: LibraryRig;
  readonly hipsRest: Vec3;
  readonly feetRest: Record<Foot, Vec3>;
  /** Each leg's root from the hips joint at rest, and its reach (root to ankle at rest: the legs stand straight). */
  readonly rootOffset: Record<Foot, Vec3>;
  readonly reach: Record<Foot, number>;

  constructor(skeleton: Skeleton) {
    // The middle joints bend back (the template's IK chains' poles): a fore leg's elbow, a hind leg's hock.
    this.rig = new LibraryRig(
      skeleton,
      QUADRUPED_FEET.map((foot) => ({ foot, bend: [0, 0, -1] })),
    );
    this.hipsRest = this.rig.restJoint('Hips');
    const feet = {} as Record<Foot, Vec3>;
    const offsets = {} as Record<Foot, Vec3>;
    const reach = {} as Record<Foot, number>;
    for (const foot of QUADRUPED_FEET) {
      const root = this.rig.restJoint(LEG_ROOT[foot]);
      feet[foot] = this.rig.restJoint(foot);
      offsets[foot] = [0, 1, 2].map((k) => root[k] - this.hipsRest[k]) as Vec3;
      reach[foot] = Math.hypot(...([0, 1, 2].map((k) => root[k] - feet[foot][k]) as Vec3));
    }
    this.feetRest = feet;
    this.rootOffset = offsets;
    this.reach = reach;
  }

  /** The highest the hips can be at `z` (body level) with every foot at `feet`, and no higher than `cap`. */
  hipsHeight(z: number, feet: Record<Foot, Vec3>, cap: number): number {
    let y = cap;
    for (const foot of QUADRUPED_FEET) {
      const dz = feet[foot][2] - (z + this.rootOffset[foot][2]);
      const room = (0.97 * this.reach[foot]) ** 2 - dz * dz;
      if (room > 0) y = Math.min(y, feet[foot][1] + Math.sqrt(room) - this.rootOffset[foot][1]);
    }
    return y;
  }
}

interface Gait extends GaitTiming {
  readonly period: number;
  /** Per foot, the share of the cycle by which it is ahead (footAt's offset). */
  readonly offsets: Record<Foot, number>;
  /** How far the back sways side to side (radians), and the tail with it. */
  readonly sway: number;
}

function gait(q: QuadrupedRig, name: string, g: Gait): Clip {
  const plan = (foot: Foot): FootPlan => ({
    offset: g.offsets[foot],
    x: q.feetRest[foot][0],
    z: q.feetRest[foot][2],
    y: q.feetRest[foot][1],
  });
  const plans = Object.fromEntries(QUADRUPED_FEET.map((f) => [f, plan(f)])) as Record<Foot, FootPlan>;
  return bake(q.rig, name, g.period, (t) => {
    const phase = t / g.period;
    const z = q.hipsRest[2] + g.stride * phase;
    const feet = Object.fromEntries(QUADRUPED_FEET.map((f) => [f, footAt(g, plans[f], phase).at])) as Record<
      Foot,
      Vec3
    >;
    const y = q.hipsHeight(z, feet, q.hipsRest[1] - 0.01);
    const w = 2 * Math.PI * phase;
    return {
      root: [0, y, z],
      turns: {
        Hips: [0, g.sway * Math.sin(w), 0],
        Chest: [0, -2 * g.sway * Math.sin(w), 0],
        Neck: [0.05 * Math.sin(2 * w), g.sway * Math.sin(w), 0],
        Tail: [0.1, 2 * g.sway * Math.sin(w), 0],
        'Tail.001': [0, 2 * g.sway * Math.sin(w), 0],
      },
      feet,
    };
  });
}

function idle(q: QuadrupedRig): Clip {
  const period = 3;
  return bake(q.rig, 'Idle', period, (t) => {
    const w = (2 * Math.PI * t) / period;
    return {
      root: [0, q.hipsRest[1] - 0.01 - 0.004 * (1 - Math.cos(2 * w)), q.hipsRest[2]],
      turns: {
        // Breathing in the chest; the head looks left and right; the tail wags three times a cycle.
        Chest: [0.015 * Math.sin(2 * w), 0, 0],
        Neck: [0.05 * Math.sin(w), 0.25 * Math.sin(w), 0],
        Head: [0, 0.1 * Math.sin(w), 0],
        Tail: [0.2, 0.35 * Math.sin(3 * w), 0],
        'Tail.001': [0, 0.35 * Math.sin(3 * w), 0],
      },
      feet: { ...q.feetRest },
    };
  });
}

/**
 * Sits: the four feet stay where they stand; the hips go straight down, and the body pitches up about them
 * as far as keeps the fore legs at 95 % of their reach, so the fore legs stay near straight and the chest up.
 * Neck and tail turn back by the pitch (the head stays level, the tail off the ground).
 */
function sit(q: QuadrupedRig): Clip {
  const duration = 2;
  const standY = q.hipsRest[1] - 0.01;
  const seatY = q.hipsRest[1] * 0.36;
  const fore = 'FrontFoot.L';
  const foot = q.feetRest[fore];
  const [, oy, oz] = q.rootOffset[fore];
  /** The fore leg's length (shoulder to ankle) with the hips at `y` and the body pitched up by `pitch`. */
  const foreLength = (y: number, pitch: number) => {
    const c = Math.cos(pitch),
      s = Math.sin(pitch);
    const shoulderY = y + oy * c + oz * s;
    const shoulderZ = q.hipsRest[2] + oz * c - oy * s;
    return Math.hypot(shoulderY - foot[1], shoulderZ - foot[2]);
  };
  const standing = foreLength(standY, 0);
  return bake(q.rig, 'Sit', duration, (t) => {
    const s = smooth(Math.min(1, Math.max(0, (t - 0.3) / 1.2)));
    const y = standY + (seatY - standY) * s;
    const want = standing + (0.95 * q.reach[fore] - standing) * s;
    // The fore leg lengthens as the body pitches up (for the pitches a sit takes): bisect for the length wanted.
    let low = 0,
      high = (70 * Math.PI) / 180;
    for (let k = 0; k < 50 && s > 0; k++) {
      const mid = (low + high) / 2;
      if (foreLength(y, mid) < want) low = mid;
      else high = mid;
    }
    const pitch = s > 0 ? (low + high) / 2 : 0;
    return {
      root: [0, y, q.hipsRest[2]],
      turns: {
        // A turn about -X raises the nose.
        Hips: [-pitch, 0, 0],
        Neck: [0.8 * pitch, 0, 0],
        Tail: [pitch, 0, 0],
      },
      feet: { ...q.feetRest },
    };
  });
}

/** The quadruped starter library: Idle, Walk, Trot, Sit. */
export function quadrupedClips(): Clip[] {
  const q = new QuadrupedRig(quadrupedLibrarySkeleton());
  return [
    idle(q),
    gait(q, 'Walk', {
      period: 1.1,
      stride: 0.45,
      // Each foot is down 78 % of the cycle: one foot swings at a time, and for a moment none.
      duty: 0.78,
      lift: 0.06,
      // Footfalls left hind (0), left fore (a quarter later), right hind (half), right fore (three quarters).
      offsets: { 'BackFoot.L': 0, 'FrontFoot.L': 0.75, 'BackFoot.R': 0.5, 'FrontFoot.R': 0.25 },
      sway: 0.05,
    }),
    gait(q, 'Trot', {
      period: 0.5,
      stride: 0.7,
      // A slow trot: each pair is down a little over half the cycle, so one pair lands before the other lifts.
      duty: 0.55,
      lift: 0.08,
      // Diagonal pairs: left fore with right hind, then right fore with left hind.
      offsets: { 'FrontFoot.L': 0, 'BackFoot.R': 0, 'FrontFoot.R': 0.5, 'BackFoot.L': 0.5 },
      sway: 0.03,
    }),
    sit(q),
  ];
}
