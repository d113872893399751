// Two-bone IK held against closed forms: the tip on the target, the bone lengths kept, the middle joint in
// the plane of root, target and pole on the pole's side, the straight chain for targets out of reach.
import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  compileSkeleton,
  createSkeleton,
  createTwoBoneChain,
  Pose,
  templateSkeleton,
  type SkeletonLayout,
  type Transform,
} from '../src/index';
import { random, randomRotation } from './fixtures';

const at = (pose: Pose, bone: number) => Array.from(pose.worldViews[bone].subarray(12, 15));
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const sub = (a: ArrayLike<number>, b: ArrayLike<number>) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: ArrayLike<number>, b: ArrayLike<number>) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const unit = (a: ArrayLike<number>) => {
  const n = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / n, a[1] / n, a[2] / n];
};

/** A limb under a turned, scaled root and shoulder, bent at rest by random rest rotations, with a finger. */
function limb(seed: number): { layout: SkeletonLayout; hand: number; l1: number; l2: number } {
  const rand = random(seed);
  const rest = (translation: number[], rotation = randomRotation(rand, 0.6)): Transform => ({
    translation: translation as Transform['translation'],
    rotation,
    scale: [1, 1, 1],
  });
  const skeleton = createSkeleton([
    { name: 'Root', parent: null, rest: { ...rest([0.3, 1.2, -0.2], randomRotation(rand)), scale: [1.3, 1.3, 1.3] } },
    { name: 'Shoulder', parent: 'Root', rest: rest([0.1, 0.2, 0]) },
    { name: 'Upper', parent: 'Shoulder', rest: rest([0.1, 0, 0]) },
    { name: 'Lower', parent: 'Upper', rest: rest([0.3, 0.02, 0]) },
    { name: 'Hand', parent: 'Lower', rest: rest([0.25, 0, 0.01]) },
    { name: 'Finger', parent: 'Hand', rest: rest([0.05, 0, 0]) },
  ]);
  const layout = compileSkeleton(skeleton);
  return { layout, hand: layout.indexOf('Hand'), l1: 1.3 * Math.hypot(0.3, 0.02), l2: 1.3 * Math.hypot(0.25, 0.01) };
}

