// Motion paths held against a closed form: a bone turning at constant speed moves its child on a circle.
import { describe, expect, it } from 'vitest';
import { compileSkeleton } from '../src/rig/layout';
import { createSkeleton } from '../src/rig/skeleton';
import { Pose } from '../src/pose/pose';
import { clipFromCompact } from '../src/animation/compact';
import { compileClip, sampleClip } from '../src/animation/binding';
import { sampleMotionPath } from '../src/pose/motionPath';

const R = 0.7;
const layout = compileSkeleton(
  createSkeleton([
    { name: 'Root', parent: null, rest: { translation: [1, 2, 3], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    { name: 'Arm', parent: 'Root' },
    { name: 'Hand', parent: 'Arm', rest: { translation: [R, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
  ]),
);
const zq = (deg: number) => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];
// A full turn about Z in 1 s, keyed every 90° (LINEAR slerp: constant angular speed).
const spin = clipFromCompact('Spin', {
  Arm: { rotation: [0, 0.25, 0.5, 0.75, 1].map((t): [number, number[]] => [t, zq(360 * t)]) },
});
const binding = compileClip(spin, layout);
const poseAt = (time: number, pose: Pose) => {
  pose.resetToRest();
  sampleClip(binding, time, pose);
};

describe('sampleMotionPath', () => {
  const times = Float32Array.from({ length: 25 }, (_, i) => i / 24);

  it('a bone turning at constant speed moves its child head, and its own tail, on a circle', () => {
    const pose = new Pose(layout);
    const bones = [layout.indexOf('Hand'), layout.indexOf('Arm')];
    const heads = new Float32Array(3 * bones.length * times.length);
    sampleMotionPath(pose, poseAt, bones, times, heads, 'head');
    const tails = new Float32Array(3 * times.length);
    sampleMotionPath(pose, poseAt, [layout.indexOf('Arm')], times, tails, 'tail');
    times.forEach((t, i) => {
      const a = 2 * Math.PI * t;
      const expected = [1 + R * Math.cos(a), 2 + R * Math.sin(a), 3];
      for (let k = 0; k < 3; k++) {
        expect(heads[3 * i + k]).toBeCloseTo(expected[k], 5); // Hand's head
        expect(tails[3 * i + k]).toBeCloseTo(expected[k], 5); // Arm's tail
        expect(heads[3 * (times.length + i) + k]).toBeCloseTo([1, 2, 3][k], 6); // Arm's head stays at the pivot
      }
    });
  });

  it('a bone without a child has its head as tail; bad bones and a short buffer are refused', () => {
    const pose = new Pose(layout);
    const hand = layout.indexOf('Hand');
    const a = new Float32Array(3 * times.length);
    const b = new Float32Array(3 * times.length);
    sampleMotionPath(pose, poseAt, [hand], times, a, 'tail');
    sampleMotionPath(pose, poseAt, [hand], times, b, 'head');
    expect(Array.from(a)).toEqual(Array.from(b));
    expect(() => sampleMotionPath(pose, poseAt, [hand], times, new Float32Array(3))).toThrow(/75 needed/);
    expect(() => sampleMotionPath(pose, poseAt, [9], times, a)).toThrow(/no bone 9/);
  });
});
