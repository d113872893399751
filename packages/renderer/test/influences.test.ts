import { describe, expect, it } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import type { SkinWeights } from '@bonework/skeleton';
import { usedInfluences } from '../src/gpu/influences';
import { matricesToAffine } from '../src/gpu/skinTexture';

const skin = (influences: 4 | 8, rows: number[][]): SkinWeights => ({
  influences,
  joints: new Uint16Array(rows.length * influences),
  weights: Float32Array.from(rows.flat()),
});

describe('usedInfluences', () => {
  it('counts the highest weighted slot of any vertex, rounded up to 1, 2, 4 or 8', () => {
    expect(usedInfluences(skin(4, [[1, 0, 0, 0]]))).toBe(1);
    expect(usedInfluences(skin(4, [[0, 0, 0, 0]]))).toBe(1);
    expect(
      usedInfluences(
        skin(4, [
          [0.5, 0.5, 0, 0],
          [1, 0, 0, 0],
        ]),
      ),
    ).toBe(2);
    // Slots, not how many weights: one weight in the third slot needs the 4-slot variant.
    expect(usedInfluences(skin(4, [[0, 0, 1, 0]]))).toBe(4);
    expect(usedInfluences(skin(4, [[0.5, 0, 0, 0.5]]))).toBe(4);
    expect(
      usedInfluences(
        skin(8, [
          [1, 0, 0, 0, 0, 0, 0, 0],
          [0.5, 0.5, 0, 0, 0, 0, 0, 0],
        ]),
      ),
    ).toBe(2);
    expect(usedInfluences(skin(8, [[0.9, 0, 0, 0, 0.1, 0, 0, 0]]))).toBe(8);
    expect(usedInfluences(skin(8, [[0.9, 0, 0, 0, 0, 0, 0, 0.1]]))).toBe(8);
  });

  it('treats a NaN weight as used, and reads only the vertex range asked for', () => {
    expect(usedInfluences(skin(4, [[1, Number.NaN, 0, 0]]))).toBe(2);
    const s = skin(4, [
      [1, 0, 0, 0],
      [0.5, 0.5, 0, 0],
      [0.25, 0.25, 0.25, 0.25],
    ]);
    expect(usedInfluences(s, 0, 1)).toBe(1);
    expect(usedInfluences(s, 1, 1)).toBe(2);
    expect(usedInfluences(s, 0, 2)).toBe(2);
    expect(usedInfluences(s, 2, 1)).toBe(4);
    expect(usedInfluences(s)).toBe(4);
  });
});

describe('matricesToAffine', () => {
  it('keeps the three rows that move a point exactly as the 4×4 matrix does (gl-matrix as the oracle)', () => {
    const matrices = new Float32Array(32);
    const a = mat4.fromRotationTranslationScale(mat4.create(), [0.1, 0.7, -0.2, 0.68], [1, -2, 3], [1.5, 0.5, 2]);
    const b = mat4.fromTranslation(mat4.create(), [-4, 5, 6]);
    matrices.set(a, 0);
    matrices.set(b, 16);
    const out = new Float32Array(24);
    matricesToAffine(matrices, 2, out);
    const p = [0.3, -1.2, 2.5];
    for (let j = 0; j < 2; j++) {
      const expected = vec3.transformMat4(vec3.create(), p, matrices.subarray(16 * j, 16 * j + 16));
      for (let r = 0; r < 3; r++) {
        const row = out.subarray(12 * j + 4 * r, 12 * j + 4 * r + 4);
        expect(row[0] * p[0] + row[1] * p[1] + row[2] * p[2] + row[3]).toBeCloseTo(expected[r], 5);
      }
    }
  });
});
