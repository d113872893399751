// The starter clips, keyed by the project itself on the humanoid template (CC0): each is a pure function of
// time that poses the template, sampled at 30 fps (libraryRig.ts). Gaits are planned where the feet go, not
// by turning joints: each foot's path over the ground is laid out first (a stance phase in which it stays put
// while the hips move on, then a swing forward with a lift), the hips ride as high as both stance legs allow,
// and the legs reach their feet by the posing tools' two-bone IK. So the feet plant by construction and the
// walk's stride is what the plan says. Arms, spine and head are plain rotations (the template's rests are
// identity, so a local rotation is a turn from the T-pose).
import type { Clip } from '../animation/clip.types';
import type { Skeleton } from '../rig/skeleton.types';
import { templateSkeleton } from '../templates';
import { bake, DEG, footAt, LibraryRig, smooth, type Frame, type FootPlan, type Vec3 } from './libraryRig';

/** The template the library is keyed on (1.8 m, feet on y = 0, facing +Z). */
export const LIBRARY_HEIGHT = 1.8;

export function librarySkeleton(): Skeleton {
  return templateSkeleton('humanoid', { height: LIBRARY_HEIGHT });
}

const H = LIBRARY_HEIGHT;
const ANKLE = 0.04 * H;
const FOOT_X = 0.06 * H;

type Side = 'L' | 'R';
const SIDES: readonly Side[] = ['L', 'R'];

/** The humanoid's frame: hips and turns as any template's, the ankles by side. */
interface HumanoidFrame {
  hips: Vec3;
  turns: Frame['turns'];
  feet: Partial<Record<Side, Vec3>>;
}

class Rig {
  readonly rig: LibraryRig;
  readonly layout: LibraryRig['layout'];
  readonly hipsRestY: number;
  /** Hip joint below the hips joint, and the leg's reach (thigh + shin). */
  readonly hipDrop: number;
  readonly reach: number;
  /** The knee's rest height and the thigh's length (a seat's height, and how far behind the knees it is). */
  readonly kneeY: number;
  readonly thigh: number;

  constructor(skeleton: Skeleton) {
    const bend = [0, 0, 1];
    this.rig = new LibraryRig(skeleton, [
      { foot: 'Foot.L', bend },
      { foot: 'Foot.R', bend },
    ]);
    this.layout = this.rig.layout;
    const y = (name: string) => this.rig.restJoint(name)[1];
    this.hipsRestY = y('Hips');
    this.hipDrop = this.hipsRestY - y('UpperLeg.L');
    this.reach = y('UpperLeg.L') - y('Foot.L');
    this.kneeY = y('LowerLeg.L');
    this.thigh = y('UpperLeg.L') - this.kneeY;
  }
}

function bakeHumanoid(rig: Rig, name: string, duration: number, at: (t: number) => HumanoidFrame): Clip {
  return bake(rig.rig, name, duration, (t) => {
    const { hips, turns, feet } = at(t);
    return { root: hips, turns, feet: { 'Foot.L': feet.L, 'Foot.R': feet.R } };
  });
}

interface Gait {
  /** Seconds per cycle (two steps). */
  readonly period: number;
  /** Metres the body travels per cycle. */
  readonly stride: number;
  /** Share of the cycle a foot is on the ground (> 0.5 walks, < 0.5 runs with a flight phase). */
  readonly duty: number;
  readonly lift: number;
  /** Hips held this far below their rest height at most (a crouch walks low). */
  readonly crouch: number;
  readonly armSwing: number;
  readonly elbow: number;
  readonly lean: number;
}

/** The two feet of a biped gait: the right half a cycle after the left, each under its hip at mid-stance. */
const FEET: Record<Side, FootPlan> = {
  L: { offset: 0, x: FOOT_X, z: 0, y: ANKLE },
  R: { offset: 0.5, x: -FOOT_X, z: 0, y: ANKLE },
};

