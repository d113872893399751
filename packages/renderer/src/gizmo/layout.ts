// The transform gizmo's layout at a constant size on screen, and which handle a canvas point is over. Pure math
// on the camera's matrices (view, view-projection and its inverse), so it holds for perspective and orthographic
// projections alike; the renderer draws from the same layout the editor hit-tests.
import { rayFromCanvas, createRay, projectToCanvas, distanceToSegment2d } from '../picking/ray';

export type Vec3Like = readonly [number, number, number];
export type GizmoMode = 'move' | 'rotate' | 'scale';
/**
 * An axis (arrow, ring or scale handle), a plane (named by its two axes), the centre ('view': move in the view
 * plane, uniform scale, or the view ring of the rotate gizmo) or the trackball (inside the rotate rings).
 */
export type GizmoHandle = 'x' | 'y' | 'z' | 'yz' | 'zx' | 'xy' | 'view' | 'trackball';

export const AXIS_HANDLES = ['x', 'y', 'z'] as const;
export const PLANE_HANDLES = ['yz', 'zx', 'xy'] as const;

/** What to show: the mode, the pivot and the three unit axes of the orientation (world space). */
export interface GizmoSpec {
  readonly mode: GizmoMode;
  readonly origin: Vec3Like;
  readonly axes: readonly [Vec3Like, Vec3Like, Vec3Like];
  /** The handle under the pointer or being dragged: drawn highlighted. */
  readonly hover?: GizmoHandle | null;
}

/** The camera as the gizmo sees it; width and height in CSS pixels. */
export interface GizmoView {
  readonly view: ArrayLike<number>;
  readonly viewProjection: ArrayLike<number>;
  readonly inverseViewProjection: ArrayLike<number>;
  readonly width: number;
  readonly height: number;
}

/** Screen sizes, CSS pixels. */
export const GIZMO_PIXELS = {
  /** Arrow length, axis ring radius, scale handle distance. */
  arm: 80,
  /** The rotate gizmo's view ring. */
  viewRing: 96,
  /** The move/scale centre handle's radius. */
  centre: 10,
  /** How near a handle a point counts as over it. */
  hit: 8,
  /** Where the move planes' squares sit along their two axes (fractions of the arm). */
  planeFrom: 0.3,
  planeTo: 0.5,
  /** Where arrows and scale handles start (a fraction of the arm): the centre is the view handle's. */
  shaftFrom: 0.18,
};

const RING_SEGMENTS = 64;

export interface GizmoLayout extends GizmoSpec {
  /** World units per CSS pixel at the origin (the arm is `arm * worldPerPixel` long). */
  readonly worldPerPixel: number;
  /** The arm in world units. */
  readonly size: number;
  /** The origin on the canvas. */
  readonly centre: readonly [number, number];
  /** Unit vector from the origin towards the viewer (the eye for perspective, the view's back axis for ortho). */
  readonly toViewer: Vec3Like;
  /** The camera's right and up axes (world). */
  readonly right: Vec3Like;
  readonly up: Vec3Like;
}

const scratch = new Float64Array(2);

/** A world point on the canvas, or null behind the camera. */
export function toCanvas(v: GizmoView, p: Vec3Like): [number, number] | null {
  return projectToCanvas(v.viewProjection, p[0], p[1], p[2], v.width, v.height, scratch)
    ? [scratch[0], scratch[1]]
    : null;
}

/** The gizmo laid out for this camera, or null when its origin is behind the camera. */
export function layoutGizmo(spec: GizmoSpec, v: GizmoView): GizmoLayout | null {
  const o = spec.origin;
  const m = v.view;
  const right: Vec3Like = [m[0], m[4], m[8]];
  const up: Vec3Like = [m[1], m[5], m[9]];
  const centre = toCanvas(v, o);
  // A step along the camera's right axis stays at the origin's depth: its projection is linear in both projections.
  const side = toCanvas(v, [o[0] + right[0], o[1] + right[1], o[2] + right[2]]);
  if (!centre || !side) return null;
  const pixelsPerUnit = Math.hypot(side[0] - centre[0], side[1] - centre[1]);
  if (!(pixelsPerUnit > 0) || !Number.isFinite(pixelsPerUnit)) return null;
  const ray = rayFromCanvas(v.inverseViewProjection, centre[0], centre[1], v.width, v.height, createRay());
  const d = ray.direction;
  const worldPerPixel = 1 / pixelsPerUnit;
  return {
    ...spec,
    worldPerPixel,
    size: GIZMO_PIXELS.arm * worldPerPixel,
    centre,
    toViewer: [-d[0], -d[1], -d[2]],
    right,
    up,
  };
}

export function axisIndex(h: 'x' | 'y' | 'z'): 0 | 1 | 2 {
  return h === 'x' ? 0 : h === 'y' ? 1 : 2;
}

/** The two axes spanning a plane handle (and the index of its normal). */
export function planeAxes(h: 'yz' | 'zx' | 'xy'): [number, number, number] {
  return h === 'yz' ? [1, 2, 0] : h === 'zx' ? [2, 0, 1] : [0, 1, 2];
}

