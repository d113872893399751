// Chain IK (FABRIK) held against closed forms: the tip on reachable targets, the straight line out of reach,
// the even arc of an equal-bone chain (every joint bent by the same θ, chord L·sin(nθ/2)/sin(θ/2)), limits.
import { quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  compileSkeleton,
  createChain,
  createSkeleton,
  Pose,
  templateSkeleton,
  type ChainOptions,
  type SkeletonLayout,
} from '../src/index';
import { random, randomRotation } from './fixtures';

const at = (pose: Pose, bone: number) => Array.from(pose.worldViews[bone].subarray(12, 15));
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const sub = (a: ArrayLike<number>, b: ArrayLike<number>) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const angle = (a: number[], b: number[]) =>
  Math.acos(Math.min(1, (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * Math.hypot(...b))));

/** A tail of `bones` equal bones along +Y (the chain template) under a turned, scaled, placed root. */
function tail(bones = 5, seed = 1): { layout: SkeletonLayout; tip: number; length: number } {
  const chain = templateSkeleton('chain', { bones: bones + 1, length: 1.2 });
  const rand = random(seed);
  const skeleton = createSkeleton([
    {
      name: 'Hips',
      parent: null,
      rest: { translation: [0.2, 1, -0.3], rotation: randomRotation(rand), scale: [2, 2, 2] },
    },
    ...chain.bones.map((b, i) => ({
      name: b.name,
      parent: i === 0 ? 'Hips' : chain.bones[b.parent].name,
      rest: b.rest,
    })),
  ]);
  const layout = compileSkeleton(skeleton);
  return { layout, tip: layout.count - 1, length: (2 * 1.2 * bones) / (bones + 1) };
}

