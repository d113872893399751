// The authoring form of a track: keys with their own interpolation (constant, linear, bezier) and bezier
// handles, as an animator edits them. glTF has one interpolation per track, so the document keeps the glTF
// Track and this form is derived from it (`keyedTrack`) and written back (`toGltfTrack`); the two convert
// exactly, so nothing needs storing beside the clip and clips imported from any glTF file are editable.
//
// Encoding (toGltfTrack):
//  - every segment constant → STEP; no bezier segment → LINEAR (rotations slerp, as glTF's LINEAR);
//    any bezier segment → CUBICSPLINE.
//  - a constant segment inside a LINEAR or CUBICSPLINE track becomes a *hold key*: the value of the key
//    repeated one float32 step before the next key (the largest float32 below its time), with zero tangents.
//    The curve then equals the authored one at every float32 time; only times strictly between those two
//    adjacent floats (a gap of ~6e-8 s at 1 s) see the jump. Decoding recognises hold keys and hides them.
//  - bezier segment k → k+1 with control points P0 = v_k, P1 = outHandle_k, P2 = inHandle_{k+1}, P3 = v_{k+1},
//    handles at one third of the interval in time. B'(0) = 3(P1 − P0) per unit u and t = t_k + u·Δt, so the
//    derivative per second is 3(P1 − P0)/Δt: that is glTF's out-tangent b_k (glTF multiplies tangents by Δt
//    when it samples: m0 = Δt·b_k = 3(P1 − P0), which makes its Hermite segment this very Bezier). Likewise
//    a_{k+1} = 3(P3 − P2)/Δt. A null handle is automatic (see autoTangent).
//  - linear segments in a CUBICSPLINE track: both tangents = the slope (v_{k+1} − v_k)/Δt, an exact straight
//    line; for rotations that is a normalized lerp (glTF cannot slerp inside a cubic track).
import type { Interpolation, Track, TrackPath } from '../clip.types';
import { trackComponents } from '../clip';
import { autoClampedSlope } from './tangents';

export type KeyInterpolation = 'constant' | 'linear' | 'bezier';

export interface Key {
  /** Seconds (a float32 value: glTF stores float32 times). */
  readonly time: number;
  readonly value: readonly number[];
  /** How the curve leaves this key for the next one (as in Blender). On the last key it is that of the segment before it. */
  readonly interpolation: KeyInterpolation;
  /** Bezier control point before the key (one third of the previous interval earlier), in value units; null = automatic. */
  readonly inHandle: readonly number[] | null;
  /** Bezier control point after the key (one third of the next interval later); null = automatic. */
  readonly outHandle: readonly number[] | null;
}

export interface KeyedTrack {
  readonly target: string;
  readonly path: TrackPath;
  /** Strictly increasing times; rotations as unit quaternions, each in the hemisphere of the one before. */
  readonly keys: readonly Key[];
}

/** The largest float32 below `time` (time > 0): where a hold key goes. */
export function holdTime(time: number): number {
  const f = new Float32Array([time]);
  const bits = new Uint32Array(f.buffer);
  bits[0] = f[0] > 0 ? bits[0] - 1 : bits[0] + 1; // positive floats order like their bit patterns
  return f[0];
}

const cache = new WeakMap<Track, KeyedTrack>();

function vectorAt(values: Float32Array, start: number, width: number): number[] {
  return Array.from(values.subarray(start, start + width));
}

function equalAt(values: Float32Array, a: number, b: number, width: number): boolean {
  for (let i = 0; i < width; i++) if (values[a + i] !== values[b + i]) return false;
  return true;
}

function zeroAt(values: Float32Array, a: number, width: number): boolean {
  for (let i = 0; i < width; i++) if (values[a + i] !== 0) return false;
  return true;
}

/** The authoring form of a glTF track (cached per track object: tracks are immutable). */
export function keyedTrack(track: Track): KeyedTrack {
  let keyed = cache.get(track);
  if (!keyed) cache.set(track, (keyed = decode(track)));
  return keyed;
}

