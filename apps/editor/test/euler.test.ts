import { describe, expect, it } from 'vitest';
import { mat4, quat } from 'gl-matrix';
import { eulerDegreesToQuat, quatToEulerDegrees } from '../src/model/euler';

describe('Euler XYZ', () => {
  it('matches rotating about X, then Y, then Z', () => {
    const q = eulerDegreesToQuat([30, -50, 120]);
    const expected = quat.create();
    quat.rotateZ(expected, expected, (120 * Math.PI) / 180);
    quat.rotateY(expected, expected, (-50 * Math.PI) / 180);
    quat.rotateX(expected, expected, (30 * Math.PI) / 180);
    const a = mat4.fromQuat(mat4.create(), q);
    const b = mat4.fromQuat(mat4.create(), expected);
    for (let i = 0; i < 16; i++) expect(a[i]).toBeCloseTo(b[i], 6);
  });

  it('round-trips away from gimbal lock and stays a valid rotation at it', () => {
    for (const e of [
      [10, 20, 30],
      [-170, 80, 5],
      [0, 0, 0],
      [45, -89, -135],
    ] as [number, number, number][]) {
      const back = quatToEulerDegrees(eulerDegreesToQuat(e));
      back.forEach((v, i) => expect(v).toBeCloseTo(e[i], 4));
    }
    const locked = eulerDegreesToQuat([20, 90, 10]);
    const again = eulerDegreesToQuat(quatToEulerDegrees(locked));
    expect(Math.abs(quat.dot(locked, again))).toBeCloseTo(1, 6);
  });
});
