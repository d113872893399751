// The graph editor's normalized view (Blender's Normalize toggle): each curve drawn scaled to −1..1 over the
// values it shows, so channels of very different ranges (a location in metres beside a rotation in degrees)
// can be compared by shape. Only the drawing is scaled: edits made in the view are mapped back to the curve's
// own units before they are written. A flat curve is drawn at 0, unscaled (Blender does the same).
import type { Curve, CurvePoint } from './graphCurves';

/** shown = (value − offset) / scale; scale > 0. */
export interface Normalizer {
  readonly offset: number;
  readonly scale: number;
}

export const IDENTITY: Normalizer = { offset: 0, scale: 1 };

/** Below this range a curve counts as flat: dividing by it would blow rounding noise up to the full height. */
const FLAT = 1e-9;

/** The normalizer that maps the lowest of `points` to −1 and the highest to +1. */
export function normalizerOf(points: readonly CurvePoint[]): Normalizer {
  let lo = Infinity;
  let hi = -Infinity;
  for (const p of points) {
    if (!Number.isFinite(p.value)) continue;
    lo = Math.min(lo, p.value);
    hi = Math.max(hi, p.value);
  }
  if (!(hi >= lo)) return IDENTITY;
  if (hi - lo < FLAT) return { offset: lo, scale: 1 };
  return { offset: (lo + hi) / 2, scale: (hi - lo) / 2 };
}

export const toShown = (n: Normalizer, value: number) => (value - n.offset) / n.scale;
export const fromShown = (n: Normalizer, shown: number) => shown * n.scale + n.offset;

/** A curve as the normalized view draws it (same channel, keys and times; values scaled). */
export function normalizeCurve(curve: Curve, n: Normalizer): Curve {
  if (n === IDENTITY) return curve;
  const map = (p: CurvePoint) => ({ time: p.time, value: toShown(n, p.value) });
  return { ...curve, samples: curve.samples.map(map), keys: curve.keys.map(map) };
}
