// The pure math of Blender's G / R / S: swept angle, scale factor, constraint cycle, typed values, snapping, and
// applying a world-space move or turn to a local transform (held against closed forms).
import { describe, expect, it } from 'vitest';
import { mat4, quat, vec3 } from 'gl-matrix';
import type { Transform } from '@bonework/skeleton';
import {
  NO_TYPED_VALUE,
  amountAlongAxis,
  applyGrab,
  applyLocalRotate,
  applyRotate,
  applyScale,
  nextConstraint,
  sameTransform,
  scaleFactor,
  showTyped,
  snap,
  sweptAngle,
  typeKey,
  typedNumber,
  type TypedValue,
} from '../../src/tools/transformMath';

const start: Transform = { translation: [1, 2, 3], rotation: [0, 0, 0, 1], scale: [1, 2, 3] };
const type = (keys: string[]): TypedValue => keys.reduce((v, k) => typeKey(v, k) ?? v, NO_TYPED_VALUE);

describe('transform math', () => {
  it('the angle swept around the pivot is counter-clockwise-positive on a y-down screen, and sums past a turn', () => {
    const pivot: [number, number] = [100, 100];
    // Right of the pivot to above it: a quarter turn counter-clockwise as seen.
    expect(sweptAngle(pivot, [200, 100], [100, 0])).toBeCloseTo(Math.PI / 2, 12);
    expect(sweptAngle(pivot, [200, 100], [100, 200])).toBeCloseTo(-Math.PI / 2, 12);
    // A purely vertical move still sweeps: from (150, 100) to (150, 50) is atan(50/50) = 45°.
    expect(sweptAngle(pivot, [150, 100], [150, 50])).toBeCloseTo(Math.PI / 4, 12);
    let total = 0;
    for (let k = 0; k < 12; k++) {
      const a = (k * Math.PI) / 4,
        b = ((k + 1) * Math.PI) / 4;
      total += sweptAngle(
        pivot,
        [100 + 50 * Math.cos(a), 100 - 50 * Math.sin(a)],
        [100 + 50 * Math.cos(b), 100 - 50 * Math.sin(b)],
      );
    }
    expect(total).toBeCloseTo(3 * Math.PI, 10); // one and a half turns
    expect(sweptAngle(pivot, pivot, [0, 0])).toBe(0);
  });

  it('scale is the distance to the pivot over the start distance', () => {
    expect(scaleFactor([0, 0], [30, 40], [60, 80])).toBeCloseTo(2, 12);
    expect(scaleFactor([0, 0], [30, 40], [0, 25])).toBeCloseTo(0.5, 12);
    expect(scaleFactor([5, 5], [5, 5], [50, 50])).toBe(1);
  });

  it('X, X, X: global, local, none; another axis starts global', () => {
    const g = nextConstraint(null, 0);
    expect(g).toEqual({ axis: 0, space: 'global' });
    const l = nextConstraint(g, 0);
    expect(l).toEqual({ axis: 0, space: 'local' });
    expect(nextConstraint(l, 0)).toBeNull();
    expect(nextConstraint(l, 2)).toEqual({ axis: 2, space: 'global' });
  });

  it('typed values: digits, one decimal point, minus flips the sign, backspace', () => {
    expect(typedNumber(type(['4', '5']))).toBe(45);
    expect(typedNumber(type(['-', '4', '5']))).toBe(-45);
    expect(typedNumber(type(['4', '-', '5', '-', '-']))).toBe(-45);
    expect(typedNumber(type(['0', '.', '5', '.', '2']))).toBeCloseTo(0.52, 12);
    expect(typedNumber(type(['.', '5']))).toBeCloseTo(0.5, 12);
    expect(typedNumber(type(['1', ',', '5']))).toBeCloseTo(1.5, 12);
    expect(typedNumber(type(['4', '5', 'Backspace']))).toBe(4);
    expect(typedNumber(type(['-', '4', 'Backspace']))).toBeNull();
    expect(type(['-', '4', 'Backspace', 'Backspace'])).toEqual(NO_TYPED_VALUE);
    expect(typedNumber(type(['-']))).toBeNull();
    expect(showTyped(type(['-', '2', '.']))).toBe('-2.|');
    expect(typeKey(NO_TYPED_VALUE, 'q')).toBeNull();
  });

  it('snaps to steps', () => {
    expect(snap((47 * Math.PI) / 180, (5 * Math.PI) / 180)).toBeCloseTo((45 * Math.PI) / 180, 12);
    expect(snap(0.26, 0.1)).toBeCloseTo(0.3, 12);
    expect(snap(-0.04, 0.1) + 0).toBe(0);
  });

  it('a move along an axis follows the mouse projected onto the axis line on screen', () => {
    // The axis shows as 100 px per unit to the right: 50 px right and 80 px down is half a unit.
    expect(amountAlongAxis([50, 80], [100, 0], 0.01)).toBeCloseTo(0.5, 12);
    // Diagonal axis (60, -80) px per unit: a move along it of 100 px is 1 unit... per its length of 100 px.
    expect(amountAlongAxis([60, -80], [60, -80], 0.01)).toBeCloseTo(1, 12);
    // Pointing at the viewer: moving the mouse up 20 px moves 0.2 units at 0.01 units per pixel.
    expect(amountAlongAxis([5, -20], [0.001, 0], 0.01)).toBeCloseTo(0.2, 12);
  });

  it('a world move or turn lands in the parent space (parent turned 90° about Z, scaled 2×)', () => {
    const parent = mat4.fromRotationTranslationScale(
      mat4.create(),
      quat.setAxisAngle(quat.create(), [0, 0, 1], Math.PI / 2),
      [5, 0, 0],
      [2, 2, 2],
    );
    const moved = applyGrab(start, parent, [1, 0, 0]);
    const world = vec3.transformMat4(vec3.create(), moved.translation, parent);
    const before = vec3.transformMat4(vec3.create(), start.translation, parent);
    [1, 0, 0].forEach((v, k) => expect(world[k] - before[k]).toBeCloseTo(v, 6));
    // World X under the parent is local -Y: 30° about world X is 30° about local -Y.
    const turned = applyRotate(start, parent, [1, 0, 0], Math.PI / 6);
    const expected = quat.setAxisAngle(quat.create(), [0, -1, 0], Math.PI / 6);
    turned.rotation.forEach((v, i) => expect(v).toBeCloseTo(expected[i], 6));
    // The bone's own Z after its own rotation: rest turned 90° about X, then 45° about its own Z.
    const own: Transform = {
      ...start,
      rotation: Array.from(quat.setAxisAngle(quat.create(), [1, 0, 0], Math.PI / 2)) as never,
    };
    const local = applyLocalRotate(own, 2, Math.PI / 4);
    const want = quat.multiply(quat.create(), own.rotation, quat.setAxisAngle(quat.create(), [0, 0, 1], Math.PI / 4));
    local.rotation.forEach((v, i) => expect(v).toBeCloseTo(want[i], 12));
    expect(applyScale(start, 2).scale).toEqual([2, 4, 6]);
    expect(applyScale(start, 2, 1).scale).toEqual([1, 4, 3]);
  });

  it('an operation that does nothing returns the same transform', () => {
    expect(applyGrab(start, mat4.create(), [0, 0, 0])).toBe(start);
    expect(applyRotate(start, mat4.create(), [0, 0, 1], 0)).toBe(start);
    expect(applyScale(start, 1)).toBe(start);
    expect(sameTransform(start, { ...start, rotation: [0, 0, 0, -1] })).toBe(true);
    expect(sameTransform(start, applyRotate(start, mat4.create(), [0, 0, 1], 1e-3))).toBe(false);
  });
});