function decode(track: Track): KeyedTrack {
  const { times, values, interpolation } = track;
  const width = trackComponents(track);
  const n = times.length;
  const cubic = interpolation === 'CUBICSPLINE';
  const stride = cubic ? 3 * width : width;
  const value = (j: number) => (cubic ? j * stride + width : j * stride);
  const inTangent = (j: number) => j * stride;
  const outTangent = (j: number) => j * stride + 2 * width;
  const isHold = (j: number) =>
    interpolation !== 'STEP' &&
    j >= 1 &&
    j + 1 < n &&
    times[j] === holdTime(times[j + 1]) &&
    equalAt(values, value(j), value(j - 1), width) &&
    (!cubic ||
      (zeroAt(values, outTangent(j - 1), width) &&
        zeroAt(values, inTangent(j), width) &&
        zeroAt(values, outTangent(j), width)));

  const isLine = (j: number) => {
    const dt = times[j + 1] - times[j];
    const near = (x: number, slope: number) => Math.abs(x - slope) <= 1e-5 * Math.max(1, Math.abs(slope));
    for (let i = 0; i < width; i++) {
      const slope = (values[value(j + 1) + i] - values[value(j) + i]) / dt;
      if (!near(values[outTangent(j) + i], slope) || !near(values[inTangent(j + 1) + i], slope)) return false;
    }
    return true;
  };
  // A cubic track was written for a bezier segment: when every segment is also a straight line (e.g. a
  // bezier between equal values with flat handles, the same curve), they are read back as bezier.
  let anyCurve = false;
  if (cubic) for (let j = 0; j + 1 < n && !anyCurve; j++) anyCurve = !isHold(j + 1) && !isLine(j);

  const keys: Key[] = [];
  const single: KeyInterpolation =
    interpolation === 'STEP' ? 'constant' : interpolation === 'LINEAR' ? 'linear' : 'bezier';
  let inHandle: number[] | null = null;
  for (let j = 0; j < n; j++) {
    const v = vectorAt(values, value(j), width);
    let mode: KeyInterpolation;
    let outHandle: number[] | null = null;
    let next = j + 1;
    if (j === n - 1) mode = keys.length ? keys[keys.length - 1].interpolation : single;
    else if (interpolation === 'STEP') mode = 'constant';
    else if (isHold(j + 1)) {
      mode = 'constant';
      next = j + 2;
    } else if (!cubic) mode = 'linear';
    else if (anyCurve && isLine(j)) mode = 'linear';
    else {
      const dt = times[j + 1] - times[j];
      const b = vectorAt(values, outTangent(j), width);
      mode = 'bezier';
      outHandle = v.map((x, i) => x + (b[i] * dt) / 3);
    }
    keys.push({ time: times[j], value: v, interpolation: mode, inHandle, outHandle });
    inHandle = null;
    if (mode === 'bezier' && j < n - 1) {
      const dt = times[j + 1] - times[j];
      const a = vectorAt(values, inTangent(j + 1), width);
      const w = vectorAt(values, value(j + 1), width);
      inHandle = w.map((x, i) => x - (a[i] * dt) / 3);
    }
    j = next - 1;
  }
  return { target: track.target, path: track.path, keys };
}

/** The automatic tangent (per second) at key k: auto-clamped (see tangents.ts), Blender's default. */
export function autoTangent(keys: readonly Key[], k: number): number[] {
  return autoClampedSlope(keys, k);
}

/** The Bezier control points of segment k → k + 1 (explicit handles, or automatic ones). */
export function segmentHandles(keys: readonly Key[], k: number): [readonly number[], readonly number[]] {
  const a = keys[k],
    b = keys[k + 1];
  const dt = b.time - a.time;
  const out = a.outHandle ?? autoTangent(keys, k).map((m, i) => a.value[i] + (m * dt) / 3);
  const inn = b.inHandle ?? autoTangent(keys, k + 1).map((m, i) => b.value[i] - (m * dt) / 3);
  return [out, inn];
}

