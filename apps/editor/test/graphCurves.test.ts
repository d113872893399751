import { describe, expect, it } from 'vitest';
import { createClip } from '@bonework/skeleton';
import { channelCurves, continuousEuler, keyValueWith } from '../src/timeline/graphCurves';
import { eulerDegreesToQuat } from '../src/model/euler';

const turnZ = (deg: number) => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];

describe('graph curves', () => {
  it('draws a turn past ±180° as one continuous Euler line, and keys where the keys are', () => {
    // 0° → 350° about Z in 10° keys: quatToEulerDegrees alone would jump from 180 to −180.
    const times = Array.from({ length: 36 }, (_, k) => k / 10);
    const clip = createClip('Spin', [
      {
        target: 'Head',
        path: 'rotation',
        interpolation: 'LINEAR',
        times: Float32Array.from(times),
        values: Float32Array.from(times.flatMap((t) => turnZ(100 * t))),
      },
    ]);
    const curves = channelCurves(clip, new Set(['Head']), 24);
    expect(curves.map((c) => c.label)).toEqual(['Head rotation X', 'Head rotation Y', 'Head rotation Z']);
    const z = curves[2];
    for (let i = 1; i < z.samples.length; i++) {
      expect(z.samples[i].value - z.samples[i - 1].value).toBeGreaterThanOrEqual(-1e-6);
      expect(z.samples[i].value - z.samples[i - 1].value).toBeLessThan(10);
    }
    expect(z.samples[z.samples.length - 1].value).toBeCloseTo(350, 3);
    expect(z.keys.map((k) => k.value)).toEqual(times.map((t) => expect.closeTo(100 * t, 3)));
    expect(curves[0].samples.every((p) => Math.abs(p.value) < 1e-3)).toBe(true);
  });

  it('of the two Euler triples of a rotation, shows the one next to the previous sample', () => {
    const near: [number, number, number] = [170, 10, 0];
    const q = eulerDegreesToQuat([178, 12, 3]);
    const e = continuousEuler(q, near);
    e.forEach((x, i) => expect(x).toBeCloseTo([178, 12, 3][i], 3));
    const across = continuousEuler(eulerDegreesToQuat([-178, 12, 3]), near);
    expect(across[0]).toBeCloseTo(182, 3); // −178 + 360: no jump across ±180
  });

  it('writes an edited Euler angle back as the quaternion of the shown angles, in the key’s hemisphere', () => {
    const current = turnZ(170).map((x) => -x);
    const value = keyValueWith('rotation', current, [0, 0, 170], 2, 200);
    const expected = turnZ(200);
    const dot = value.reduce((d, x, i) => d + x * expected[i], 0);
    expect(Math.abs(dot)).toBeCloseTo(1, 6);
    expect(value.reduce((d, x, i) => d + x * current[i], 0)).toBeGreaterThan(0);
    expect(keyValueWith('translation', [1, 2, 3], [1, 2, 3], 1, 5)).toEqual([1, 5, 3]);
  });
});
