import { mat4, quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  bindSkin,
  compileSkeleton,
  computeSkinMatrices,
  createSkeleton,
  Pose,
  restWorldMatrices,
  skinFromRest,
  skinLinear,
  type Skeleton,
  type SkinWeights,
  type Transform,
} from '../src/index';
import { identity64, inverse64, maxAbsDiff, random, randomTransform, referenceWorld } from './fixtures';

/** The skeleton whose rest is the pose's current local TRS, so the reference walk gives the posed world. */
function skeletonOfPose(s: Skeleton, pose: Pose): Skeleton {
  return {
    bones: s.bones.map((b, i) => ({
      ...b,
      rest: {
        translation: Array.from(pose.translations.subarray(3 * i, 3 * i + 3)),
        rotation: Array.from(pose.rotations.subarray(4 * i, 4 * i + 4)),
        scale: Array.from(pose.scales.subarray(3 * i, 3 * i + 3)),
      } as unknown as Transform,
    })),
  };
}

function setLocal(pose: Pose, bone: number, t: Transform): void {
  pose.translations.set(t.translation, 3 * bone);
  pose.rotations.set(t.rotation, 4 * bone);
  pose.scales.set(t.scale, 3 * bone);
}

describe('Pose', () => {
  it('reset of a three-level chain returns every bone to its rest world transform', () => {
    const chain = createSkeleton([
      {
        name: 'root',
        parent: null,
        rest: { translation: [1, 2, 3], rotation: [0, 0, Math.SQRT1_2, Math.SQRT1_2], scale: [2, 2, 2] },
      },
      {
        name: 'mid',
        parent: 'root',
        rest: { translation: [0, 1.5, 0], rotation: [0.5, 0.5, 0.5, 0.5], scale: [1, 0.5, 1.5] },
      },
      {
        name: 'tip',
        parent: 'mid',
        rest: { translation: [0.2, 1, -0.4], rotation: [Math.sin(0.3), 0, 0, Math.cos(0.3)], scale: [0.7, 0.7, 0.7] },
      },
    ]);
    const pose = new Pose(compileSkeleton(chain));
    const rand = random(3);
    for (let i = 0; i < 3; i++) setLocal(pose, i, randomTransform(rand, false));
    pose.computeWorld();
    expect(maxAbsDiff(pose.world, restWorldMatrices(chain))).toBeGreaterThan(0.1);
    pose.resetToRest().computeWorld();
    for (let i = 0; i < 3; i++) {
      expect(maxAbsDiff(pose.world, referenceWorld(chain, i), 16 * i, 0, 16), chain.bones[i].name).toBeLessThan(1e-5);
    }
    // The tip's rest world by hand: root · mid · tip.
    const expected = mat4.create();
    for (const b of chain.bones) {
      mat4.multiply(
        expected,
        expected,
        mat4.fromRotationTranslationScale(mat4.create(), b.rest.rotation, b.rest.translation, b.rest.scale),
      );
    }
    expect(maxAbsDiff(pose.worldMatrix(2), expected)).toBeLessThan(1e-5);
  });

  it('two instances of one skeleton hold different poses at once', () => {
    const s = createSkeleton([
      { name: 'hips', parent: null, rest: { translation: [0, 1, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
      { name: 'knee', parent: 'hips', rest: { translation: [0, -0.5, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
      { name: 'foot', parent: 'knee', rest: { translation: [0, -0.5, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    ]);
    const layout = compileSkeleton(s);
    const a = new Pose(layout);
    const b = new Pose(layout);
    quat.setAxisAngle(a.rotations.subarray(4, 8), [1, 0, 0], Math.PI / 2);
    quat.setAxisAngle(b.rotations.subarray(4, 8), [0, 0, 1], -Math.PI / 4);
    mat4.fromTranslation(b.root, [5, 0, 0]);
    a.computeWorld();
    b.computeWorld();
    const footA = vec3.transformMat4(vec3.create(), [0, 0, 0], a.worldMatrix(2));
    const footB = vec3.transformMat4(vec3.create(), [0, 0, 0], b.worldMatrix(2));
    // a: knee bent forward 90° about x: foot goes from (0, 0, 0) to (0, 0.5, -0.5).
    expect(maxAbsDiff(footA, [0, 0.5, -0.5])).toBeLessThan(1e-6);
    // b: moved by +5 in x, knee turned -45° about z: foot at (5 - 0.5 sin45°, 0.5 - 0.5 cos45°, 0).
    expect(maxAbsDiff(footB, [5 - 0.5 * Math.SQRT1_2, 0.5 - 0.5 * Math.SQRT1_2, 0])).toBeLessThan(1e-6);
    for (const pose of [a, b]) {
      const posed = skeletonOfPose(s, pose);
      for (let i = 0; i < 3; i++)
        expect(maxAbsDiff(pose.world, referenceWorld(posed, i, pose.root), 16 * i, 0, 16)).toBeLessThan(1e-6);
    }
  });

  it('a 1,000-bone skeleton poses and skins like a straightforward gl-matrix reference', () => {
    const rand = random(11);
    const n = 1000;
    // A bushy tree with some long chains, so that both breadth and depth are exercised.
    const s = createSkeleton(
      Array.from({ length: n }, (_, i) => ({
        name: `bone${i}`,
        parent: i === 0 ? null : `bone${rand() < 0.7 ? i - 1 : Math.floor(rand() * i)}`,
        rest: {
          translation: [rand() * 0.2 - 0.1, 0.1 + rand() * 0.1, rand() * 0.2 - 0.1],
          rotation: quatOf(rand, 0.2),
          scale: [1, 1, 1],
        },
      })),
    );
    const layout = compileSkeleton(s);
    const pose = new Pose(layout);
    for (let i = 0; i < n; i++) pose.rotations.set(quatOf(rand, 0.3), 4 * i);
    mat4.fromRotationTranslationScale(pose.root, quatOf(rand, 1), [1, -2, 3], [1.5, 1.5, 1.5]);
    pose.computeWorld();
    const posed = skeletonOfPose(s, pose);
    for (let i = 0; i < n; i += 37) {
      const ref = referenceWorld(posed, i, pose.root);
      const scale = Math.max(1, ...Array.from(ref, Math.abs));
      expect(maxAbsDiff(pose.world, ref, 16 * i, 0, 16) / scale).toBeLessThan(1e-4);
    }

    // Skin every bone; each vertex sits near a random bone and has 4 random influences.
    const skin = skinFromRest(s, 'all', layout.names);
    const binding = bindSkin(skin, layout);
    const meshNode = 500;
    const vertexCount = 5000;
    const positions = new Float32Array(3 * vertexCount);
    const joints = new Uint16Array(4 * vertexCount);
    const weights = new Float32Array(4 * vertexCount);
    const rest = restWorldMatrices(s);
    for (let v = 0; v < vertexCount; v++) {
      const home = Math.floor(rand() * n);
      positions.set(
        vec3.transformMat4(
          vec3.create(),
          [rand() * 0.1, rand() * 0.1, rand() * 0.1],
          rest.subarray(16 * home, 16 * home + 16),
        ),
        3 * v,
      );
      let sum = 0;
      for (let k = 0; k < 4; k++) {
        joints[4 * v + k] = k === 0 ? home : Math.floor(rand() * n);
        weights[4 * v + k] = rand();
        sum += weights[4 * v + k];
      }
      for (let k = 0; k < 4; k++) weights[4 * v + k] /= sum;
    }
    const w: SkinWeights = { influences: 4, joints, weights };
    const T = computeSkinMatrices(pose, binding, meshNode, new Float32Array(16 * n));
    const out = new Float32Array(3 * vertexCount);
    skinLinear(positions, null, w, T, out, null);

    // Reference: Σ w_k (N⁻¹ · B_j · IBM_j) p, matrix by matrix with gl-matrix, in doubles.
    const inverseN = inverse64(referenceWorld(posed, meshNode, pose.root));
    const p = vec3.create();
    for (let v = 0; v < vertexCount; v += 7) {
      const expected = [0, 0, 0];
      for (let k = 0; k < 4; k++) {
        const j = joints[4 * v + k];
        const m = mat4.multiply(
          identity64(),
          referenceWorld(posed, j, pose.root),
          skin.inverseBindMatrices.subarray(16 * j, 16 * j + 16),
        );
        mat4.multiply(m, inverseN, m);
        vec3.transformMat4(p, positions.subarray(3 * v, 3 * v + 3), m);
        for (let c = 0; c < 3; c++) expected[c] += weights[4 * v + k] * p[c];
      }
      const scale = Math.max(1, ...expected.map(Math.abs));
      expect(maxAbsDiff(out, expected, 3 * v, 0, 3) / scale).toBeLessThan(1e-3);
    }
  });
});

function quatOf(rand: () => number, maxAngle: number): [number, number, number, number] {
  const q = quat.setAxisAngle(
    new Float64Array(4),
    vec3.normalize(vec3.create(), [rand() - 0.5, rand() - 0.5, rand() - 0.5]),
    maxAngle * (rand() * 2 - 1),
  );
  return [q[0], q[1], q[2], q[3]];
}
