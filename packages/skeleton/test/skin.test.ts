import { mat4, quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  bindSkin,
  compileSkeleton,
  computeSkinMatrices,
  createSkeleton,
  limitInfluences,
  normalizeWeights,
  Pose,
  pruneWeights,
  restWorldMatrices,
  SkinBindError,
  skinFromRest,
  SkinWeightsError,
  validateWeights,
  type SkinWeights,
} from '../src/index';
import { identity64, inverse64, maxAbsDiff, random, randomTransform } from './fixtures';

const w4 = (joints: number[], weights: number[]): SkinWeights => ({
  influences: 4,
  joints: Uint16Array.from(joints),
  weights: Float32Array.from(weights),
});

function errorOf(f: () => unknown): SkinWeightsError {
  try {
    f();
  } catch (error) {
    expect(error).toBeInstanceOf(SkinWeightsError);
    return error as SkinWeightsError;
  }
  throw new Error('expected a SkinWeightsError');
}

describe('skin weights', () => {
  it('normalizes every vertex to sum 1 and leaves all-zero vertices alone', () => {
    const w = normalizeWeights(w4([0, 1, 2, 3, 0, 0, 0, 0], [1, 1, 2, 0, 0, 0, 0, 0]));
    expect(Array.from(w.weights)).toEqual([0.25, 0.25, 0.5, 0, 0, 0, 0, 0]);
  });

  it('limits influences to the largest ones and renormalizes, including 8 → 4', () => {
    const w = limitInfluences(w4([4, 5, 6, 7], [0.1, 0.4, 0.2, 0.3]), 2);
    expect(Array.from(w.joints.subarray(0, 2))).toEqual([5, 7]);
    expect(w.weights[0]).toBeCloseTo(0.4 / 0.7, 6);
    expect(w.weights[1]).toBeCloseTo(0.3 / 0.7, 6);
    expect(Array.from(w.weights.subarray(2))).toEqual([0, 0]);

    const eight: SkinWeights = {
      influences: 8,
      joints: Uint16Array.of(0, 1, 2, 3, 4, 5, 6, 7),
      weights: Float32Array.of(0.05, 0.2, 0.05, 0.1, 0.3, 0.05, 0.15, 0.1),
    };
    const four = limitInfluences(eight, 4);
    expect(four.influences).toBe(4);
    expect(Array.from(four.joints)).toEqual([4, 1, 6, 3]); // 0.3, 0.2, 0.15, then the first 0.1
    const sum = four.weights.reduce((a, b) => a + b);
    expect(sum).toBeCloseTo(1, 6);
    expect(four.weights[0] / four.weights[1]).toBeCloseTo(1.5, 5);
  });

  it('prunes small weights but never a vertex’s largest one', () => {
    const w = pruneWeights(w4([0, 1, 2, 3, 0, 1, 2, 3], [0.6, 0.3, 0.05, 0.05, 0.01, 0.02, 0.015, 0.005]), 0.1);
    expect(w.weights[0]).toBeCloseTo(0.6 / 0.9, 6);
    expect(w.weights[1]).toBeCloseTo(0.3 / 0.9, 6);
    expect(Array.from(w.weights.subarray(2, 4))).toEqual([0, 0]);
    expect(Array.from(w.weights.subarray(4))).toEqual([0, 1, 0, 0]); // all below: the largest stays
    expect(w.joints[5]).toBe(1);
  });

  it('validates: NaN, negative, all-zero and out-of-range indices name the vertex', () => {
    const good = w4([0, 1, 0, 0, 2, 0, 0, 0], [0.5, 0.5, 0, 0, 1, 0, 0, 0]);
    expect(validateWeights(good, 3)).toBe(good);
    const cases: [SkinWeights, string][] = [
      [w4([0, 1, 0, 0, 0, 1, 0, 0], [1, 0, 0, 0, NaN, 1, 0, 0]), 'nan'],
      [w4([0, 1, 0, 0, 0, 1, 0, 0], [1, 0, 0, 0, -0.2, 1.2, 0, 0]), 'negative'],
      [w4([0, 1, 0, 0, 0, 1, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0]), 'all-zero'],
      [w4([0, 1, 0, 0, 0, 3, 0, 0], [1, 0, 0, 0, 0.5, 0.5, 0, 0]), 'index-out-of-range'],
    ];
    for (const [w, code] of cases) {
      const error = errorOf(() => validateWeights(w, 3));
      expect(error.code).toBe(code);
      expect(error.vertex).toBe(1);
      expect(error.message).toMatch(/^vertex 1: /);
    }
    expect(
      errorOf(() => validateWeights({ influences: 4, joints: new Uint16Array(4), weights: new Float32Array(3) }, 1))
        .code,
    ).toBe('bad-length');
  });

  it('fixes bad weights when asked', () => {
    const bad = w4([0, 1, 0, 0, 0, 9, 1, 0, 0, 0, 0, 0], [NaN, 2, 0, 0, 0.5, 0.5, -1, 0, 0, 0, 0, 0]);
    const fixed = validateWeights(bad, 3, { fix: true });
    expect(Array.from(fixed.weights)).toEqual([0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]);
    expect(fixed.joints[5]).toBe(0); // out-of-range index cleared
    expect(validateWeights(fixed, 3)).toBe(fixed);
    expect(Number.isNaN(bad.weights[0])).toBe(true); // input untouched
  });
});

