// Interpolation against closed forms: STEP boundaries, LINEAR lerp and slerp, CUBICSPLINE Hermite.
import { describe, expect, it } from 'vitest';
import type { Interpolation, Track, TrackPath } from '../src/animation/clip.types';
import { TrackSampler } from '../src/animation/trackSampler';
import { AnimationError } from '../src/animation/errors';
import { createClip, validateTrack } from '../src/animation/clip';

function track(path: TrackPath, interpolation: Interpolation, times: number[], values: number[]): Track {
  return { target: 'Bone', path, interpolation, times: new Float32Array(times), values: new Float32Array(values) };
}

function sampleAt(t: Track, time: number): number[] {
  const sampler = new TrackSampler(t);
  const out = new Float32Array(sampler.components);
  sampler.sample(time, out, 0);
  return Array.from(out);
}

function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, digits = 5): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) expect(actual[i]).toBeCloseTo(expected[i], digits);
}

/** Unit quaternion turning by `degrees` about the (normalized) axis: closed form, no library. */
function axisAngle(axis: [number, number, number], degrees: number): number[] {
  const n = Math.hypot(...axis);
  const half = (degrees * Math.PI) / 360;
  return [...axis.map((a) => (a / n) * Math.sin(half)), Math.cos(half)];
}

/** q and −q are the same rotation: compare up to sign. */
function expectSameRotation(actual: number[], expected: number[]): void {
  const dot = actual.reduce((sum, a, i) => sum + a * expected[i], 0);
  expectClose(actual, dot < 0 ? expected.map((x) => -x) : expected);
}

describe('STEP', () => {
  const t = track('translation', 'STEP', [0, 1, 2], [0, 0, 0, 1, 2, 3, 4, 5, 6]);
  it('holds a key up to (not including) the next key time', () => {
    expect(sampleAt(t, 0)).toEqual([0, 0, 0]);
    expect(sampleAt(t, 0.999)).toEqual([0, 0, 0]);
    expect(sampleAt(t, 1)).toEqual([1, 2, 3]);
    expect(sampleAt(t, 1.5)).toEqual([1, 2, 3]);
    expect(sampleAt(t, 2)).toEqual([4, 5, 6]);
  });
  it('clamps before the first and after the last key', () => {
    expect(sampleAt(t, -3)).toEqual([0, 0, 0]);
    expect(sampleAt(t, 7)).toEqual([4, 5, 6]);
  });
});

describe('LINEAR', () => {
  it('lerps translations: (1-u)a + ub', () => {
    const t = track('translation', 'LINEAR', [1, 3], [2, 0, -4, 6, 8, 4]);
    // time 1.5 → u = 0.25
    expectClose(sampleAt(t, 1.5), [2 + 0.25 * 4, 0.25 * 8, -4 + 0.25 * 8]);
    expectClose(sampleAt(t, 0), [2, 0, -4]);
    expectClose(sampleAt(t, 9), [6, 8, 4]);
  });

  it('lerps morph weights of any count', () => {
    const t = track('weights', 'LINEAR', [0, 2], [0, 1, 0.5, 1, 0, 0.5]);
    expectClose(sampleAt(t, 0.5), [0.25, 0.75, 0.5]);
  });

  it('slerps rotations: the angle about a fixed axis grows linearly', () => {
    const axis: [number, number, number] = [1, 2, 3];
    const t = track('rotation', 'LINEAR', [0, 2], [...axisAngle(axis, 10), ...axisAngle(axis, 130)]);
    for (const time of [0.2, 0.6, 1, 1.7]) {
      // closed form: angle(u) = 10° + u · 120°
      expectSameRotation(sampleAt(t, time), axisAngle(axis, 10 + (time / 2) * 120));
    }
  });

  it('slerp keeps constant angular speed (unlike nlerp) between two different axes', () => {
    const q0 = axisAngle([1, 0, 0], 0);
    const q1 = axisAngle([0, 1, 1], 150);
    const t = track('rotation', 'LINEAR', [0, 1], [...q0, ...q1]);
    // from identity, slerp(u) = rotation by u·150° about the same axis
    expectSameRotation(sampleAt(t, 0.3), axisAngle([0, 1, 1], 45));
  });

  it('takes the short way when the stored keys are more than 180° apart', () => {
    // 170° and −170° about z: 20° apart through 180°, 340° the long way through 0°.
    const t = track('rotation', 'LINEAR', [0, 1], [...axisAngle([0, 0, 1], 170), ...axisAngle([0, 0, 1], -170)]);
    expectSameRotation(sampleAt(t, 0.5), axisAngle([0, 0, 1], 180));
    expectSameRotation(sampleAt(t, 0.25), axisAngle([0, 0, 1], 175));
  });

  it('takes the short way when the second key is stored with the opposite sign', () => {
    const negated90 = axisAngle([0, 0, 1], 90).map((x) => -x);
    const t = track('rotation', 'LINEAR', [0, 1], [0, 0, 0, 1, ...negated90]);
    const mid = sampleAt(t, 0.5);
    expectSameRotation(mid, axisAngle([0, 0, 1], 45));
    expect(Math.hypot(...mid)).toBeCloseTo(1, 6);
  });
});

