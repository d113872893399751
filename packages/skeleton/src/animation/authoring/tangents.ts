// Bezier handles of keys by type, as Blender's graph editor names them, over glTF's CUBICSPLINE tangents.
//
// A handle is a control point in value units at one third of the neighbouring interval in time (see
// keyedTrack.ts): a glTF tangent has a slope and no length, so a handle moves only in value, and its slope
// per second is what is stored: out-slope m = 3(P1 − v)/Δt_next, in-slope m = 3(v − P2)/Δt_prev.
//
// The document keeps plain glTF tracks, so a handle type is not stored: `handlesOfType` writes the handles a
// type gives now (Blender's V menu), and `handleTypeOf` reads back which type explains the handles a key has.
// Types that follow their neighbours (auto, auto-clamped, vector) are recomputed when set, not on every edit.
import type { Key } from './keyedTrack';

export type HandleType = 'auto-clamped' | 'auto' | 'vector' | 'aligned' | 'free';
export const HANDLE_TYPES: readonly HandleType[] = ['auto-clamped', 'auto', 'vector', 'aligned', 'free'];

export type Easing = 'ease-in' | 'ease-out' | 'ease-in-out';

export interface Slopes {
  /** Per second, per component; null where the key has no segment on that side. */
  readonly in: readonly number[] | null;
  readonly out: readonly number[] | null;
}

const zeros = (v: readonly number[]) => v.map(() => 0);

/**
 * Catmull-Rom: the slope between the neighbours, flat at the ends (Blender's "auto"; it may overshoot a
 * neighbour's value when the key is close to it).
 */
export function autoSlope(keys: readonly Key[], k: number): number[] {
  const v = keys[k].value;
  if (k === 0 || k === keys.length - 1) return zeros(v);
  const prev = keys[k - 1],
    next = keys[k + 1];
  return v.map((_, i) => (next.value[i] - prev.value[i]) / (next.time - prev.time));
}

/**
 * Auto-clamped: Catmull-Rom, flat wherever the key is a local extremum (per component), and shortened so
 * that neither handle passes the neighbour's value. Every control point of a segment then lies between its
 * two key values, so the curve (inside their convex hull) never overshoots them.
 */
export function autoClampedSlope(keys: readonly Key[], k: number): number[] {
  const slope = autoSlope(keys, k);
  if (k === 0 || k === keys.length - 1) return slope;
  const { value: x, time } = keys[k];
  const prev = keys[k - 1],
    next = keys[k + 1];
  return slope.map((m, i) => {
    const a = prev.value[i],
      b = next.value[i];
    if ((x[i] >= a && x[i] >= b) || (x[i] <= a && x[i] <= b)) return 0;
    const limit = Math.min(
      (3 * Math.abs(b - x[i])) / (next.time - time),
      (3 * Math.abs(x[i] - a)) / (time - prev.time),
    );
    return Math.sign(m) * Math.min(Math.abs(m), limit);
  });
}

/** Vector: each handle points at the neighbouring key, so a segment with vector handles at both ends is its straight line. */
export function vectorSlopes(keys: readonly Key[], k: number): Slopes {
  const { value: v, time } = keys[k];
  const prev = keys[k - 1],
    next = keys[k + 1];
  return {
    in: prev ? v.map((x, i) => (x - prev.value[i]) / (time - prev.time)) : null,
    out: next ? v.map((x, i) => (next.value[i] - x) / (next.time - time)) : null,
  };
}

/** The handle control points of slopes at key k (null where there is no neighbour on that side). */
export function handlesFromSlopes(
  keys: readonly Key[],
  k: number,
  slopes: Slopes,
): Pick<Key, 'inHandle' | 'outHandle'> {
  const { value: v, time } = keys[k];
  const prev = keys[k - 1],
    next = keys[k + 1];
  return {
    inHandle: prev && slopes.in ? v.map((x, i) => x - (slopes.in![i] * (time - prev.time)) / 3) : null,
    outHandle: next && slopes.out ? v.map((x, i) => x + (slopes.out![i] * (next.time - time)) / 3) : null,
  };
}

/**
 * The slopes the curve has at key k as it plays: a linear segment's line, a constant one's flat, a bezier
 * one's handle (automatic handles are auto-clamped).
 */
