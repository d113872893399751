import { describe, expect, it } from 'vitest';
import { mat4, quat, vec3 } from 'gl-matrix';
import type { Transform } from '@bonework/skeleton';
import { dragTransform } from '../src/viewport/poseDrag';

const start: Transform = { translation: [1, 2, 3], rotation: [0, 0, 0, 1], scale: [1, 1, 1] };
// A camera on +Z looking at the origin: right = +X, up = +Y, back = +Z.
const view = mat4.lookAt(mat4.create(), [0, 0, 10], [0, 0, 0], [0, 1, 0]);
const basis = { view, worldPerPixel: 0.01 };

describe('modal pose drag', () => {
  it('grab moves in the view plane: right is +X, down on screen is -Y', () => {
    const t = dragTransform('grab', start, mat4.create(), basis, 100, 50);
    expect(t.translation[0]).toBeCloseTo(2, 6);
    expect(t.translation[1]).toBeCloseTo(1.5, 6);
    expect(t.translation[2]).toBeCloseTo(3, 6);
  });

  it('grab is expressed in the parent space (a parent turned 90° about Z and scaled 2×)', () => {
    const parent = mat4.fromRotationTranslationScale(
      mat4.create(),
      quat.setAxisAngle(quat.create(), [0, 0, 1], Math.PI / 2),
      [5, 0, 0],
      [2, 2, 2],
    );
    const t = dragTransform('grab', start, parent, basis, 100, 0);
    // World +1 X is local -0.5 Y under the parent.
    expect(t.translation[0]).toBeCloseTo(1, 6);
    expect(t.translation[1]).toBeCloseTo(1.5, 6);
    const world = vec3.transformMat4(vec3.create(), t.translation, parent);
    const before = vec3.transformMat4(vec3.create(), start.translation, parent);
    expect(world[0] - before[0]).toBeCloseTo(1, 6);
  });

  it('rotate turns about the view axis and keeps a unit quaternion; scale is uniform', () => {
    const r = dragTransform('rotate', start, mat4.create(), basis, -50, 0);
    const axis = vec3.create();
    const angle = quat.getAxisAngle(axis, r.rotation);
    expect(angle).toBeCloseTo(0.5, 6);
    expect(Math.abs(axis[2])).toBeCloseTo(1, 6);
    expect(Math.hypot(...r.rotation)).toBeCloseTo(1, 6);
    expect(r.translation).toEqual(start.translation);
    const s = dragTransform('scale', start, mat4.create(), basis, 100, 0);
    expect(s.scale[0]).toBeCloseTo(Math.E, 6);
    expect(s.scale[1]).toBeCloseTo(s.scale[2], 9);
  });
});