function gait(rig: Rig, name: string, g: Gait): Clip {
  const hipsAt = (t: number) => {
    const phase = t / g.period;
    const z = g.stride * phase;
    // As high as every foot allows (97 % of the leg's reach), and no higher than the gait's height.
    let y = rig.hipsRestY - g.crouch;
    for (const side of SIDES) {
      const { at } = footAt(g, FEET[side], phase);
      const dz = at[2] - z;
      const room = (0.97 * rig.reach) ** 2 - dz * dz;
      if (room > 0) y = Math.min(y, at[1] + Math.sqrt(room) + rig.hipDrop);
    }
    return { phase, x: 0.012 * H * Math.sin(2 * Math.PI * phase), y, z };
  };
  return bakeHumanoid(rig, name, g.period, (t) => {
    const { phase, x, y, z } = hipsAt(t);
    const w = 2 * Math.PI * phase;
    // The left foot swings forward in the second half of its cycle: the right arm with it.
    const swing = g.armSwing * Math.cos(w);
    return {
      hips: [x, y, z],
      turns: {
        Hips: [0, 0.08 * Math.sin(w), 0],
        Spine: [g.lean, -0.06 * Math.sin(w), 0],
        Chest: [0, -0.06 * Math.sin(w), 0],
        Head: [-g.lean, 0.04 * Math.sin(w), 0],
        'UpperArm.L': [swing, 0, -72 * DEG],
        'UpperArm.R': [-swing, 0, 72 * DEG],
        'LowerArm.L': [0, -g.elbow, 0],
        'LowerArm.R': [0, g.elbow, 0],
      },
      feet: { L: footAt(g, FEET.L, phase).at, R: footAt(g, FEET.R, phase).at },
    };
  });
}

/** Both feet where they stand at rest. */
const standing = (): Partial<Record<Side, Vec3>> => ({
  L: [FOOT_X, ANKLE, 0],
  R: [-FOOT_X, ANKLE, 0],
});

function idle(rig: Rig): Clip {
  const period = 3;
  return bakeHumanoid(rig, 'Idle', period, (t) => {
    const w = (2 * Math.PI * t) / period;
    return {
      hips: [0.01 * H * Math.sin(w), rig.hipsRestY - 0.015 * H - 0.004 * H * Math.cos(2 * w), 0],
      turns: {
        Spine: [0.02 * Math.sin(2 * w), 0, 0],
        Chest: [0.03 * Math.sin(2 * w), 0.03 * Math.sin(w), 0],
        Head: [-0.04 * Math.sin(2 * w), 0.1 * Math.sin(w), 0],
        'UpperArm.L': [0.05 * Math.sin(w), 0, -75 * DEG],
        'UpperArm.R': [-0.05 * Math.sin(w), 0, 75 * DEG],
        'LowerArm.L': [0, -0.25, 0],
        'LowerArm.R': [0, 0.25, 0],
      },
      feet: standing(),
    };
  });
}

function wave(rig: Rig): Clip {
  const period = 2;
  return bakeHumanoid(rig, 'Wave', period, (t) => {
    const w = (2 * Math.PI * t) / period;
    return {
      hips: [0.005 * H * Math.sin(w), rig.hipsRestY - 0.015 * H, 0],
      turns: {
        Chest: [0, 0, 0.04],
        Head: [0, -0.15, 0.05],
        'UpperArm.L': [0, 0, -75 * DEG],
        // The right arm up beside the head, the forearm swinging side to side twice a cycle.
        'UpperArm.R': [0, -0.2, -20 * DEG],
        'LowerArm.R': [0, 0, -(70 + 25 * Math.sin(2 * w)) * DEG],
        'LowerArm.L': [0, -0.25, 0],
      },
      feet: standing(),
    };
  });
}

function jump(rig: Rig): Clip {
  const duration = 1.6;
  const crouch = 0.12 * H;
  // Crouch (0–0.4 s), push off (to 0.55), flight (to 1.05: a parabola), land and absorb, stand up (to 1.6).
  const takeoff = 0.55;
  const landing = 1.05;
  const flight = landing - takeoff;
  const g = (8 * 0.15 * H) / (flight * flight); // apex 0.15 H above the push-off height
  const standY = rig.hipsRestY - 0.01 * H;
  return bakeHumanoid(rig, 'Jump', duration, (t) => {
    let y: number;
    let tuck = 0;
    if (t < 0.4) y = standY - crouch * smooth(t / 0.4);
    else if (t < takeoff) y = standY - crouch + crouch * smooth((t - 0.4) / (takeoff - 0.4));
    else if (t < landing) {
      const s = t - takeoff;
      y = standY + (g * flight * s) / 2 - (g * s * s) / 2;
      tuck = Math.sin((Math.PI * s) / flight);
    } else if (t < 1.25) y = standY - crouch * smooth((t - landing) / 0.2);
    else y = standY - crouch + crouch * smooth((t - 1.25) / 0.35);
    // On the ground the ankles stay put; in the air they hang under the hips, tucked up a little.
    const airborne = t > takeoff && t < landing;
    const hang = Math.max(ANKLE, y - rig.hipsRestY + ANKLE + 0.25 * tuck * H * 0.3);
    const foot = (x: number): Vec3 => [x, airborne ? hang : ANKLE, 0.02 * tuck];
    const arms = t < takeoff ? 0.6 * smooth(Math.min(1, t / 0.4)) : airborne ? -1.2 * tuck : 0.3;
    return {
      hips: [0, y, 0],
      turns: {
        Spine: [0.25 * (standY - y > 0 ? (standY - y) / crouch : 0), 0, 0],
        'UpperArm.L': [arms, 0, -70 * DEG],
        'UpperArm.R': [arms, 0, 70 * DEG],
        'LowerArm.L': [0, -0.3, 0],
        'LowerArm.R': [0, 0.3, 0],
      },
      feet: { L: foot(FOOT_X), R: foot(-FOOT_X) },
    };
  });
}

