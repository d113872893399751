import { mat4, quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  applyMorphTargets,
  bindSkin,
  compileSkeleton,
  computeSkinMatrices,
  createSkeleton,
  Pose,
  skinDualQuaternion,
  skinFromRest,
  skinLinear,
  type SkinWeights,
} from '../src/index';
import { maxAbsDiff, random, randomTransform } from './fixtures';

/** A tube along +x from -1 to 1: `rings` rings of `segments` vertices, radius r. */
function tube(rings: number, segments: number, r: number) {
  const positions = new Float32Array(3 * rings * segments);
  const normals = new Float32Array(3 * rings * segments);
  for (let i = 0; i < rings; i++) {
    for (let k = 0; k < segments; k++) {
      const a = (2 * Math.PI * k) / segments;
      const v = i * segments + k;
      positions.set([-1 + (2 * i) / (rings - 1), r * Math.cos(a), r * Math.sin(a)], 3 * v);
      normals.set([0, Math.cos(a), Math.sin(a)], 3 * v);
    }
  }
  return { positions, normals, count: rings * segments };
}

/** Radius of one ring of a skinned tube: distances of its vertices from their centroid. */
function ringRadii(out: Float32Array, ring: number, segments: number): { min: number; max: number } {
  const c = [0, 0, 0];
  for (let k = 0; k < segments; k++) for (let d = 0; d < 3; d++) c[d] += out[3 * (ring * segments + k) + d] / segments;
  let min = Infinity;
  let max = 0;
  for (let k = 0; k < segments; k++) {
    const o = 3 * (ring * segments + k);
    const r = Math.hypot(out[o] - c[0], out[o + 1] - c[1], out[o + 2] - c[2]);
    min = Math.min(min, r);
    max = Math.max(max, r);
  }
  return { min, max };
}