describe('skin matrices', () => {
  const rand = random(21);
  // scene ─ armature ─ hips ─ thigh ─ shin;  armature ─ body (the mesh node)
  const s = createSkeleton([
    { name: 'scene', parent: null, rest: randomTransform(rand) },
    { name: 'armature', parent: 'scene', rest: randomTransform(rand) },
    { name: 'hips', parent: 'armature', rest: randomTransform(rand) },
    { name: 'thigh', parent: 'hips', rest: randomTransform(rand) },
    { name: 'shin', parent: 'thigh', rest: randomTransform(rand) },
    { name: 'body', parent: 'armature', rest: randomTransform(rand) },
  ]);
  const layout = compileSkeleton(s);

  it('T_j = N⁻¹ · B_j · IBM_j with a non-identity mesh node and instance root', () => {
    const skin = skinFromRest(s, 'legs', ['shin', 'hips', 'thigh']);
    const binding = bindSkin(skin, layout);
    expect(Array.from(binding.joints)).toEqual([4, 2, 3]);
    const pose = new Pose(layout);
    mat4.fromRotationTranslationScale(pose.root, quat.setAxisAngle(quat.create(), [0, 1, 0], 1), [2, 0, -1], [3, 3, 3]);
    quat.setAxisAngle(pose.rotations.subarray(16, 20), [1, 0, 0], 0.7);
    pose.computeWorld();
    const meshNode = layout.indexOf('body');
    const T = computeSkinMatrices(pose, binding, meshNode);
    const N = pose.worldMatrix(meshNode);
    expect(maxAbsDiff(N, identity64())).toBeGreaterThan(0.1);
    binding.joints.forEach((bone, j) => {
      const expected = mat4.multiply(identity64(), inverse64(N), pose.worldMatrix(bone));
      mat4.multiply(expected, expected, skin.inverseBindMatrices.subarray(16 * j, 16 * j + 16));
      expect(maxAbsDiff(T, expected, 16 * j, 0, 16)).toBeLessThan(1e-4);
      // Drawn under N, a rest-bound vertex lands where the posed bone carries it.
      const p = vec3.fromValues(0.3, -0.2, 0.5);
      const world = vec3.transformMat4(
        vec3.create(),
        vec3.transformMat4(vec3.create(), p, T.subarray(16 * j, 16 * j + 16)),
        N,
      );
      const rest = restWorldMatrices(s).subarray(16 * bone, 16 * bone + 16);
      const local = vec3.transformMat4(vec3.create(), p, inverse64(rest));
      expect(maxAbsDiff(world, vec3.transformMat4(vec3.create(), local, pose.worldMatrix(bone)))).toBeLessThan(1e-4);
    });
  });

  it('at rest with bind = rest, every skin matrix is N⁻¹ · root', () => {
    const binding = bindSkin(skinFromRest(s, 'legs', ['hips', 'thigh', 'shin']), layout);
    const pose = new Pose(layout);
    mat4.fromTranslation(pose.root, [0, 5, 0]);
    pose.computeWorld();
    const meshNode = layout.indexOf('body');
    const T = computeSkinMatrices(pose, binding, meshNode);
    const expected = mat4.multiply(identity64(), inverse64(pose.worldMatrix(meshNode)), pose.root);
    for (let j = 0; j < 3; j++) expect(maxAbsDiff(T, expected, 16 * j, 0, 16)).toBeLessThan(1e-4);
  });

  it('names the missing joint when a skin does not fit the skeleton', () => {
    const skin = {
      ...skinFromRest(s, 'legs', ['hips']),
      joints: ['hips', 'tail'],
      inverseBindMatrices: new Float32Array(32),
    };
    expect(() => bindSkin(skin, layout)).toThrow(SkinBindError);
    expect(() => bindSkin(skin, layout)).toThrow(/"tail"/);
  });
});
