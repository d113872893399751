import { describe, expect, it } from 'vitest';
import { createClip } from '@bonework/skeleton';
import { channelCurves } from '../src/timeline/graphCurves';
import { IDENTITY, fromShown, normalizeCurve, normalizerOf, toShown } from '../src/timeline/graphNormalize';

// A location X from 2 to 10 and back (range 8) beside a scale that never moves (flat at 1.5).
const clip = createClip('Bob', [
  {
    target: 'Hips',
    path: 'translation',
    interpolation: 'LINEAR',
    times: Float32Array.from([0, 0.5, 1]),
    values: Float32Array.from([2, 0, 0, 10, 0, 0, 2, 0, 0]),
  },
  {
    target: 'Hips',
    path: 'scale',
    interpolation: 'LINEAR',
    times: Float32Array.from([0, 1]),
    values: Float32Array.from([1.5, 1.5, 1.5, 1.5, 1.5, 1.5]),
  },
]);

describe('graph editor: normalized view', () => {
  const curves = channelCurves(clip, new Set(['Hips']), 24);
  const x = curves.find((c) => c.label === 'Hips location X')!;

  it('draws a curve scaled so that its lowest value is −1 and its highest +1 (closed form (v − 6) / 4)', () => {
    const n = normalizerOf(x.samples);
    const drawn = normalizeCurve(x, n);
    expect(Math.min(...drawn.samples.map((p) => p.value))).toBe(-1);
    expect(Math.max(...drawn.samples.map((p) => p.value))).toBe(1);
    drawn.samples.forEach((p, i) => expect(p.value).toBeCloseTo((x.samples[i].value - 6) / 4, 12));
    expect(drawn.keys.map((k) => k.value)).toEqual([-1, 1, -1]);
    expect(drawn.keys.map((k) => k.time)).toEqual(x.keys.map((k) => k.time));
  });

  it('maps a drag in the view back to the curve units: a move of 0.5 there is 2 units here', () => {
    const n = normalizerOf(x.samples);
    expect(fromShown(n, toShown(n, 10) - 0.5)).toBeCloseTo(8, 12);
    for (const v of [-3, 2, 7.25]) expect(fromShown(n, toShown(n, v))).toBeCloseTo(v, 12);
  });

  it('draws a flat curve at 0, unscaled, and leaves curves alone when off', () => {
    const flat = curves.find((c) => c.label === 'Hips scale X')!;
    const n = normalizerOf(flat.samples);
    expect(n.scale).toBe(1);
    expect(normalizeCurve(flat, n).samples.every((p) => p.value === 0)).toBe(true);
    expect(normalizeCurve(x, IDENTITY)).toBe(x);
    expect(normalizerOf([])).toBe(IDENTITY);
  });
});