/** The glTF interpolation a keyed track is written with. */
export function gltfInterpolationOf(keyed: KeyedTrack): Interpolation {
  const keys = keyed.keys;
  const segments = keys.length === 1 ? [keys[0].interpolation] : keys.slice(0, -1).map((k) => k.interpolation);
  if (segments.every((m) => m === 'constant')) return 'STEP';
  return segments.includes('bezier') ? 'CUBICSPLINE' : 'LINEAR';
}

/** The glTF track of a keyed track (see the encoding at the top of this file). */
export function toGltfTrack(keyed: KeyedTrack): Track {
  const { keys, target, path } = keyed;
  const interpolation = gltfInterpolationOf(keyed);
  const width = keys[0].value.length;
  const zero = new Array<number>(width).fill(0);
  const times: number[] = [];
  const parts: (readonly number[])[] = [];
  const push = (time: number, value: readonly number[], a: readonly number[], b: readonly number[]) => {
    times.push(time);
    if (interpolation === 'CUBICSPLINE') parts.push(a, value, b);
    else parts.push(value);
  };
  let inTangent: readonly number[] = zero;
  keys.forEach((key, k) => {
    const next = keys[k + 1];
    if (!next || interpolation === 'STEP') return push(key.time, key.value, inTangent, zero);
    const dt = next.time - key.time;
    let outTangent: readonly number[] = zero;
    let nextIn: readonly number[] = zero;
    if (key.interpolation === 'linear') {
      outTangent = nextIn = key.value.map((x, i) => (next.value[i] - x) / dt);
    } else if (key.interpolation === 'bezier') {
      const [p1, p2] = segmentHandles(keys, k);
      outTangent = p1.map((x, i) => (3 * (x - key.value[i])) / dt);
      nextIn = p2.map((x, i) => (3 * (next.value[i] - x)) / dt);
    }
    push(key.time, key.value, inTangent, outTangent);
    if (key.interpolation === 'constant') push(holdTime(next.time), key.value, zero, zero);
    inTangent = nextIn;
  });
  const values = new Float32Array(parts.length * width);
  parts.forEach((p, i) => values.set(p, i * width));
  return { target, path, interpolation, times: new Float32Array(times), values };
}

function slerp(a: readonly number[], b: readonly number[], u: number): number[] {
  let cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const sign = cos < 0 ? -1 : 1;
  cos *= sign;
  if (cos > 1 - 1e-9) return a.map((x, i) => x + (sign * b[i] - x) * u);
  const angle = Math.acos(cos);
  const sa = Math.sin((1 - u) * angle) / Math.sin(angle);
  const sb = (sign * Math.sin(u * angle)) / Math.sin(angle);
  return a.map((x, i) => sa * x + sb * b[i]);
}

function normalized(q: number[]): number[] {
  const length = Math.hypot(...q);
  return length === 0 ? q : q.map((x) => x / length);
}

/**
 * The authored curve at `time`, straight from the keys (Bezier in Bernstein form, not through glTF): the
 * definition that toGltfTrack must reproduce. Holds the end values outside the keys.
 */
export function sampleKeyedTrack(keyed: KeyedTrack, time: number): number[] {
  const keys = keyed.keys;
  if (time <= keys[0].time) return [...keys[0].value];
  const last = keys[keys.length - 1];
  if (time >= last.time) return [...last.value];
  let k = 0;
  while (keys[k + 1].time <= time) k++;
  const a = keys[k],
    b = keys[k + 1];
  const u = (time - a.time) / (b.time - a.time);
  const rotation = keyed.path === 'rotation';
  switch (a.interpolation) {
    case 'constant':
      return [...a.value];
    case 'linear': {
      if (rotation && gltfInterpolationOf(keyed) === 'LINEAR') return slerp(a.value, b.value, u);
      const p = a.value.map((x, i) => x + (b.value[i] - x) * u);
      return rotation ? normalized(p) : p;
    }
    case 'bezier': {
      const [p1, p2] = segmentHandles(keys, k);
      const w = 1 - u;
      const p = a.value.map(
        (x, i) => w * w * w * x + 3 * w * w * u * p1[i] + 3 * w * u * u * p2[i] + u * u * u * b.value[i],
      );
      return rotation ? normalized(p) : p;
    }
  }
}