function randomPoint(rand: () => number, centre: ArrayLike<number>, radius: number): number[] {
  for (;;) {
    const p = [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
    const n = Math.hypot(p[0], p[1], p[2]);
    if (n <= 1 && n > 0.05) return [centre[0] + radius * p[0], centre[1] + radius * p[1], centre[2] + radius * p[2]];
  }
}

describe('two-bone IK', () => {
  it('puts the tip on every reachable target, keeps both bone lengths, and bends toward the pole', () => {
    const { layout, hand, l1, l2 } = limb(1);
    const chain = createTwoBoneChain(layout, hand);
    const pose = new Pose(layout);
    const rand = random(2);
    const full = l1 + l2;
    const root = at(pose, chain.upper);
    for (let k = 0; k < 500; k++) {
      const target = randomPoint(rand, root, full);
      const d = dist(target, root);
      if (d < Math.abs(l1 - l2) + 0.01 * full || d > (1 - chain.softness) * full) continue;
      const pole = randomPoint(rand, root, 2 * full);
      expect(chain.solve(pose, target, pole)).toBe('reached');
      const elbow = at(pose, chain.lower);
      const tip = at(pose, hand);
      expect(dist(tip, target)).toBeLessThan(1e-5 * full);
      expect(Math.abs(dist(elbow, root) - l1)).toBeLessThan(1e-5 * full);
      expect(Math.abs(dist(tip, elbow) - l2)).toBeLessThan(1e-5 * full);
      // The elbow lies in the plane of root, target and pole, on the pole's side of the root→target line.
      const axis = unit(sub(target, root));
      const toPole = sub(pole, root);
      const poleSide = unit(
        sub(
          toPole,
          axis.map((x) => x * dot(toPole, axis)),
        ),
      );
      const plane = cross(axis, poleSide);
      const toElbow = sub(elbow, root);
      expect(Math.abs(dot(toElbow, plane))).toBeLessThan(1e-5 * full);
      expect(dot(toElbow, poleSide)).toBeGreaterThan(0);
      // The lengths and the plane fix the elbow: its height over the line is the law of cosines' own.
      const along = (l1 * l1 - l2 * l2 + d * d) / (2 * d);
      expect(Math.abs(dot(toElbow, poleSide) - Math.sqrt(l1 * l1 - along * along))).toBeLessThan(1e-5 * full);
    }
  });

  it('points the straight chain at a target out of reach', () => {
    const { layout, hand, l1, l2 } = limb(3);
    const chain = createTwoBoneChain(layout, hand, { softness: 0 });
    const pose = new Pose(layout);
    const root = at(pose, chain.upper);
    const rand = random(4);
    for (let k = 0; k < 50; k++) {
      const dir = unit([rand() - 0.5, rand() - 0.5, rand() - 0.5]);
      const far = (l1 + l2) * (1.01 + 3 * rand());
      const target = root.map((x, i) => x + dir[i] * far);
      expect(chain.solve(pose, target, [0, 10, 0])).toBe('out-of-reach');
      const elbow = at(pose, chain.lower);
      const tip = at(pose, hand);
      for (let i = 0; i < 3; i++) {
        expect(Math.abs(elbow[i] - (root[i] + dir[i] * l1))).toBeLessThan(1e-5 * (l1 + l2));
        expect(Math.abs(tip[i] - (root[i] + dir[i] * (l1 + l2)))).toBeLessThan(1e-5 * (l1 + l2));
      }
    }
  });

  it('eases into full extension: the elbow never moves much faster than the target (no pop)', () => {
    const { layout, hand, l1, l2 } = limb(5);
    const full = l1 + l2;
    const speeds = (softness: number) => {
      const chain = createTwoBoneChain(layout, hand, { softness });
      const pose = new Pose(layout);
      const root = at(pose, chain.upper);
      const dir = [0.6, 0.0, 0.8];
      const pole = [root[0], root[1] + 1, root[2]];
      let worst = 0;
      let previous: number[] | null = null;
      let previousReach = 0;
      const step = 1e-4 * full;
      for (let d = 0.9 * full; d < 1.1 * full; d += step) {
        chain.solve(
          pose,
          root.map((x, i) => x + dir[i] * d),
          pole,
        );
        const elbow = at(pose, chain.lower);
        const reach = dist(at(pose, hand), root);
        if (previous) {
          worst = Math.max(worst, dist(elbow, previous) / step);
          expect(reach).toBeGreaterThanOrEqual(previousReach - 1e-6 * full);
        }
        previous = elbow;
        previousReach = reach;
      }
      return worst;
    };
    // Bounded with the soft zone; the hard clamp makes the elbow race (∞ speed at full reach).
    expect(speeds(0.01)).toBeLessThan(5);
    expect(speeds(0)).toBeGreaterThan(10);
  });

  it('never gives NaN and never flips the elbow between neighbouring targets (10,000 random targets)', () => {
    const { layout, hand, l1, l2 } = limb(6);
    const full = l1 + l2;
    const chain = createTwoBoneChain(layout, hand);
    const pose = new Pose(layout);
    const root = at(pose, chain.upper);
    const pole = [root[0] + 0.2, root[1] + 0.5, root[2] - 1];
    const rand = random(7);
    let compared = 0;
    let nonFinite = 0;
    let flips = 0;
    for (let k = 0; k < 10000; k++) {
      const target = randomPoint(rand, root, 1.5 * full);
      const step = unit([rand() - 0.5, rand() - 0.5, rand() - 0.5]).map((x) => x * 1e-3);
      chain.solve(pose, target, pole);
      for (const x of pose.rotations) if (!Number.isFinite(x)) nonFinite++;
      const elbow = at(pose, chain.lower);
      chain.solve(
        pose,
        target.map((x, i) => x + step[i]),
        pole,
      );
      const next = at(pose, chain.lower);
      // Only on the root→pole line itself does the pole choose no side; 2° away the elbow turns smoothly.
      const axis = unit(sub(target, root));
      const toPole = unit(sub(pole, root));
      if (Math.abs(dot(axis, toPole)) > Math.cos((2 * Math.PI) / 180)) continue;
      compared++;
      if (!(dist(elbow, next) < 0.05 * full)) flips++;
    }
    expect(nonFinite).toBe(0);
    expect(flips).toBe(0);
    expect(compared).toBeGreaterThan(9900);
  });

  it('without a pole bends the way the rest pose bends, turned about the root→target axis by the pole angle', () => {
    const { layout, hand, l1, l2 } = limb(8);
    const chain = createTwoBoneChain(layout, hand);
    const pose = new Pose(layout);
    const root = at(pose, chain.upper);
    // At rest the solve with the rest tip as the target changes nothing.
    const restTip = at(pose, hand);
    const restElbow = at(pose, chain.lower);
    expect(chain.solve(pose, restTip)).toBe('reached');
    expect(dist(at(pose, chain.lower), restElbow)).toBeLessThan(1e-5 * (l1 + l2));
    // A quarter turn of pole angle moves the elbow a quarter turn about the root→tip axis.
    chain.solve(pose, restTip, null, Math.PI / 2);
    const axis = unit(sub(restTip, root));
    const before = sub(restElbow, root);
    const after = sub(at(pose, chain.lower), root);
    const expected = cross(axis, before);
    for (let i = 0; i < 3; i++)
      expect(Math.abs(after[i] - (dot(before, axis) * axis[i] + expected[i]))).toBeLessThan(1e-5 * (l1 + l2));
  });

  it('gives the same rotations whatever the pose held before (path-independent), and a world as computeWorld', () => {
    const { layout, hand } = limb(9);
    const chain = createTwoBoneChain(layout, hand);
    const a = new Pose(layout);
    const b = new Pose(layout);
    const rand = random(10);
    for (let i = 0; i < layout.count; i++) b.rotations.set(randomRotation(rand), 4 * i);
    b.rotations.set(layout.restRotations.subarray(0, 8), 0); // same parents above the chain
    b.computeWorld();
    const target = [0.5, 1.0, 0.1];
    chain.solve(a, target, [0, 2, -1]);
    chain.solve(b, target, [0, 2, -1]);
    for (const bone of [chain.upper, chain.lower]) {
      const qa = a.rotations.subarray(4 * bone, 4 * bone + 4);
      const qb = b.rotations.subarray(4 * bone, 4 * bone + 4);
      expect(Math.abs(Math.abs(qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3]) - 1)).toBeLessThan(1e-6);
    }
    const solved = Float32Array.from(a.world);
    a.computeWorld();
    expect(Array.from(solved)).toEqual(Array.from(a.world));
  });

  it('bends a straight template arm toward the pole without twisting it (the pole sets the bend, not a roll)', () => {
    const layout = compileSkeleton(templateSkeleton('humanoid'));
    const hand = layout.indexOf('Hand.L');
    const chain = createTwoBoneChain(layout, hand);
    const pose = new Pose(layout);
    const root = at(pose, chain.upper);
    const restTip = at(pose, hand);
    // Target straight in from the rest tip, pole behind: a pure bend about the vertical, no twist about X.
    const target = [root[0] + 0.7 * (restTip[0] - root[0]), root[1], root[2]];
    expect(chain.solve(pose, target, [root[0] + 0.2, root[1], root[2] - 1])).toBe('reached');
    expect(at(pose, chain.lower)[2]).toBeLessThan(root[2] - 0.01);
    const q = pose.rotations.subarray(4 * chain.upper, 4 * chain.upper + 4);
    expect(Math.abs(q[0])).toBeLessThan(1e-6);
    expect(Math.abs(q[2])).toBeLessThan(1e-6);
  });

  it('meets bad input gracefully: NaN target, target at the root, degenerate or NaN pole, zero-length bone', () => {
    const { layout, hand } = limb(11);
    const chain = createTwoBoneChain(layout, hand);
    const pose = new Pose(layout);
    const root = at(pose, chain.upper);
    const before = Float32Array.from(pose.rotations);
    expect(chain.solve(pose, [NaN, 0, 0])).toBe('unchanged');
    expect(chain.solve(pose, [0, 0, 0], null, NaN)).toBe('unchanged');
    expect(Array.from(pose.rotations)).toEqual(Array.from(before));
    const finite = () => [...pose.rotations, ...pose.world].every(Number.isFinite);
    chain.solve(pose, root);
    expect(finite()).toBe(true);
    // A NaN pole, a pole at the root and a pole on the root→target line all fall back to the rest bend.
    const target = root.map((x, i) => x + [0.1, 0.2, 0.3][i]);
    chain.solve(pose, target);
    const noPole = Array.from(pose.rotations);
    for (const pole of [[NaN, 1, 0], root, root.map((x, i) => x + 2 * [0.1, 0.2, 0.3][i])]) {
      chain.solve(pose, target, pole);
      expect(finite()).toBe(true);
      expect(Array.from(pose.rotations)).toEqual(noPole);
    }
    // A zero-length forearm: the upper arm points straight at the target.
    const flat = compileSkeleton(
      createSkeleton([
        { name: 'Upper', parent: null },
        {
          name: 'Lower',
          parent: 'Upper',
          rest: { translation: [0.3, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] },
        },
        { name: 'Hand', parent: 'Lower' },
      ]),
    );
    const flatPose = new Pose(flat);
    const flatChain = createTwoBoneChain(flat, 2);
    expect(flatChain.solve(flatPose, [0, 1, 0])).toBe('out-of-reach');
    expect([...flatPose.rotations, ...flatPose.world].every(Number.isFinite)).toBe(true);
    const elbow = at(flatPose, 1);
    expect(vec3.distance(elbow, [0, 0.3, 0])).toBeLessThan(1e-6);
  });
});
