// What a drag on a gizmo handle means in the world: canvas points (CSS pixels) in, a translation, a rotation
// (unit axis, radians) or a scale factor out. The rays come from the inverse view-projection, so orthographic
// views work as perspective ones do.
import { createRay, rayFromCanvas, type Ray } from '../picking/ray';
import { GIZMO_PIXELS, type GizmoLayout, type GizmoView, type Vec3Like } from './layout';

type Point = readonly [number, number];
export type Vec3Out = [number, number, number];

const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

function rayAt(v: GizmoView, p: Point): Ray {
  return rayFromCanvas(v.inverseViewProjection, p[0], p[1], v.width, v.height, createRay());
}

/** The parameter s of the point origin + s·axis nearest to the ray, or null when the axis runs along the ray. */
function nearestOnAxis(origin: Vec3Like, axis: Vec3Like, ray: Ray): number | null {
  const d = ray.direction;
  const w = [origin[0] - ray.origin[0], origin[1] - ray.origin[1], origin[2] - ray.origin[2]];
  const b = dot(axis, d);
  const denominator = 1 - b * b; // axis and d are unit vectors
  if (denominator < 1e-6) return null;
  return (b * dot(d, w) - dot(axis, w)) / denominator;
}

/**
 * The world translation along the unit `axis` through `origin` when the pointer moves from `from` to `to`: the
 * change of the axis point nearest to the pointer's ray (zero when the axis points at the viewer).
 */
export function translationAlong(v: GizmoView, origin: Vec3Like, axis: Vec3Like, from: Point, to: Point): Vec3Out {
  const s0 = nearestOnAxis(origin, axis, rayAt(v, from));
  const s1 = nearestOnAxis(origin, axis, rayAt(v, to));
  const s = s0 === null || s1 === null ? 0 : s1 - s0;
  return [axis[0] * s, axis[1] * s, axis[2] * s];
}

function onPlane(origin: Vec3Like, normal: Vec3Like, ray: Ray): Vec3Out | null {
  const d = ray.direction;
  const facing = dot(normal, d);
  if (Math.abs(facing) < 1e-4) return null;
  const t = (dot(normal, origin) - dot(normal, ray.origin)) / facing;
  return [ray.origin[0] + t * d[0], ray.origin[1] + t * d[1], ray.origin[2] + t * d[2]];
}

/**
 * The world translation in the plane through `origin` with unit `normal` when the pointer moves from `from` to
 * `to`: the difference of the pointer rays' hits on it (zero when the plane is seen edge-on).
 */
export function translationInPlane(v: GizmoView, origin: Vec3Like, normal: Vec3Like, from: Point, to: Point): Vec3Out {
  const a = onPlane(origin, normal, rayAt(v, from));
  const b = onPlane(origin, normal, rayAt(v, to));
  return a && b ? [b[0] - a[0], b[1] - a[1], b[2] - a[2]] : [0, 0, 0];
}

/**
 * The angle from `from` to `to` about `centre` on the canvas, counter-clockwise as seen, in (-π, π]; 0 when
 * either is on the centre (no direction). Summed over pointer moves it is the angle swept, whole turns included:
 * the gizmo's rings and the keyboard's R both turn by it.
 */
export function sweptAngle(centre: Point, from: Point, to: Point): number {
  if ((from[0] === centre[0] && from[1] === centre[1]) || (to[0] === centre[0] && to[1] === centre[1])) return 0;
  // Canvas y points down: negate it so counter-clockwise on screen is positive.
  const a0 = Math.atan2(centre[1] - from[1], from[0] - centre[0]);
  const a1 = Math.atan2(centre[1] - to[1], to[0] - centre[0]);
  let a = a1 - a0;
  if (a > Math.PI) a -= 2 * Math.PI;
  if (a <= -Math.PI) a += 2 * Math.PI;
  return a;
}

/**
 * The rotation about the unit world `axis` for a sweep from `from` to `to` about the gizmo's centre: the angle
 * swept on screen, counter-clockwise being positive about an axis that points at the viewer (right-hand rule).
 */
export function ringAngle(g: GizmoLayout, axis: Vec3Like, from: Point, to: Point): number {
  const sweep = sweptAngle(g.centre, from, to);
  return dot(axis, g.toViewer) < 0 ? -sweep : sweep;
}

/**
 * The trackball's rotation for a pointer offset (dx, dy) in CSS pixels: about the view-plane axis across the
 * drag, so the near side of the selection follows the pointer; one radian per arm length of drag.
 */
export function trackballRotation(g: GizmoLayout, dx: number, dy: number): { axis: Vec3Out; angle: number } {
  const { right: r, up: u } = g;
  const axis: Vec3Out = [u[0] * dx + r[0] * dy, u[1] * dx + r[1] * dy, u[2] * dx + r[2] * dy];
  const length = Math.hypot(...axis);
  if (length < 1e-9) return { axis: [0, 0, 1], angle: 0 };
  return { axis: [axis[0] / length, axis[1] / length, axis[2] / length], angle: Math.hypot(dx, dy) / GIZMO_PIXELS.arm };
}

/**
 * The scale factor for a pointer moving from `from` to `to`: the ratio of the distances from the gizmo's centre,
 * measured along `direction` (a unit canvas direction: an axis handle) or straight (the centre: uniform). A
 * start within a pixel of the centre counts as one pixel away, so the factor stays finite.
 */
export function scaleFactor(centre: Point, from: Point, to: Point, direction: Point | null): number {
  const measure = (p: Point) =>
    direction
      ? (p[0] - centre[0]) * direction[0] + (p[1] - centre[1]) * direction[1]
      : Math.hypot(p[0] - centre[0], p[1] - centre[1]);
  const start = measure(from);
  const base = Math.abs(start) < 1 ? (start < 0 ? -1 : 1) : start;
  return measure(to) / base;
}