describe('CUBICSPLINE', () => {
  // Per key: in-tangent a, value v, out-tangent b (glTF layout).
  it('matches the Hermite form with tangents scaled by the key interval (worked by hand)', () => {
    const a0 = [9, 9, 9],
      v0 = [0, 1, 2],
      b0 = [1, 0, -1];
    const a1 = [2, 3, 0],
      v1 = [4, -1, 0],
      b1 = [-9, -9, -9];
    const t = track('translation', 'CUBICSPLINE', [1, 3], [...a0, ...v0, ...b0, ...a1, ...v1, ...b1]);
    // time 2 → u = 1/2, dt = 2: h00 = h01 = 1/2, h10 = 1/8, h11 = -1/8
    // p = (v0 + v1)/2 + (2/8)·b0 − (2/8)·a1 = (2, 0, 1) + (0.25, 0, -0.25) − (0.5, 0.75, 0) = (1.75, −0.75, 0.75)
    expectClose(sampleAt(t, 2), [1.75, -0.75, 0.75]);
    expectClose(sampleAt(t, 1), v0);
    expectClose(sampleAt(t, 3), v1);
    expectClose(sampleAt(t, 0), v0);
    expectClose(sampleAt(t, 5), v1);
  });

  it('reproduces a cubic polynomial exactly over uneven key intervals', () => {
    // p(t) = t³ − 2t with its derivative 3t² − 2 as both tangents: Hermite is exact for cubics,
    // but only when the tangents are multiplied by each interval's length (here 1, 2 and 0.5).
    const p = (x: number) => x ** 3 - 2 * x;
    const dp = (x: number) => 3 * x * x - 2;
    const times = [0, 1, 3, 3.5];
    const t = track(
      'weights',
      'CUBICSPLINE',
      times,
      times.flatMap((x) => [dp(x), p(x), dp(x)]),
    );
    for (const time of [0.3, 1.2, 2.5, 3.25]) expectClose(sampleAt(t, time), [p(time)], 4);
  });

  it('normalizes rotations after the Hermite blend', () => {
    const q0 = [0, 0, 0, 1];
    const q1 = axisAngle([0, 0, 1], 90);
    const zero = [0, 0, 0, 0];
    const t = track('rotation', 'CUBICSPLINE', [0, 1], [...zero, ...q0, ...zero, ...zero, ...q1, ...zero]);
    for (const u of [0.25, 0.5, 0.8]) {
      // zero tangents: h00·q0 + h01·q1, then normalized; its angle about z is 2·atan2(h01 sin45°, h00 + h01 cos45°)
      const h00 = 2 * u ** 3 - 3 * u ** 2 + 1;
      const h01 = -2 * u ** 3 + 3 * u ** 2;
      const angle = (2 * Math.atan2(h01 * Math.SQRT1_2, h00 + h01 * Math.SQRT1_2) * 180) / Math.PI;
      const q = sampleAt(t, u);
      expect(Math.hypot(...q)).toBeCloseTo(1, 6);
      expectSameRotation(q, axisAngle([0, 0, 1], angle));
    }
    expectSameRotation(sampleAt(t, 0.5), axisAngle([0, 0, 1], 45));
  });
});

