// The pure math of Blender's modal G / R / S, shared by the keyboard transforms (ModalTransform) and the gizmo:
// the angle the mouse sweeps around the pivot, the scale factor from the distance to it, the axis constraint
// cycle, the typed value, snapping, and applying a world-space move, turn or scale to a bone's local transform.
// No DOM, no store: screen points are CSS pixels (y down), world vectors are plain arrays.
import { mat3, mat4, quat, vec3 } from 'gl-matrix';
import type { Quat, Transform, Vec3 } from '@bonework/skeleton';

export type TransformKind = 'grab' | 'rotate' | 'scale';
export type Axis = 0 | 1 | 2;
export const AXIS_NAMES = ['X', 'Y', 'Z'] as const;

/** An axis constraint: a world axis (global) or the bone's own (local). */
export interface Constraint {
  readonly axis: Axis;
  readonly space: 'global' | 'local';
}

/** Blender's cycle for pressing X, Y or Z: the global axis, again for the local one, a third time for none. */
export function nextConstraint(current: Constraint | null, axis: Axis): Constraint | null {
  if (!current || current.axis !== axis) return { axis, space: 'global' };
  return current.space === 'global' ? { axis, space: 'local' } : null;
}

/** The snap steps of Ctrl: 5° for rotate, 0.1 units for grab, 0.1 for a scale factor. */
export const SNAP = { rotate: (5 * Math.PI) / 180, grab: 0.1, scale: 0.1 } as const;
/** Shift: the mouse counts a tenth as much. */
export const PRECISION = 0.1;

export function snap(value: number, step: number): number {
  return Math.round(value / step) * step;
}

// The angle swept around the pivot is the gizmo rings' rule (one algorithm, in the renderer).
export { sweptAngle } from '@bonework/renderer';

/** Blender's scale factor: the distance from the pivot now over the distance when the scale began. */
export function scaleFactor(pivot: readonly number[], start: readonly number[], now: readonly number[]): number {
  const d0 = Math.hypot(start[0] - pivot[0], start[1] - pivot[1]);
  if (d0 < 1e-6) return 1; // began on the pivot: no distance to compare with
  return Math.hypot(now[0] - pivot[0], now[1] - pivot[1]) / d0;
}

/**
 * The amount (world units) a mouse offset `d` (pixels) moves along an axis whose unit vector projects to
 * `perUnit` pixels on screen: the offset projected onto the axis's line on screen. An axis pointing at the
 * viewer has no line: then moving the mouse up moves along it, `fallback` units per pixel.
 */
export function amountAlongAxis(d: readonly number[], perUnit: readonly number[], fallback: number): number {
  const len2 = perUnit[0] * perUnit[0] + perUnit[1] * perUnit[1];
  // Under a hundredth of its length seen across the view: as good as pointing at the viewer.
  if (len2 * fallback * fallback < 1e-4) return -d[1] * fallback;
  return (d[0] * perUnit[0] + d[1] * perUnit[1]) / len2;
}

// ——— typed values ———

/** A value typed during a transform, as Blender's header shows it: digits, one decimal point, a sign. */
export interface TypedValue {
  readonly text: string;
  readonly negative: boolean;
}

export const NO_TYPED_VALUE: TypedValue = { text: '', negative: false };

/**
 * The typed value after key `key` (as DOM `key`), or null when the key is not part of a number. Minus flips the
 * sign (as Blender's does), Backspace removes the last character (then the sign), "," is a decimal point too.
 */
export function typeKey(value: TypedValue, key: string): TypedValue | null {
  if (/^[0-9]$/.test(key)) return { ...value, text: value.text + key };
  if (key === '.' || key === ',') return value.text.includes('.') ? value : { ...value, text: `${value.text || '0'}.` };
  if (key === '-') return { ...value, negative: !value.negative };
  if (key === 'Backspace') {
    if (value.text) return { ...value, text: value.text.slice(0, -1) };
    return value.negative ? NO_TYPED_VALUE : value;
  }
  return null;
}

/** Whether anything was typed (a lone minus counts: Blender shows "-" and waits for the digits). */
export function isTyping(value: TypedValue): boolean {
  return value.text !== '' || value.negative;
}

/** The number typed, or null while there is none (nothing, or only a sign). */
export function typedNumber(value: TypedValue): number | null {
  if (!value.text || value.text === '.') return null;
  const n = Number(value.text);
  return Number.isFinite(n) ? (value.negative ? -n : n) : null;
}

/** The typed value as shown: "-4.5|" with the caret where the next digit goes. */
export function showTyped(value: TypedValue): string {
  return `${value.negative ? '-' : ''}${value.text}|`;
}

// ——— applying an operation to a bone's local transform ———

/** The linear part of `parentWorld`'s inverse: a world direction into the parent's space. */
function worldToParent(parentWorld: ArrayLike<number>): mat3 {
  const inverse = mat4.invert(mat4.create(), parentWorld as mat4) ?? mat4.create();
  return mat3.fromMat4(mat3.create(), inverse);
}

/** The local transform moved by `offset` in world space (the parent's world matrix given; identity for a root). */
export function applyGrab(start: Transform, parentWorld: ArrayLike<number>, offset: readonly number[]): Transform {
  if (offset[0] === 0 && offset[1] === 0 && offset[2] === 0) return start;
  const local = vec3.transformMat3(vec3.create(), offset, worldToParent(parentWorld));
  const t = start.translation;
  return { ...start, translation: [t[0] + local[0], t[1] + local[1], t[2] + local[2]] };
}

/** The local transform turned by `angle` (radians, right-handed) about `axis`, a world direction. */
export function applyRotate(
  start: Transform,
  parentWorld: ArrayLike<number>,
  axis: readonly number[],
  angle: number,
): Transform {
  if (angle === 0) return start;
  const local = vec3.transformMat3(vec3.create(), axis, worldToParent(parentWorld));
  if (vec3.length(local) < 1e-12) return start;
  vec3.normalize(local, local);
  const turn = quat.setAxisAngle(quat.create(), local, angle);
  const r = quat.multiply(quat.create(), turn, start.rotation);
  quat.normalize(r, r);
  return { ...start, rotation: [r[0], r[1], r[2], r[3]] as Quat };
}

/** The local transform turned by `angle` about the bone's own axis `axis`. */
export function applyLocalRotate(start: Transform, axis: Axis, angle: number): Transform {
  if (angle === 0) return start;
  const e: Vec3 = [0, 0, 0];
  e[axis] = 1;
  const turn = quat.setAxisAngle(quat.create(), e, angle);
  const r = quat.multiply(quat.create(), start.rotation, turn);
  quat.normalize(r, r);
  return { ...start, rotation: [r[0], r[1], r[2], r[3]] as Quat };
}

/** The local scale times `factor`: uniformly, or along the bone's own axis `axis` only. */
export function applyScale(start: Transform, factor: number, axis: Axis | null = null): Transform {
  if (factor === 1) return start;
  return { ...start, scale: start.scale.map((s, k) => (axis === null || axis === k ? s * factor : s)) as Vec3 };
}

/** Whether two transforms are the same to `eps` (an edit that changes nothing records no undo step). */
export function sameTransform(a: Transform, b: Transform, eps = 1e-9): boolean {
  const close = (x: readonly number[], y: readonly number[], sign = 1) =>
    x.every((v, i) => Math.abs(v - sign * y[i]) <= eps);
  const sameTurn = close(a.rotation, b.rotation) || close(a.rotation, b.rotation, -1); // q and -q: one rotation
  return close(a.translation, b.translation) && close(a.scale, b.scale) && sameTurn;
}
