// Random skins for the skinning kernel tests, and the error measure they are held to.
import { mat4, vec3 } from 'gl-matrix';
import type { SkinWeights } from '../src/index';
import { random, randomTransform } from './fixtures';

export interface Skin {
  positions: Float32Array;
  normals: Float32Array;
  weights: SkinWeights;
  matrices: Float32Array;
}

/**
 * Random vertices in [-2, 2]³ and unit normals; per vertex a random number of non-zero influences
 * (1 to all) in random slots, with repeated joints; every 50th vertex has all weights zero. The
 * matrices are TRS with non-uniform scale on every other joint.
 */
export function randomSkin(seed: number, vertexCount: number, influences: 4 | 8, jointCount: number): Skin {
  const rand = random(seed);
  const matrices = new Float32Array(16 * jointCount);
  for (let j = 0; j < jointCount; j++) {
    const t = randomTransform(rand, j % 2 === 0);
    mat4.fromRotationTranslationScale(matrices.subarray(16 * j, 16 * j + 16), t.rotation, t.translation, t.scale);
  }
  const positions = Float32Array.from({ length: 3 * vertexCount }, () => rand() * 4 - 2);
  const normals = new Float32Array(3 * vertexCount);
  const joints = new Uint16Array(influences * vertexCount);
  const weights = new Float32Array(influences * vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    normals.set(vec3.normalize(vec3.create(), [rand() - 0.5, rand() - 0.5, rand() - 0.5]), 3 * v);
    if (v % 50 === 49) continue;
    const used = 1 + Math.floor(rand() * influences);
    let sum = 0;
    for (let k = 0; k < influences; k++) {
      joints[influences * v + k] = Math.floor(rand() * jointCount);
      if (k < used) sum += weights[influences * v + k] = rand() + 0.01;
    }
    for (let k = 0; k < influences; k++) weights[influences * v + k] /= sum;
    // Move the weights to random slots so that zeros sit anywhere, the first slot included.
    for (let k = influences - 1; k > 0; k--) {
      const s = Math.floor(rand() * (k + 1));
      const o = influences * v;
      [weights[o + k], weights[o + s]] = [weights[o + s], weights[o + k]];
      [joints[o + k], joints[o + s]] = [joints[o + s], joints[o + k]];
    }
  }
  return { positions, normals, weights: { influences, joints, weights }, matrices };
}

/** Largest |a - b| / max(1, |b|): relative error, absolute near zero. */
export function maxRelDiff(a: Float32Array, b: Float32Array): number {
  let d = 0;
  for (let i = 0; i < b.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]) / Math.max(1, Math.abs(b[i])));
  return d;
}