/**
 * Sits down onto a seat at knee height behind the feet, which stay where they stand: the hips go back and
 * down until the thighs are level (the hip joints at the knees' rest height, a thigh's length behind them),
 * so the shins end upright. The body leans forward over the feet on the way down and sits up at the end.
 */
function sitDown(rig: Rig): Clip {
  const duration = 2.4;
  const start = rig.hipsRestY - 0.015 * H; // the Idle's standing height
  const seated = rig.kneeY + rig.hipDrop;
  // Stand (to 0.3 s), lower (to 1.7 s), then sit still.
  return bakeHumanoid(rig, 'Sit down', duration, (t) => {
    const s = smooth(Math.min(1, Math.max(0, (t - 0.3) / 1.4)));
    // The hips go back a little ahead of going down, as one reaches for a seat.
    const back = smooth(Math.min(1, Math.max(0, (t - 0.3) / 1.2)));
    const lean = 0.5 * Math.sin(Math.PI * s);
    const arms = 0.6 * Math.sin(Math.PI * s);
    return {
      hips: [0, start + (seated - start) * s, -rig.thigh * back],
      turns: {
        Spine: [lean, 0, 0],
        Chest: [0.4 * lean, 0, 0],
        Head: [-0.6 * lean, 0, 0],
        'UpperArm.L': [arms, 0, -75 * DEG],
        'UpperArm.R': [arms, 0, 75 * DEG],
        'LowerArm.L': [0, -0.25, 0],
        'LowerArm.R': [0, 0.25, 0],
      },
      feet: standing(),
    };
  });
}

/** Every joint in turn bends forward and back, then sideways (0.8 s each): for checking weights. */
function rangeOfMotion(rig: Rig): Clip {
  const bones = rig.layout.names.filter((n) => n !== 'Toe.L' && n !== 'Toe.R');
  const each = 0.8;
  return bakeHumanoid(rig, 'Range of motion', each * bones.length, (t) => {
    const i = Math.min(bones.length - 1, Math.floor(t / each));
    const s = (t - i * each) / each;
    const bend = 45 * DEG * Math.sin(2 * Math.PI * s) * (s < 0.5 ? 1 : 0);
    const side = 30 * DEG * Math.sin(2 * Math.PI * s) * (s >= 0.5 ? 1 : 0);
    return { hips: [0, rig.hipsRestY, 0], turns: { [bones[i]]: [bend, 0, side] }, feet: {} };
  });
}

/** The humanoid starter library: Idle, Walk, Run, Crouch walk, Jump, Wave, Sit down, Range of motion. */
export function humanoidClips(): Clip[] {
  const rig = new Rig(librarySkeleton());
  return [
    idle(rig),
    gait(rig, 'Walk', {
      period: 1.1,
      stride: 0.36 * 2 * H * 0.85,
      duty: 0.62,
      lift: 0.05 * H,
      crouch: 0.01 * H,
      armSwing: 0.35,
      elbow: 0.3,
      lean: 0.03,
    }),
    gait(rig, 'Run', {
      period: 0.7,
      stride: 1.0 * H,
      duty: 0.38,
      lift: 0.12 * H,
      crouch: 0.04 * H,
      armSwing: 0.7,
      elbow: 1.4,
      lean: 0.15,
    }),
    gait(rig, 'Crouch walk', {
      period: 1.4,
      stride: 0.4 * H,
      duty: 0.65,
      lift: 0.05 * H,
      crouch: 0.15 * H,
      armSwing: 0.2,
      elbow: 0.6,
      lean: 0.35,
    }),
    jump(rig),
    wave(rig),
    sitDown(rig),
    rangeOfMotion(rig),
  ];
}
