// The graph editor's curves: per channel component (location X/Y/Z, rotation as Euler X/Y/Z in degrees,
// scale X/Y/Z, each morph weight), the value at every frame and at every key. Rotations are keyed as
// quaternions; their Euler display is derived per sample and kept continuous: each angle is unwrapped to
// within 180° of the sample before it, and of the two Euler triples that give one rotation the one nearer
// the sample before is shown, so that a turn past ±180° draws as one line, not a jump.
import { TrackSampler, keyedTrack, type Clip, type Quat, type TrackPath, type Vec3 } from '@bonework/skeleton';
import { eulerDegreesToQuat, quatToEulerDegrees } from '../model/euler';

export interface CurvePoint {
  readonly time: number;
  readonly value: number;
}

export interface Curve {
  readonly target: string;
  readonly path: TrackPath;
  /** Component: 0–2 for X/Y/Z (Euler for rotations), the morph target for weights. */
  readonly axis: number;
  readonly label: string;
  readonly samples: readonly CurvePoint[];
  /** One per key of the track, in the key order of its keyed form (keyedTrack). */
  readonly keys: readonly CurvePoint[];
}

const AXES = ['X', 'Y', 'Z'];
const PATH_LABEL: Record<TrackPath, string> = {
  translation: 'location',
  rotation: 'rotation',
  scale: 'scale',
  weights: 'weight',
};

/** `angle` ± k·360 nearest to `near`. */
const unwrap = (angle: number, near: number) => angle - 360 * Math.round((angle - near) / 360);

/** The Euler triple of q nearest to `near` (both XYZ solutions, each angle unwrapped). */
export function continuousEuler(q: Quat, near: Vec3 | null): Vec3 {
  const e = quatToEulerDegrees(q);
  if (!near) return e;
  const a: Vec3 = [unwrap(e[0], near[0]), unwrap(e[1], near[1]), unwrap(e[2], near[2])];
  const f: Vec3 = [unwrap(e[0] + 180, near[0]), unwrap(180 - e[1], near[1]), unwrap(e[2] + 180, near[2])];
  const gap = (v: Vec3) => Math.abs(v[0] - near[0]) + Math.abs(v[1] - near[1]) + Math.abs(v[2] - near[2]);
  return gap(f) < gap(a) ? f : a;
}

/** The curves of the given bones' tracks, sampled at every frame from 0 to the clip's end. */
export function channelCurves(clip: Clip, bones: ReadonlySet<string>, fps: number): Curve[] {
  const curves: Curve[] = [];
  const frames = Math.max(1, Math.ceil(clip.duration * fps));
  for (const track of clip.tracks) {
    if (!bones.has(track.target)) continue;
    const sampler = new TrackSampler(track);
    const out = new Float32Array(sampler.components);
    const keys = keyedTrack(track).keys;
    const times = [
      ...new Set([
        ...Array.from({ length: frames + 1 }, (_, f) => Math.min(f / fps, clip.duration)),
        ...keys.map((k) => k.time),
      ]),
    ].sort((a, b) => a - b);
    const rotation = track.path === 'rotation';
    const width = rotation ? 3 : sampler.components;
    const samples: CurvePoint[][] = Array.from({ length: width }, () => []);
    const keyPoints: CurvePoint[][] = Array.from({ length: width }, () => []);
    const keyTimes = new Set(keys.map((k) => k.time));
    let previous: Vec3 | null = null;
    for (const time of times) {
      sampler.sample(time, out, 0);
      let v: readonly number[] = Array.from(out);
      if (rotation) v = previous = continuousEuler(v as unknown as Quat, previous);
      v.forEach((value, axis) => samples[axis].push({ time, value }));
      if (keyTimes.has(time)) v.forEach((value, axis) => keyPoints[axis].push({ time, value }));
    }
    for (let axis = 0; axis < width; axis++) {
      const name = track.path === 'weights' ? `${axis}` : AXES[axis];
      curves.push({
        target: track.target,
        path: track.path,
        axis,
        label: `${track.target} ${PATH_LABEL[track.path]} ${name}`,
        samples: samples[axis],
        keys: keyPoints[axis],
      });
    }
  }
  return curves;
}

/**
 * The key value after setting one displayed component: a rotation key's Euler angle (the others as the
 * curve shows them) becomes a quaternion again; other channels take the number as it is.
 */
export function keyValueWith(
  path: TrackPath,
  current: readonly number[],
  shown: readonly number[],
  axis: number,
  value: number,
): number[] {
  if (path !== 'rotation') return current.map((x, i) => (i === axis ? value : x));
  const euler = shown.map((x, i) => (i === axis ? value : x)) as unknown as Vec3;
  const q = eulerDegreesToQuat(euler);
  // In the hemisphere of the key as it was, so that neighbouring segments do not turn the long way.
  const dot = q.reduce((d, x, i) => d + x * current[i], 0);
  return dot < 0 ? q.map((x) => -x) : [...q];
}