export function slopesOf(keys: readonly Key[], k: number): Slopes {
  const { value: v, time, inHandle, outHandle, interpolation } = keys[k];
  const prev = keys[k - 1],
    next = keys[k + 1];
  const auto = inHandle && outHandle ? null : autoClampedSlope(keys, k);
  const vector = vectorSlopes(keys, k);
  const side = (mode: Key['interpolation'], line: readonly number[] | null, handle: () => readonly number[] | null) =>
    mode === 'linear' ? line : mode === 'constant' ? zeros(v) : handle();
  return {
    in: prev
      ? side(prev.interpolation, vector.in, () =>
          inHandle ? v.map((x, i) => (3 * (x - inHandle[i])) / (time - prev.time)) : auto,
        )
      : null,
    out: next
      ? side(interpolation, vector.out, () =>
          outHandle ? v.map((x, i) => (3 * (outHandle[i] - x)) / (next.time - time)) : auto,
        )
      : null,
  };
}

/** The slopes a handle type gives key k; aligned turns both handles to the mean of their slopes, free keeps them. */
export function slopesOfType(keys: readonly Key[], k: number, type: HandleType): Slopes {
  switch (type) {
    case 'auto': {
      const m = autoSlope(keys, k);
      return { in: m, out: m };
    }
    case 'auto-clamped': {
      const m = autoClampedSlope(keys, k);
      return { in: m, out: m };
    }
    case 'vector':
      return vectorSlopes(keys, k);
    case 'aligned': {
      const s = slopesOf(keys, k);
      const m = s.in && s.out ? s.in.map((x, i) => (x + s.out![i]) / 2) : (s.in ?? s.out);
      return { in: m, out: m };
    }
    case 'free':
      return slopesOf(keys, k);
  }
}

/** Key k with explicit handles of `type`. */
export function withHandleType(keys: readonly Key[], k: number, type: HandleType): Key {
  return { ...keys[k], ...handlesFromSlopes(keys, k, slopesOfType(keys, k, type)) };
}

const close = (a: readonly number[] | null, b: readonly number[] | null) =>
  !a || !b || a.every((x, i) => Math.abs(x - b[i]) <= 1e-4 * Math.max(1, Math.abs(b[i])));

/** Which type explains the key's handles now (the first that matches, in HANDLE_TYPES' order). */
export function handleTypeOf(keys: readonly Key[], k: number): HandleType {
  const { inHandle, outHandle } = keys[k];
  if (!inHandle && !outHandle) return 'auto-clamped';
  const s = slopesOf(keys, k);
  for (const type of ['auto-clamped', 'auto', 'vector'] as const) {
    const t = slopesOfType(keys, k, type);
    if (close(s.in, t.in) && close(s.out, t.out)) return type;
  }
  return close(s.in, s.out) ? 'aligned' : 'free';
}

/**
 * The slopes after a handle drag: the dragged side takes `slope`; an aligned handle (any type but free)
 * turns the other side with it, as Blender does when an auto handle is dragged.
 */
export function draggedSlopes(
  keys: readonly Key[],
  k: number,
  side: 'in' | 'out',
  slope: readonly number[],
  free: boolean,
): Slopes {
  const s = slopesOf(keys, k);
  if (side === 'in') return { in: slope, out: free ? s.out : slope };
  return { in: free ? s.in : slope, out: slope };
}

/**
 * The easing of segment k → k + 1 as slopes (per second) at its two ends, closed forms of the Hermite
 * with Δ = v1 − v0 and u the segment's share of time: ease-in p = v0 + Δ·u² (0 then 2Δ/Δt), ease-out
 * p = v0 + Δ·(2u − u²) (2Δ/Δt then 0), ease-in-out p = v0 + Δ·(3u² − 2u³) (flat at both ends).
 */
export function easingSlopes(keys: readonly Key[], k: number, easing: Easing): [number[], number[]] {
  const a = keys[k],
    b = keys[k + 1];
  const steep = a.value.map((x, i) => (2 * (b.value[i] - x)) / (b.time - a.time));
  const flat = zeros(a.value);
  if (easing === 'ease-in') return [flat, steep];
  if (easing === 'ease-out') return [steep, flat];
  return [flat, flat];
}

/**
 * Eases the segments leaving the keys in `picked` (the last key has none): each becomes bezier, with the
 * easing's out-handle on its key and in-handle on the next; the other sides of those keys keep their slopes.
 */
export function easeKeys(keys: readonly Key[], picked: ReadonlySet<number>, easing: Easing): Key[] {
  const slopes = keys.map((_, k) => slopesOf(keys, k));
  const next = keys.map((key) => ({ ...key }));
  const eased = new Set<number>();
  for (const k of picked) {
    if (k + 1 >= keys.length) continue;
    const [out, inn] = easingSlopes(keys, k, easing);
    slopes[k] = { ...slopes[k], out };
    slopes[k + 1] = { ...slopes[k + 1], in: inn };
    next[k] = { ...next[k], interpolation: 'bezier' };
    eased.add(k).add(k + 1);
  }
  for (const k of eased) Object.assign(next[k], handlesFromSlopes(keys, k, slopes[k]));
  return next;
}
