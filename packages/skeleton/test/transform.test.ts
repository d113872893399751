import { describe, expect, it } from 'vitest';
import { mat4, quat } from 'gl-matrix';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { matrixToTransform, skinDualQuaternion, skinLinearJs, writeDualQuaternion } from '../src/index';

const degrees = (rad: number) => (rad * 180) / Math.PI;

/** Angle between two rotations (quaternions, either sign), in degrees. */
function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const dot = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return degrees(2 * Math.acos(Math.min(1, dot)));
}

function compose(rotation: quat, translation: [number, number, number], scale: [number, number, number]): mat4 {
  return mat4.fromRotationTranslationScale(mat4.create(), rotation, translation, scale);
}

describe('matrixToTransform: the one matrix → TRS decomposition', () => {
  const sixty = quat.setAxisAngle(quat.create(), [0.3, 0.9, -0.3], Math.PI / 3);
  quat.normalize(sixty, sixty);

  it('recovers a 60° rotation under the non-uniform scale (2, 1, 1) exactly, like three.js', () => {
    const m = compose(sixty, [1, 2, 3], [2, 1, 1]);
    const t = matrixToTransform(m);
    expect(angleBetween(t.rotation, sixty)).toBeLessThan(0.05);
    t.scale.forEach((s, k) => expect(s).toBeCloseTo([2, 1, 1][k], 6));
    expect(t.translation).toEqual([1, 2, 3]);
    const position = new Vector3(),
      rotation = new Quaternion(),
      scale = new Vector3();
    new Matrix4().fromArray(Array.from(m)).decompose(position, rotation, scale);
    expect(angleBetween(t.rotation, [rotation.x, rotation.y, rotation.z, rotation.w])).toBeLessThan(0.05);
    expect(t.scale[0]).toBeCloseTo(scale.x, 6);
    // gl-matrix 3.4's getRotation, which the editor used, is about 12° off here: the case is a real one.
    const glMatrix = mat4.getRotation(quat.create(), m);
    expect(angleBetween(quat.normalize(glMatrix, glMatrix), sixty)).toBeGreaterThan(5);
  });

  it('a negative scale becomes a negative x scale with a proper rotation, and recomposes to the matrix', () => {
    for (const s of [
      [-2, 1, 1],
      [1, -1, 1],
      [1, 1, -3],
      [-1, -1, -1],
      [0.5, -2, 4],
    ] as [number, number, number][]) {
      const m = compose(sixty, [-1, 0.5, 2], s);
      const t = matrixToTransform(m);
      expect(Math.hypot(...t.rotation)).toBeCloseTo(1, 9);
      const back = compose(t.rotation, t.translation, t.scale);
      for (let k = 0; k < 16; k++) expect(back[k]).toBeCloseTo(m[k], 5);
      const position = new Vector3(),
        rotation = new Quaternion(),
        scale = new Vector3();
      new Matrix4().fromArray(Array.from(m)).decompose(position, rotation, scale);
      expect(t.scale[0]).toBeCloseTo(scale.x, 5);
      expect(angleBetween(t.rotation, [rotation.x, rotation.y, rotation.z, rotation.w])).toBeLessThan(0.05);
    }
  });
});

describe('dual-quaternion preparation (one copy for the CPU and the shader)', () => {
  it('a joint scaled to zero on one axis (a part hidden by an animation) skins to M·p, not NaN', () => {
    const m = compose(quat.setAxisAngle(quat.create(), [0, 0, 1], 0.4), [0.2, 1, 0], [0, 1, 1]);
    const matrices = new Float32Array(m);
    const positions = new Float32Array([0.3, -1.1, 2, 1, 1, 1]);
    const skin = {
      influences: 4 as const,
      joints: new Uint16Array(8),
      weights: new Float32Array([1, 0, 0, 0, 1, 0, 0, 0]),
    };
    const dqs = new Float32Array(6),
      lbs = new Float32Array(6);
    skinDualQuaternion(positions, null, skin, matrices, dqs, null);
    skinLinearJs(positions, null, skin, matrices, lbs, null);
    for (let k = 0; k < 6; k++) expect(dqs[k]).toBeCloseTo(lbs[k], 5);
  });

  it('packs the same joint for the CPU (3 floats a column) and the shader (4, padded)', () => {
    const m = compose(quat.setAxisAngle(quat.create(), [1, 0, 0], -1.2), [0, -2, 1], [1.5, 0.5, 2]);
    const packed = new Float64Array(17),
      padded = new Float32Array(20);
    expect(writeDualQuaternion(m, 0, packed, 0, 3)).toBe(true);
    expect(writeDualQuaternion(m, 0, padded, 0, 4)).toBe(true);
    for (let k = 0; k < 8; k++) expect(padded[k]).toBeCloseTo(packed[k], 6);
    for (let c = 0; c < 3; c++) {
      for (let r = 0; r < 3; r++) expect(padded[8 + 4 * c + r]).toBeCloseTo(packed[8 + 3 * c + r], 6);
      expect(padded[8 + 4 * c + 3]).toBe(0);
    }
    expect(writeDualQuaternion(compose(quat.create(), [1, 2, 3], [1, 1, 1]), 0, packed, 0, 3)).toBe(false);
  });
});