function randomPoint(rand: () => number, centre: ArrayLike<number>, radius: number): number[] {
  for (;;) {
    const p = [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
    const n = Math.hypot(p[0], p[1], p[2]);
    if (n <= 1) return [centre[0] + radius * p[0], centre[1] + radius * p[1], centre[2] + radius * p[2]];
  }
}

/** The joints of the chain's bones and tip, root first. */
function joints(pose: Pose, bones: Int32Array, tip: number): number[][] {
  return [...Array.from(bones, (b) => at(pose, b)), at(pose, tip)];
}

describe('chain IK', () => {
  it('puts the tip on reachable targets within 1e-5 of the chain length, from any starting pose', () => {
    const { layout, tip, length } = tail(5);
    const chain = createChain(layout, tip, 5);
    const pose = new Pose(layout);
    const root = at(pose, chain.bones[0]);
    const rand = random(2);
    let reached = 0;
    for (let k = 0; k < 300; k++) {
      const target = randomPoint(rand, root, 0.95 * length);
      if (dist(target, root) < 0.2 * length) continue;
      expect(chain.solve(pose, target)).toBe('reached');
      expect(dist(at(pose, tip), target)).toBeLessThan(1e-5 * length);
      const js = joints(pose, chain.bones, tip);
      for (let b = 0; b < 5; b++) expect(Math.abs(dist(js[b], js[b + 1]) - length / 5)).toBeLessThan(1e-5 * length);
      reached++;
    }
    expect(reached).toBeGreaterThan(200);
  });

  it('bends an equal-bone chain evenly: one bend θ at every joint, on the closed-form arc through the target', () => {
    const { layout, tip, length } = tail(5);
    const chain = createChain(layout, tip, 5);
    const pose = new Pose(layout);
    const root = at(pose, chain.bones[0]);
    const rand = random(3);
    const l = length / 5;
    for (let k = 0; k < 50; k++) {
      const target = randomPoint(rand, root, 0.9 * length);
      const d = dist(target, root);
      if (d < 0.4 * length) continue;
      chain.solve(pose, target);
      const js = joints(pose, chain.bones, tip);
      const bends = [1, 2, 3, 4].map((j) => angle(sub(js[j], js[j - 1]), sub(js[j + 1], js[j])));
      const theta = bends.reduce((a, b) => a + b) / 4;
      for (const b of bends) expect(Math.abs(b - theta)).toBeLessThan(1e-3);
      // All in one plane, bending the same way: the chord of the arc is L·sin(5θ/2)/sin(θ/2).
      expect(Math.abs((l * Math.sin((5 * theta) / 2)) / Math.sin(theta / 2) - d)).toBeLessThan(1e-4 * length);
    }
  });

  it('points the straight chain at a target out of reach', () => {
    const { layout, tip, length } = tail(4);
    const chain = createChain(layout, tip, 4);
    const pose = new Pose(layout);
    const root = at(pose, chain.bones[0]);
    const rand = random(4);
    for (let k = 0; k < 50; k++) {
      const dir = vec3.normalize(vec3.create(), [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
      const far = length * (1.01 + 2 * rand());
      expect(
        chain.solve(
          pose,
          [0, 1, 2].map((i) => root[i] + far * dir[i]),
        ),
      ).toBe('out-of-reach');
      joints(pose, chain.bones, tip).forEach((j, b) => {
        for (let i = 0; i < 3; i++) expect(Math.abs(j[i] - (root[i] + (b * length * dir[i]) / 4))).toBeLessThan(1e-5);
      });
    }
  });

  it('keeps hinge joints on their axis and within their angles, and cone joints within their cone', () => {
    const { layout, tip, length } = tail(4);
    const options: ChainOptions = {
      joints: [
        { hinge: [0, 0, 1], min: -0.3, max: 0.5 },
        { hinge: [1, 0, 0], min: 0, max: 1 },
        { cone: 0.2 },
        { hinge: [0, 0, 1], min: -1, max: -0.1 },
      ],
    };
    const chain = createChain(layout, tip, 4, options);
    const pose = new Pose(layout);
    const root = at(pose, chain.bones[0]);
    const rand = random(5);
    const rest = quat.create();
    const rel = quat.create();
    for (let k = 0; k < 500; k++) {
      chain.solve(pose, randomPoint(rand, root, 1.2 * length));
      chain.bones.forEach((bone, j) => {
        quat.conjugate(rest, layout.restRotations.subarray(4 * bone, 4 * bone + 4));
        quat.multiply(rel, rest, pose.rotations.subarray(4 * bone, 4 * bone + 4));
        const limit = options.joints![j]!;
        if (limit.hinge) {
          const axis = limit.hinge;
          const other = [0, 1, 2].filter((i) => axis[i] === 0);
          for (const i of other) expect(Math.abs(rel[i])).toBeLessThan(1e-6);
          const a = 2 * Math.atan2(rel[0] * axis[0] + rel[1] * axis[1] + rel[2] * axis[2], rel[3]);
          const wrapped = a > Math.PI ? a - 2 * Math.PI : a < -Math.PI ? a + 2 * Math.PI : a;
          expect(wrapped).toBeGreaterThanOrEqual(limit.min! - 1e-5);
          expect(wrapped).toBeLessThanOrEqual(limit.max! + 1e-5);
        } else {
          // The bone's own direction (+Y in the chain template) turned from rest by no more than the cone.
          const y = vec3.transformQuat(vec3.create(), [0, 1, 0], rel);
          expect(Math.acos(Math.min(1, y[1]))).toBeLessThanOrEqual(limit.cone! + 1e-5);
        }
      });
    }
  });

  it('reaches a target that a hinged tail can reach (all hinges on one axis, within their ranges)', () => {
    const { layout, tip, length } = tail(4);
    const hinge = { hinge: [0, 0, 1], min: -0.6, max: 0.6 };
    const chain = createChain(layout, tip, 4, { joints: [hinge, hinge, hinge, hinge] });
    const rand = random(12);
    for (let k = 0; k < 50; k++) {
      const free = new Pose(layout);
      for (const bone of chain.bones)
        free.rotations.set(quat.setAxisAngle(quat.create(), [0, 0, 1], (rand() * 2 - 1) * 0.6), 4 * bone);
      free.computeWorld();
      const target = at(free, tip);
      const pose = new Pose(layout);
      expect(chain.solve(pose, target)).toBe('reached');
      expect(dist(at(pose, tip), target)).toBeLessThan(1e-5 * length);
    }
  });

  it('never gives NaN over 10,000 random targets, near and far, and leaves the world as computeWorld would', () => {
    const { layout, tip, length } = tail(5);
    const chain = createChain(layout, tip, 5, { joints: [null, { cone: 0.5 }, null, { hinge: [1, 0, 0] }] });
    const pose = new Pose(layout);
    const root = at(pose, chain.bones[0]);
    const rand = random(6);
    let nonFinite = 0;
    for (let k = 0; k < 10000; k++) {
      chain.solve(pose, randomPoint(rand, root, 2 * length));
      for (const x of pose.rotations) if (!Number.isFinite(x)) nonFinite++;
    }
    expect(nonFinite).toBe(0);
    const solved = Array.from(pose.world);
    expect(Array.from(pose.computeWorld().world)).toEqual(solved);
  });

  it('meets bad input gracefully: a NaN target, a target at the root, a zero-length bone in the chain', () => {
    const { layout, tip } = tail(4);
    const chain = createChain(layout, tip, 4);
    const pose = new Pose(layout);
    const root = at(pose, chain.bones[0]);
    const before = Array.from(pose.rotations);
    expect(chain.solve(pose, [NaN, 0, 0])).toBe('unchanged');
    expect(Array.from(pose.rotations)).toEqual(before);
    chain.solve(pose, root);
    expect([...pose.rotations, ...pose.world].every(Number.isFinite)).toBe(true);

    // The third bone has no length (its child sits on its joint): the others still reach the target.
    const flat = compileSkeleton(
      createSkeleton(
        [0, 1, 2, 3, 4].map((i) => ({
          name: `B${i}`,
          parent: i ? `B${i - 1}` : null,
          rest: { translation: [0, i === 3 ? 0 : i ? 0.25 : 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] },
        })),
      ),
    );
    const flatChain = createChain(flat, 4, 4);
    const flatPose = new Pose(flat);
    expect(flatChain.solve(flatPose, [0.3, 0.4, 0.1])).toBe('reached');
    expect(dist(at(flatPose, 4), [0.3, 0.4, 0.1])).toBeLessThan(1e-5);
    expect([...flatPose.rotations, ...flatPose.world].every(Number.isFinite)).toBe(true);
    expect(() => createChain(flat, 4, 5)).toThrow(/fewer than 5 bones/);
  });
});
