// The graph editor's view: which times and values fill the panel. Pure; the component keeps one, or null
// for "frame all" (recomputed as the curves change, so Home keeps everything in sight).
export interface GraphView {
  readonly t0: number;
  readonly t1: number;
  readonly v0: number;
  readonly v1: number;
}

export interface GraphPoint {
  readonly time: number;
  readonly value: number;
}

/** The smallest spans a view may have: below them float rounding shows and the panel is a blur. */
const MIN_T = 1e-3;
const MIN_V = 1e-4;

/** A view around points, widened by `pad` of its size on each side (and to at least `minValue` tall). */
export function fitView(points: readonly GraphPoint[], pad = 0.08, minValue = 2): GraphView | null {
  if (points.length === 0) return null;
  let t0 = Infinity,
    t1 = -Infinity,
    v0 = Infinity,
    v1 = -Infinity;
  for (const p of points) {
    t0 = Math.min(t0, p.time);
    t1 = Math.max(t1, p.time);
    v0 = Math.min(v0, p.value);
    v1 = Math.max(v1, p.value);
  }
  if (t1 - t0 < 0.2) [t0, t1] = [(t0 + t1) / 2 - 0.1, (t0 + t1) / 2 + 0.1];
  if (v1 - v0 < minValue) [v0, v1] = [(v0 + v1) / 2 - minValue / 2, (v0 + v1) / 2 + minValue / 2];
  const dt = (t1 - t0) * pad,
    dv = (v1 - v0) * pad;
  return { t0: t0 - dt, t1: t1 + dt, v0: v0 - dv, v1: v1 + dv };
}

/** Zooms by `factor` (> 1 zooms in) around a point that stays where it is on screen. */
export function zoomView(view: GraphView, factor: number, at: GraphPoint, axes: 'both' | 'time' | 'value'): GraphView {
  const ft = axes === 'value' ? 1 : factor;
  const fv = axes === 'time' ? 1 : factor;
  const span = (a: number, b: number, f: number, min: number) => Math.max((b - a) / f, min) / (b - a);
  const st = span(view.t0, view.t1, ft, MIN_T);
  const sv = span(view.v0, view.v1, fv, MIN_V);
  return {
    t0: at.time + (view.t0 - at.time) * st,
    t1: at.time + (view.t1 - at.time) * st,
    v0: at.value + (view.v0 - at.value) * sv,
    v1: at.value + (view.v1 - at.value) * sv,
  };
}

export function panView(view: GraphView, dt: number, dv: number): GraphView {
  return { t0: view.t0 + dt, t1: view.t1 + dt, v0: view.v0 + dv, v1: view.v1 + dv };
}

/** Screen mapping of a view in a width × height panel, `pad` pixels kept free above and below. */
export function screenOf(view: GraphView, width: number, height: number, pad: number) {
  const sx = width / (view.t1 - view.t0);
  const sy = (height - 2 * pad) / (view.v1 - view.v0);
  return {
    x: (t: number) => (t - view.t0) * sx,
    y: (v: number) => pad + (view.v1 - v) * sy,
    time: (x: number) => view.t0 + x / sx,
    value: (y: number) => view.v1 - (y - pad) / sy,
    /** Seconds and value units per pixel. */
    perX: 1 / sx,
    perY: 1 / sy,
  };
}