describe('CPU skinning', () => {
  it('DQS equals LBS for vertices bound rigidly to one bone, whatever the bone transform', () => {
    const rand = random(5);
    const jointCount = 6;
    const matrices = new Float32Array(16 * jointCount);
    for (let j = 0; j < jointCount; j++) {
      const t = randomTransform(rand, j % 2 === 0); // odd joints with non-uniform scale
      mat4.fromRotationTranslationScale(matrices.subarray(16 * j, 16 * j + 16), t.rotation, t.translation, t.scale);
    }
    for (const influences of [4, 8] as const) {
      const n = 200;
      const positions = Float32Array.from({ length: 3 * n }, () => rand() * 4 - 2);
      const normals = new Float32Array(3 * n);
      for (let v = 0; v < n; v++)
        normals.set(vec3.normalize(vec3.create(), [rand() - 0.5, rand() - 0.5, rand() - 0.5]), 3 * v);
      const joints = new Uint16Array(influences * n);
      const weights = new Float32Array(influences * n);
      for (let v = 0; v < n; v++) {
        const slot = v % influences; // the single influence sits in any slot
        joints[influences * v + slot] = v % jointCount;
        weights[influences * v + slot] = 1;
      }
      const w: SkinWeights = { influences, joints, weights };
      const lbs = new Float32Array(3 * n),
        dqs = new Float32Array(3 * n);
      const lbsN = new Float32Array(3 * n),
        dqsN = new Float32Array(3 * n);
      skinLinear(positions, normals, w, matrices, lbs, lbsN);
      skinDualQuaternion(positions, normals, w, matrices, dqs, dqsN);
      expect(maxAbsDiff(dqs, lbs)).toBeLessThan(1e-5);
      expect(maxAbsDiff(dqsN, lbsN)).toBeLessThan(1e-5);
      // And both are the joint's matrix applied to the vertex.
      const v = 3;
      const expected = vec3.transformMat4(
        vec3.create(),
        positions.subarray(9, 12),
        matrices.subarray(16 * (v % jointCount), 16 * (v % jointCount) + 16),
      );
      expect(maxAbsDiff(lbs, expected, 9)).toBeLessThan(1e-5);
    }
  });

  it('DQS blends the rotation of a non-uniformly scaled joint, and its stretch linearly', () => {
    // J0 = identity, J1 = R(90° about z) · S(2, 0.5, 1): a 50/50 vertex turns by 45° after the averaged stretch.
    const r90 = quat.setAxisAngle(quat.create(), [0, 0, 1], Math.PI / 2);
    const matrices = new Float32Array(32);
    mat4.identity(matrices.subarray(0, 16));
    mat4.fromRotationTranslationScale(matrices.subarray(16, 32), r90, [0, 0, 0], [2, 0.5, 1]);
    const w: SkinWeights = {
      influences: 4,
      joints: new Uint16Array([0, 1, 0, 0]),
      weights: new Float32Array([0.5, 0.5, 0, 0]),
    };
    const p = new Float32Array([1, 1, 0]);
    const out = new Float32Array(3);
    skinDualQuaternion(p, null, w, matrices, out, null);
    const stretched = vec3.fromValues((1 + 2) / 2, (1 + 0.5) / 2, 0);
    const expected = vec3.transformQuat(
      vec3.create(),
      stretched,
      quat.setAxisAngle(quat.create(), [0, 0, 1], Math.PI / 4),
    );
    expect(maxAbsDiff(out, expected)).toBeLessThan(1e-5);
  });

  it('at a 90° bend DQS keeps the tube radius where LBS collapses the elbow', () => {
    const radius = 0.2;
    const rings = 21; // ring 10 is at x = 0, the joint
    const segments = 32;
    const mesh = tube(rings, segments, radius);
    const s = createSkeleton([
      { name: 'upper', parent: null, rest: { translation: [-1, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
      { name: 'lower', parent: 'upper', rest: { translation: [1, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    ]);
    const layout = compileSkeleton(s);
    const binding = bindSkin(skinFromRest(s, 'arm', ['upper', 'lower']), layout);
    // Smooth weights over x in [-0.4, 0.4]: 50/50 at the joint.
    const joints = new Uint16Array(4 * mesh.count);
    const weights = new Float32Array(4 * mesh.count);
    for (let v = 0; v < mesh.count; v++) {
      const x = mesh.positions[3 * v];
      const u = Math.min(1, Math.max(0, (x + 0.4) / 0.8));
      const lower = u * u * (3 - 2 * u);
      joints.set([0, 1, 0, 0], 4 * v);
      weights.set([1 - lower, lower, 0, 0], 4 * v);
    }
    const w: SkinWeights = { influences: 4, joints, weights };
    const pose = new Pose(layout);
    quat.setAxisAngle(pose.rotations.subarray(4, 8), [0, 0, 1], Math.PI / 2);
    pose.computeWorld();
    const T = computeSkinMatrices(pose, binding, -1);
    const lbs = new Float32Array(3 * mesh.count);
    const dqs = new Float32Array(3 * mesh.count);
    skinLinear(mesh.positions, null, w, T, lbs, null);
    skinDualQuaternion(mesh.positions, null, w, T, dqs, null);

    const joint = ringRadii(lbs, 10, segments);
    const jointDq = ringRadii(dqs, 10, segments);
    // LBS at 50/50 averages I and a 90° rotation: the in-plane radius shrinks to cos 45° ≈ 0.707.
    expect(joint.min / radius).toBeLessThan(0.75);
    expect(joint.min / radius).toBeGreaterThan(0.65);
    // DQS turns the ring by 45° instead: the radius stays (within the sampling of the ring).
    expect(jointDq.min / radius).toBeGreaterThan(0.99);
    expect(jointDq.max / radius).toBeLessThan(1.01);
    // Far from the joint both agree with the rigid bones.
    expect(maxAbsDiff(lbs, dqs, 0, 0, 3 * segments)).toBeLessThan(1e-6);
    const tip = 3 * (20 * segments); // ring 20 at x = 1 follows 'lower': (1, 0, 0) → (0, 1, 0) + r offsets
    expect(maxAbsDiff(dqs, [-radius, 1, 0], tip)).toBeLessThan(1e-5);
  });

  it('8 influences give the same result as the same weights spread over 4', () => {
    const rand = random(8);
    const jointCount = 5;
    const matrices = new Float32Array(16 * jointCount);
    for (let j = 0; j < jointCount; j++) {
      const t = randomTransform(rand);
      mat4.fromRotationTranslationScale(matrices.subarray(16 * j, 16 * j + 16), t.rotation, t.translation, t.scale);
    }
    const n = 100;
    const positions = Float32Array.from({ length: 3 * n }, () => rand() * 2 - 1);
    const normals = Float32Array.from({ length: 3 * n }, () => rand() * 2 - 1);
    const j4 = new Uint16Array(4 * n),
      w4 = new Float32Array(4 * n);
    const j8 = new Uint16Array(8 * n),
      w8 = new Float32Array(8 * n);
    for (let v = 0; v < n; v++) {
      const ws = [rand(), rand(), rand(), rand()];
      const sum = ws.reduce((a, b) => a + b);
      for (let k = 0; k < 4; k++) {
        const j = (v + k) % jointCount;
        j4[4 * v + k] = j;
        w4[4 * v + k] = ws[k] / sum;
        // Each influence split in two halves, one in each glTF set.
        j8[8 * v + k] = j;
        j8[8 * v + 4 + k] = j;
        w8[8 * v + k] = w8[8 * v + 4 + k] = ws[k] / sum / 2;
      }
    }
    for (const skin of [skinLinear, skinDualQuaternion]) {
      const a = new Float32Array(3 * n),
        b = new Float32Array(3 * n);
      const an = new Float32Array(3 * n),
        bn = new Float32Array(3 * n);
      skin(positions, normals, { influences: 4, joints: j4, weights: w4 }, matrices, a, an);
      skin(positions, normals, { influences: 8, joints: j8, weights: w8 }, matrices, b, bn);
      expect(maxAbsDiff(a, b)).toBeLessThan(1e-5);
      expect(maxAbsDiff(an, bn)).toBeLessThan(1e-5);
      for (let v = 0; v < n; v++) expect(Math.hypot(...an.subarray(3 * v, 3 * v + 3))).toBeCloseTo(1, 5);
    }
  });

  it('skins normals with the rotation and renormalizes them under scale', () => {
    const m = mat4.fromRotationTranslationScale(
      new Float32Array(16),
      quat.setAxisAngle(quat.create(), [0, 0, 1], Math.PI / 2),
      [3, 0, 0],
      [2, 2, 2],
    );
    const w: SkinWeights = { influences: 4, joints: new Uint16Array(4), weights: Float32Array.of(1, 0, 0, 0) };
    const out = new Float32Array(3),
      outN = new Float32Array(3);
    for (const skin of [skinLinear, skinDualQuaternion]) {
      skin(Float32Array.of(1, 0, 0), Float32Array.of(1, 0, 0), w, m as Float32Array, out, outN);
      expect(maxAbsDiff(out, [3, 2, 0])).toBeLessThan(1e-6);
      expect(maxAbsDiff(outN, [0, 1, 0])).toBeLessThan(1e-6);
    }
  });

  it('applies morph targets as weighted deltas before skinning', () => {
    const base = Float32Array.of(0, 0, 0, 1, 1, 1);
    const a = Float32Array.of(1, 0, 0, 0, 0, 0);
    const b = Float32Array.of(0, 2, 0, 0, 0, -1);
    const out = new Float32Array(6);
    applyMorphTargets(base, [a, null, b], [0.5, 1, 0.25], out);
    expect(Array.from(out)).toEqual([0.5, 0.5, 0, 1, 1, 0.75]);
    expect(Array.from(base)).toEqual([0, 0, 0, 1, 1, 1]);
  });
});