describe('sequential and random access', () => {
  it('agree: forward, backward and jumping samples equal fresh binary searches', () => {
    let seed = 7;
    const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
    const times: number[] = [];
    for (let k = 0, time = 0; k < 60; k++) times.push((time += 0.01 + random() * 0.2));
    const modes: Interpolation[] = ['STEP', 'LINEAR', 'CUBICSPLINE'];
    for (const mode of modes) {
      const floats = times.length * 3 * (mode === 'CUBICSPLINE' ? 3 : 1);
      const t = track(
        'translation',
        mode,
        times,
        Array.from({ length: floats }, () => random() * 10 - 5),
      );
      const sequential = new TrackSampler(t);
      const out = new Float32Array(3);
      const end = times[times.length - 1] + 0.5;
      const schedule: number[] = [];
      for (let time = -0.5; time < end; time += 0.013) schedule.push(time);
      for (let time = end; time > -0.5; time -= 0.021) schedule.push(time);
      for (let i = 0; i < 200; i++) schedule.push(random() * (end + 1) - 0.5);
      schedule.push(...times); // exactly on keys
      for (const time of schedule) {
        sequential.sample(time, out, 0);
        expect(Array.from(out)).toEqual(sampleAt(t, time));
      }
    }
  });
});

describe('validation', () => {
  const code = (f: () => unknown) => {
    try {
      f();
    } catch (e) {
      expect(e).toBeInstanceOf(AnimationError);
      return (e as AnimationError).code;
    }
    return 'no error';
  };
  it('rejects times that do not strictly increase', () => {
    expect(code(() => validateTrack(track('scale', 'LINEAR', [0, 1, 1], new Array(9).fill(1))))).toBe(
      'times-not-increasing',
    );
    expect(code(() => validateTrack(track('scale', 'LINEAR', [0, NaN], new Array(6).fill(1))))).toBe(
      'times-not-increasing',
    );
  });
  it('rejects value counts that do not fit the keys', () => {
    expect(code(() => validateTrack(track('rotation', 'LINEAR', [0, 1], new Array(7).fill(0))))).toBe(
      'bad-value-count',
    );
    expect(code(() => validateTrack(track('rotation', 'CUBICSPLINE', [0, 1], new Array(8).fill(0))))).toBe(
      'bad-value-count',
    );
    expect(code(() => validateTrack(track('weights', 'LINEAR', [0, 1], new Array(5).fill(0))))).toBe('bad-value-count');
    expect(code(() => validateTrack(track('scale', 'STEP', [], [])))).toBe('empty-track');
    expect(code(() => validateTrack(track('rotation', 'CUBICSPLINE', [0, 1], new Array(24).fill(0))))).toBe('no error');
  });
  it('names the track in the error, and createClip computes the duration', () => {
    const good = track('translation', 'LINEAR', [0, 2.5], [0, 0, 0, 1, 1, 1]);
    const bad = track('translation', 'LINEAR', [0, 1], [0, 0, 0, 1, 1, Infinity]);
    expect(createClip('c', [good]).duration).toBe(2.5);
    expect(createClip('c', [good], 4).duration).toBe(4);
    try {
      createClip('c', [good, bad]);
      expect.unreachable();
    } catch (e) {
      expect((e as AnimationError).code).toBe('bad-value');
      expect((e as AnimationError).track).toBe(1);
    }
  });
});
