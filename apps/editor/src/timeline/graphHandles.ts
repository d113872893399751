// Bezier handles as the graph editor draws them: in the curve's display units (rotations as Euler degrees,
// see graphCurves.ts), and back from a dragged display slope to the key's own slope (a quaternion per
// second for rotations). Only sides whose segment is bezier have a handle to draw, as in Blender.
import { slopesOf, type Key, type Quat, type TrackPath, type Vec3 } from '@bonework/skeleton';
import { eulerDegreesToQuat } from '../model/euler';
import { continuousEuler } from './graphCurves';

export type Side = 'in' | 'out';

export interface HandlePoint {
  readonly side: Side;
  readonly time: number;
  readonly value: number;
}

/** Seconds of the central difference that turns quaternion slopes into Euler ones and back. */
const H = 1e-4;

const unit = (q: readonly number[]) => {
  const l = Math.hypot(...q);
  return q.map((x) => x / l) as unknown as Quat;
};

/** The Euler rate (degrees per second) of a rotation key moving at quaternion slope m, on the branch `shown`. */
function eulerRate(q: readonly number[], m: readonly number[], shown: Vec3): number[] {
  const ahead = continuousEuler(unit(q.map((x, i) => x + H * m[i])), shown);
  const behind = continuousEuler(unit(q.map((x, i) => x - H * m[i])), shown);
  return ahead.map((x, i) => (x - behind[i]) / (2 * H));
}

/** The quaternion slope of a rotation key whose Euler angles `shown` move at `rate` degrees per second. */
function quatRate(q: readonly number[], rate: readonly number[], shown: Vec3): number[] {
  const at = (s: number) => {
    const p = eulerDegreesToQuat(shown.map((x, i) => x + s * H * rate[i]) as unknown as Vec3);
    const dot = p.reduce((d, x, i) => d + x * q[i], 0);
    return dot < 0 ? p.map((x) => -x) : [...p];
  };
  const ahead = at(1),
    behind = at(-1);
  return ahead.map((x, i) => (x - behind[i]) / (2 * H));
}

/** A side's slope in display units per second (every component shown for the key). */
export function displaySlope(path: TrackPath, keys: readonly Key[], k: number, side: Side, shown: readonly number[]) {
  const m = slopesOf(keys, k)[side];
  if (!m) return null;
  return path === 'rotation' ? eulerRate(keys[k].value, m, shown as Vec3) : [...m];
}

/** The handles of key k to draw on one component (`axis`) of its curve, whose key shows `shown`. */
export function handlePoints(
  path: TrackPath,
  keys: readonly Key[],
  k: number,
  axis: number,
  shown: readonly number[],
): HandlePoint[] {
  const points: HandlePoint[] = [];
  const bezier = { in: keys[k - 1]?.interpolation === 'bezier', out: keys[k].interpolation === 'bezier' };
  for (const side of ['in', 'out'] as const) {
    const neighbour = keys[side === 'in' ? k - 1 : k + 1];
    const rate = bezier[side] && neighbour ? displaySlope(path, keys, k, side, shown) : null;
    if (!rate) continue;
    const dt = (neighbour.time - keys[k].time) / 3; // negative on the in side
    points.push({ side, time: keys[k].time + dt, value: shown[axis] + rate[axis] * dt });
  }
  return points;
}

/**
 * The key's slope (its own units per second) after the `side` handle of one displayed component is dragged
 * to have `slope` display units per second; the other components keep theirs.
 */
export function keySlopeWith(
  path: TrackPath,
  keys: readonly Key[],
  k: number,
  side: Side,
  shown: readonly number[],
  axis: number,
  slope: number,
): number[] | null {
  const rate = displaySlope(path, keys, k, side, shown);
  if (!rate) return null;
  rate[axis] = slope;
  return path === 'rotation' ? quatRate(keys[k].value, rate, shown as Vec3) : rate;
}