/** origin + Σ s_k · axis_k · size */
export function along(g: GizmoLayout, k: number, s: number, k2 = -1, s2 = 0): Vec3Like {
  const a = g.axes[k];
  const b = k2 >= 0 ? g.axes[k2] : ([0, 0, 0] as const);
  const o = g.origin;
  return [
    o[0] + (a[0] * s + b[0] * s2) * g.size,
    o[1] + (a[1] * s + b[1] * s2) * g.size,
    o[2] + (a[2] * s + b[2] * s2) * g.size,
  ];
}

/**
 * The points of axis `k`'s ring (radius: the arm), `RING_SEGMENTS + 1` of them (closed), each with whether it
 * faces the viewer (the back half is hidden behind the gizmo, as in Blender).
 */
export function ringPoints(g: GizmoLayout, k: number): { point: Vec3Like; front: boolean }[] {
  const u = (k + 1) % 3,
    w = (k + 2) % 3;
  const t = g.toViewer;
  const out: { point: Vec3Like; front: boolean }[] = [];
  for (let i = 0; i <= RING_SEGMENTS; i++) {
    const a = (2 * Math.PI * i) / RING_SEGMENTS;
    const c = Math.cos(a),
      s = Math.sin(a);
    const p = along(g, u, c, w, s);
    const dir = [0, 1, 2].map((j) => g.axes[u][j] * c + g.axes[w][j] * s);
    out.push({ point: p, front: dir[0] * t[0] + dir[1] * t[1] + dir[2] * t[2] >= -0.05 });
  }
  return out;
}

/** The segment of an arrow or scale handle on the canvas, or null when it points (nearly) at the viewer. */
export function axisOnCanvas(g: GizmoLayout, v: GizmoView, k: number): [[number, number], [number, number]] | null {
  const from = toCanvas(v, along(g, k, GIZMO_PIXELS.shaftFrom));
  const to = toCanvas(v, along(g, k, 1));
  if (!from || !to) return null;
  if (Math.hypot(to[0] - g.centre[0], to[1] - g.centre[1]) < 0.2 * GIZMO_PIXELS.arm) return null;
  return [from, to];
}

function insideQuad(x: number, y: number, quad: [number, number][]): boolean {
  let inside = false;
  for (let i = 0, j = quad.length - 1; i < quad.length; j = i++) {
    const [xi, yi] = quad[i],
      [xj, yj] = quad[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** The plane handle's square on the canvas, or null when it is (nearly) edge-on. */
export function planeOnCanvas(g: GizmoLayout, v: GizmoView, h: 'yz' | 'zx' | 'xy'): [number, number][] | null {
  const [a, b] = planeAxes(h);
  const { planeFrom: p0, planeTo: p1 } = GIZMO_PIXELS;
  const quad = [
    [p0, p0],
    [p1, p0],
    [p1, p1],
    [p0, p1],
  ].map(([s, t]) => toCanvas(v, along(g, a, s, b, t)));
  if (quad.some((q) => !q)) return null;
  const q = quad as [number, number][];
  const area = Math.abs((q[2][0] - q[0][0]) * (q[3][1] - q[1][1]) - (q[3][0] - q[1][0]) * (q[2][1] - q[0][1]));
  const side = (p1 - p0) * GIZMO_PIXELS.arm;
  return area / 2 < 0.15 * side * side ? null : q;
}

/** The handle under canvas point (x, y), or null. */
export function hitGizmo(g: GizmoLayout, v: GizmoView, x: number, y: number): GizmoHandle | null {
  const { hit, centre, arm, viewRing } = GIZMO_PIXELS;
  const r = Math.hypot(x - g.centre[0], y - g.centre[1]);
  if (g.mode === 'rotate') {
    if (Math.abs(r - viewRing) <= hit) return 'view';
    let best: GizmoHandle | null = null;
    let bestDistance = hit;
    for (const h of AXIS_HANDLES) {
      const points = ringPoints(g, axisIndex(h));
      let prev: [number, number] | null = null;
      for (let i = 0; i < points.length; i++) {
        const p = points[i].front ? toCanvas(v, points[i].point) : null;
        if (p && prev) {
          const d = distanceToSegment2d(x, y, prev[0], prev[1], p[0], p[1]);
          if (d < bestDistance) {
            bestDistance = d;
            best = h;
          }
        }
        prev = p;
      }
    }
    return best ?? (r < arm ? 'trackball' : null);
  }
  if (r <= centre) return 'view';
  let best: GizmoHandle | null = null;
  let bestDistance = hit;
  for (const h of AXIS_HANDLES) {
    const s = axisOnCanvas(g, v, axisIndex(h));
    if (!s) continue;
    const d = distanceToSegment2d(x, y, s[0][0], s[0][1], s[1][0], s[1][1]);
    if (d < bestDistance) {
      bestDistance = d;
      best = h;
    }
  }
  if (best || g.mode !== 'move') return best;
  for (const h of PLANE_HANDLES) {
    const quad = planeOnCanvas(g, v, h);
    if (quad && insideQuad(x, y, quad)) return h;
  }
  return null;
}
