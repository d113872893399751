import { describe, expect, it } from 'vitest';
import { mat4, quat } from 'gl-matrix';
import { skinDualQuaternion, type SkinWeights } from '@bonework/skeleton';
import { DUAL_QUATERNION_FLOATS, matricesToDualQuaternions } from '../src/gpu/dualQuaternion';

/** The vertex shader's dual-quaternion path, in TypeScript, over the texture layout. */
function shaderDqs(dq: Float32Array, joints: number[], weights: number[], p: number[]): number[] {
  const texel = (j: number, k: number) =>
    Array.from(dq.subarray(DUAL_QUATERNION_FLOATS * j + 4 * k, DUAL_QUATERNION_FLOATS * j + 4 * k + 4));
  const pivot = texel(joints[0], 0);
  const real = [0, 0, 0, 0],
    dual = [0, 0, 0, 0];
  const stretch = new Array(9).fill(0);
  joints.forEach((j, k) => {
    const w = weights[k];
    const r = texel(j, 0),
      d = texel(j, 1);
    for (let c = 0; c < 3; c++) for (let i = 0; i < 3; i++) stretch[3 * c + i] += texel(j, 2 + c)[i] * w;
    const wq = r.reduce((s, x, i) => s + x * pivot[i], 0) < 0 ? -w : w;
    for (let i = 0; i < 4; i++) {
      real[i] += r[i] * wq;
      dual[i] += d[i] * wq;
    }
  });
  const len = Math.hypot(...real);
  for (let i = 0; i < 4; i++) {
    real[i] /= len;
    dual[i] /= len;
  }
  const s = [0, 1, 2].map((i) => stretch[i] * p[0] + stretch[3 + i] * p[1] + stretch[6 + i] * p[2]);
  const [x, y, z, w] = real;
  const cross = (a: number[], b: number[]) => [
    a[1] * b[2] - a[2] * b[1],
    a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0],
  ];
  const inner = cross([x, y, z], s).map((c, i) => c + w * s[i]);
  const rotated = cross([x, y, z], inner).map((c, i) => s[i] + 2 * c);
  const t = cross([x, y, z], dual.slice(0, 3)).map((c, i) => 2 * (w * dual[i] - dual[3] * real[i] + c));
  return rotated.map((c, i) => c + t[i]);
}

describe('matricesToDualQuaternions', () => {
  const matrices = new Float32Array(16 * 3);
  mat4.fromRotationTranslationScale(
    matrices.subarray(0, 16),
    quat.setAxisAngle(quat.create(), [0, 0, 1], 0.3),
    [1, 2, 3],
    [1, 1, 1],
  );
  mat4.fromRotationTranslationScale(
    matrices.subarray(16, 32),
    quat.setAxisAngle(quat.create(), [0.6, 0.8, 0], 2.9),
    [-1, 0.5, 0],
    [1, 1, 1],
  );
  mat4.fromRotationTranslationScale(
    matrices.subarray(32, 48),
    quat.setAxisAngle(quat.create(), [1, 0, 0], -1.2),
    [0, -2, 1],
    [1.5, 0.7, 1.2],
  );
  const dq = new Float32Array(3 * DUAL_QUATERNION_FLOATS);
  matricesToDualQuaternions(matrices, 3, dq);

  it('reproduces each matrix exactly for a single influence, scaled ones included', () => {
    for (let j = 0; j < 3; j++) {
      const p = [0.3, -1.1, 2];
      const expected = [0, 1, 2].map(
        (i) =>
          matrices[16 * j + i] * p[0] +
          matrices[16 * j + 4 + i] * p[1] +
          matrices[16 * j + 8 + i] * p[2] +
          matrices[16 * j + 12 + i],
      );
      shaderDqs(dq, [j], [1], p).forEach((c, i) => expect(c).toBeCloseTo(expected[i], 4));
    }
  });

  it('blends like @bonework/skeleton skinDualQuaternion (the CPU reference the e2e tests compare against)', () => {
    // Uniform scale only: gl-matrix 3.4's mat4.getRotation, which the skeleton package uses, mixes up
    // rows and columns under non-uniform scale, so the two would differ for a reason outside this module.
    mat4.fromRotationTranslationScale(
      matrices.subarray(32, 48),
      quat.setAxisAngle(quat.create(), [1, 0, 0], -1.2),
      [0, -2, 1],
      [1.3, 1.3, 1.3],
    );
    matricesToDualQuaternions(matrices, 3, dq);
    const positions = new Float32Array([0.3, -1.1, 2, 1, 1, 1, -2, 0, 0.5]);
    const joints = [0, 1, 0, 0, 2, 1, 1, 0, 2, 0, 1, 2];
    const weights = [0.7, 0.3, 0, 0, 0.5, 0.5, 0, 0, 0.2, 0.3, 0.5, 0];
    const skin: SkinWeights = { influences: 4, joints: new Uint16Array(joints), weights: new Float32Array(weights) };
    const cpu = new Float32Array(9);
    skinDualQuaternion(positions, null, skin, matrices, cpu, null);
    for (let v = 0; v < 3; v++) {
      const used = [0, 1, 2, 3].filter((k) => weights[4 * v + k] > 0);
      const gpu = shaderDqs(
        dq,
        used.map((k) => joints[4 * v + k]),
        used.map((k) => weights[4 * v + k]),
        Array.from(positions.subarray(3 * v, 3 * v + 3)),
      );
      gpu.forEach((c, i) => expect(c).toBeCloseTo(cpu[3 * v + i], 4));
    }
  });
});
