// Key tools: simplify within a tolerance, clean, bake, snap, scale, reverse, loop-match. Held against
// closed forms (ramps, sines, constant-speed turns) and against the original clip sampled independently.
import { describe, expect, it } from 'vitest';
import {
  TrackSampler,
  bakeClip,
  cleanClip,
  createClip,
  keyedTrack,
  loopMatch,
  reverseKeys,
  scaleKeys,
  simplifyClip,
  setKeyValues,
  snapKeysToFrames,
  toGltfTrack,
  KeyEditError,
  type Clip,
  type Key,
  type Track,
} from '../src';
import { random } from './fixtures';

const FPS = 120;

function sampleTrack(track: Track, time: number): number[] {
  const sampler = new TrackSampler(track);
  const out = new Float32Array(sampler.components);
  sampler.sample(time, out, 0);
  return Array.from(out);
}

/** Degrees between two rotations, computed from the quaternions' dot product (sign-blind). */
function degreesBetween(a: readonly number[], b: readonly number[]): number {
  const dot = Math.abs(a.reduce((d, x, i) => d + x * b[i], 0)) / (Math.hypot(...a) * Math.hypot(...b));
  return (2 * Math.acos(Math.min(1, dot)) * 180) / Math.PI;
}

const distance = (a: readonly number[], b: readonly number[]) => Math.hypot(...a.map((x, i) => x - b[i]));

function track(
  target: string,
  path: Track['path'],
  times: number[],
  values: number[][],
  interpolation: Track['interpolation'] = 'LINEAR',
): Track {
  return { target, path, interpolation, times: new Float32Array(times), values: new Float32Array(values.flat()) };
}

const frames = (seconds: number, fps = FPS) => Array.from({ length: Math.round(seconds * fps) + 1 }, (_, k) => k / fps);

const turnZ = (deg: number) => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];

/** A smooth, wandering rotation: a sum of slow sines per Euler axis, a key per frame. */
function wanderingRotation(seconds: number, seed: number): Track {
  const rand = random(seed);
  const waves = Array.from({ length: 3 }, () =>
    Array.from({ length: 3 }, () => ({ a: 5 + 30 * rand(), f: 0.2 + 1.5 * rand(), p: 6 * rand() })),
  );
  const times = frames(seconds);
  const values = times.map((t) => {
    const [x, y, z] = waves.map((w) => w.reduce((s, { a, f, p }) => s + a * Math.sin(2 * Math.PI * f * t + p), 0));
    const r = (d: number) => (d * Math.PI) / 360;
    const [sx, cx, sy, cy, sz, cz] = [
      Math.sin(r(x)),
      Math.cos(r(x)),
      Math.sin(r(y)),
      Math.cos(r(y)),
      Math.sin(r(z)),
      Math.cos(r(z)),
    ];
    return [
      sx * cy * cz - cx * sy * sz,
      cx * sy * cz + sx * cy * sz,
      cx * cy * sz - sx * sy * cz,
      cx * cy * cz + sx * sy * sz,
    ];
  });
  return track('Arm', 'rotation', times, values);
}

describe('simplifyClip', () => {
  it('reduces a linear ramp to its two end keys, with no error', () => {
    const times = frames(2);
    const clip = createClip('Ramp', [
      track(
        'Hip',
        'translation',
        times,
        times.map((t) => [t, 2 * t, -t]),
      ),
    ]);
    const result = simplifyClip(clip, { tolerance: { translation: 1e-4 } });
    expect(result.originalKeys).toBe(241);
    expect(result.keys).toBe(2);
    expect(Array.from(result.clip.tracks[0].times)).toEqual([0, 2]);
    expect(result.maxError.translation).toBeLessThan(1e-5);
    expect(result.clip.duration).toBe(clip.duration);
  });

  it('reduces a constant-speed turn to its two end keys (slerp is exact on it)', () => {
    const times = frames(1);
    const clip = createClip('Turn', [
      track(
        'Arm',
        'rotation',
        times,
        times.map((t) => turnZ(90 * t)),
      ),
    ]);
    const result = simplifyClip(clip, { tolerance: { rotation: 0.01 } });
    expect(result.keys).toBe(2);
    expect(degreesBetween(sampleTrack(result.clip.tracks[0], 0.5), turnZ(45))).toBeLessThan(0.01);
  });

  it('keeps a sine within the tolerance at every frame and between frames, and keeps its peaks', () => {
    const times = frames(2);
    const clip = createClip('Sine', [
      track(
        'Hip',
        'translation',
        times,
        times.map((t) => [Math.sin(Math.PI * t), 0, 0]),
      ),
    ]);
    const tolerance = 0.002;
    const result = simplifyClip(clip, { tolerance: { translation: tolerance } });
    const simplified = result.clip.tracks[0];
    // Chords of a unit sine over h seconds deviate by up to h²π²/8: no fit within the tolerance has fewer
    // than 2 / h segments; RDP is not optimal, but close.
    const fewest = Math.ceil(2 / Math.sqrt((8 * tolerance) / Math.PI ** 2)) + 1;
    expect(result.keys).toBeGreaterThanOrEqual(fewest);
    expect(result.keys).toBeLessThan(1.3 * fewest);
    let worst = 0;
    for (let s = 0; s <= 2000; s++) {
      const t = s / 1000;
      worst = Math.max(worst, distance(sampleTrack(simplified, t), sampleTrack(clip.tracks[0], t)));
    }
    expect(worst).toBeLessThanOrEqual(tolerance * (1 + 1e-4));
    expect(result.maxError.translation).toBeCloseTo(worst, 5);
    // The peak (1 at 0.5 s) and the trough (−1 at 1.5 s) are keys of the simplified track.
    expect(Array.from(simplified.times)).toEqual(expect.arrayContaining([0.5, 1.5].map(Math.fround)));
  });

  it('keeps a wandering rotation within the tolerance in degrees at every frame, on one hemisphere', () => {
    const original = wanderingRotation(4, 7);
    // Flip every third key to the other hemisphere: the same rotations, which slerp plays the same.
    const flipped = new Float32Array(original.values);
    for (let k = 0; k < original.times.length; k += 3) for (let c = 0; c < 4; c++) flipped[4 * k + c] *= -1;
    const clip = createClip('Wander', [{ ...original, values: flipped }]);
    const result = simplifyClip(clip, { tolerance: { rotation: 0.5 } });
    const simplified = result.clip.tracks[0];
    expect(result.keys / result.originalKeys).toBeLessThan(0.25);
    let worst = 0;
    for (const t of frames(4))
      worst = Math.max(worst, degreesBetween(sampleTrack(simplified, t), sampleTrack(original, t)));
    expect(worst).toBeLessThanOrEqual(0.5 + 1e-3);
    expect(result.maxError.rotation).toBeCloseTo(worst, 2);
    const v = simplified.values;
    for (let k = 1; k < simplified.times.length; k++) {
      const dot =
        v[4 * k - 4] * v[4 * k] +
        v[4 * k - 3] * v[4 * k + 1] +
        v[4 * k - 2] * v[4 * k + 2] +
        v[4 * k - 1] * v[4 * k + 3];
      expect(dot).toBeGreaterThan(0);
    }
  });

  it('never changes what a STEP track plays: only repeated keys go', () => {
    const times = [0, 0.5, 1, 1.5, 2, 2.5];
    const values = [[0], [0], [1], [1], [1], [2]];
    const clip = createClip('Step', [track('Face', 'weights', times, values, 'STEP')]);
    const result = simplifyClip(clip, { tolerance: { weights: 10 } });
    expect(Array.from(result.clip.tracks[0].times)).toEqual([0, 1, 2.5]);
    for (let s = 0; s <= 300; s++)
      expect(sampleTrack(result.clip.tracks[0], s / 100)).toEqual(sampleTrack(clip.tracks[0], s / 100));
  });

  it('simplifies a CUBICSPLINE track keeping its tangents, within the tolerance at keys and half-way', () => {
    // sin(πt) with its exact derivative as tangents: a cubic Hermite spline close to the sine.
    const times = frames(2, 30);
    const values = times.map((t) =>
      [[Math.PI * Math.cos(Math.PI * t)], [Math.sin(Math.PI * t)], [Math.PI * Math.cos(Math.PI * t)]].flat(),
    );
    const original = track('Face', 'weights', times, values, 'CUBICSPLINE');
    const clip = createClip('Cubic', [original]);
    const tolerance = 1e-3;
    const result = simplifyClip(clip, { tolerance: { weights: tolerance } });
    const simplified = result.clip.tracks[0];
    expect(simplified.interpolation).toBe('CUBICSPLINE');
    expect(result.keys).toBeLessThan(20);
    let worst = 0;
    for (let s = 0; s <= 2000; s++) {
      const t = s / 1000;
      worst = Math.max(worst, Math.abs(sampleTrack(simplified, t)[0] - sampleTrack(original, t)[0]));
    }
    expect(worst).toBeLessThanOrEqual(tolerance * 1.01);
  });

  it('returns the same clip when no key can go, and refuses a negative tolerance', () => {
    const clip = createClip('Two', [
      track(
        'Hip',
        'translation',
        [0, 1],
        [
          [0, 0, 0],
          [1, 0, 0],
        ],
      ),
    ]);
    expect(simplifyClip(clip).clip).toBe(clip);
    expect(() => simplifyClip(clip, { tolerance: { rotation: -1 } })).toThrow(KeyEditError);
  });

  it('leaves bones outside `targets` alone', () => {
    const times = frames(1);
    const ramp = times.map((t) => [t, 0, 0]);
    const clip = createClip('Two bones', [
      track('A', 'translation', times, ramp),
      track('B', 'translation', times, ramp),
    ]);
    const result = simplifyClip(clip, { targets: new Set(['A']) });
    expect(result.clip.tracks.map((t) => t.times.length)).toEqual([2, times.length]);
    expect(result.clip.tracks[1]).toBe(clip.tracks[1]);
  });
});

describe('cleanClip', () => {
  it('removes the keys that lie on their neighbours’ interpolation, and only those', () => {
    const clip = createClip('Clean', [
      track(
        'Hip',
        'translation',
        [0, 1, 2, 3],
        [
          [0, 0, 0],
          [1, 0, 0],
          [2, 0, 0],
          [0, 0, 0],
        ],
      ),
      track('Arm', 'rotation', [0, 1, 2], [turnZ(0), turnZ(30), turnZ(60)]),
    ]);
    const cleaned = cleanClip(clip);
    expect(Array.from(cleaned.tracks[0].times)).toEqual([0, 2, 3]);
    expect(Array.from(cleaned.tracks[1].times)).toEqual([0, 2]);
    expect(cleanClip(cleaned)).toBe(cleaned);
  });
});

describe('bakeClip', () => {
  it('keys every frame of the range from the sampler, keeping the keys outside it', () => {
    const clip = createClip('Bake', [
      track(
        'Hip',
        'translation',
        [0, 1, 3],
        [
          [0, 0, 0],
          [1, 0, 0],
          [5, 0, 0],
        ],
      ),
    ]);
    const baked = bakeClip(clip, {
      start: 0.5,
      end: 2,
      fps: 10,
      sampler: (target, path, t) => (target === 'Hip' && path === 'translation' ? [Math.sin(t), t, 0] : null),
    });
    const keys = keyedTrack(baked.tracks[0]).keys;
    expect(keys.map((k) => k.time)).toEqual([0, ...Array.from({ length: 16 }, (_, i) => Math.fround((5 + i) / 10)), 3]);
    for (const key of keys.slice(1, -1)) {
      expect(key.value[0]).toBeCloseTo(Math.sin(key.time), 6);
      expect(key.value[1]).toBeCloseTo(key.time, 6);
      expect(key.interpolation).toBe('linear');
    }
    expect(keys[keys.length - 1].value).toEqual([5, 0, 0]);
  });

  it('with the clip as its own sampler, turns bezier keys into frame keys that play the same at frames', () => {
    const keyed = {
      target: 'Hip',
      path: 'translation' as const,
      keys: [
        { time: 0, value: [0, 0, 0], interpolation: 'bezier', inHandle: null, outHandle: [1, 0, 0] },
        { time: 1, value: [1, 1, 0], interpolation: 'bezier', inHandle: [1, 1, 0], outHandle: null },
      ] satisfies Key[],
    };
    const clip = createClip('Curve', [toGltfTrack(keyed)]);
    const baked = bakeClip(clip, { start: 0, end: 1, fps: 24 });
    expect(baked.tracks[0].interpolation).toBe('LINEAR');
    expect(baked.tracks[0].times.length).toBe(25);
    for (let f = 0; f <= 24; f++) {
      const a = sampleTrack(baked.tracks[0], f / 24),
        b = sampleTrack(clip.tracks[0], f / 24);
      a.forEach((x, i) => expect(x).toBeCloseTo(b[i], 6));
    }
    // A second bake finds nothing to change.
    expect(bakeClip(baked, { start: 0, end: 1, fps: 24 })).toBe(baked);
  });

  it('refuses a frame rate of 0 and a range that runs backwards', () => {
    const clip = createClip('C', [
      track(
        'Hip',
        'translation',
        [0, 1],
        [
          [0, 0, 0],
          [1, 0, 0],
        ],
      ),
    ]);
    expect(() => bakeClip(clip, { start: 0, end: 1, fps: 0 })).toThrow(KeyEditError);
    expect(() => bakeClip(clip, { start: 1, end: 0, fps: 24 })).toThrow(KeyEditError);
  });
});

describe('snapKeysToFrames', () => {
  it('moves keys to the nearest frame; keys meeting on one frame keep the nearest', () => {
    const clip = createClip('Snap', [
      track(
        'Hip',
        'translation',
        [0.01, 0.49, 0.51, 1.02],
        [
          [0, 0, 0],
          [1, 0, 0],
          [2, 0, 0],
          [3, 0, 0],
        ],
      ),
    ]);
    const snapped = snapKeysToFrames(clip, 24);
    expect(Array.from(snapped.tracks[0].times)).toEqual([0, 0.5, 1].map(Math.fround));
    // 0.49 and 0.51 both round to frame 12 (0.5 s); 0.49 is 0.01 away, 0.51 too: the first found stays.
    expect(keyedTrack(snapped.tracks[0]).keys.map((k) => k.value[0])).toEqual([0, 1, 3]);
    expect(snapKeysToFrames(snapped, 24)).toBe(snapped);
  });
});

describe('scaleKeys', () => {
  const bezier = (): Clip =>
    createClip('Bez', [
      toGltfTrack({
        target: 'Hip',
        path: 'translation',
        keys: [
          { time: 0.5, value: [0, 0, 0], interpolation: 'bezier', inHandle: null, outHandle: [2, 0, 0] },
          { time: 1, value: [1, 3, 0], interpolation: 'linear', inHandle: [0, 3, 0], outHandle: null },
          { time: 2, value: [0, 0, 1], interpolation: 'linear', inHandle: null, outHandle: null },
        ],
      }),
    ]);

  it('stretches the curve in time around the pivot: the scaled clip at p + s(t − p) plays the original at t', () => {
    const clip = bezier();
    const scaled = scaleKeys(clip, 2, 0.5);
    expect(Array.from(scaled.tracks[0].times)).toEqual([0.5, 1.5, 3.5]);
    expect(scaled.duration).toBe(3.5);
    for (let s = 0; s <= 100; s++) {
      const t = 0.5 + (s / 100) * 1.5;
      const a = sampleTrack(scaled.tracks[0], 0.5 + 2 * (t - 0.5)),
        b = sampleTrack(clip.tracks[0], t);
      a.forEach((x, i) => expect(x).toBeCloseTo(b[i], 5));
    }
    expect(scaleKeys(clip, 1, 0)).toBe(clip);
  });

  it('refuses to move keys before 0 s, and a factor that is not > 0', () => {
    expect(() => scaleKeys(bezier(), 2, 1.5)).toThrow(expect.objectContaining({ code: 'negative-time' }));
    expect(() => scaleKeys(bezier(), 0, 1)).toThrow(KeyEditError);
  });
});

describe('reverseKeys', () => {
  const mixed = (): Clip =>
    createClip('Mixed', [
      toGltfTrack({
        target: 'Hip',
        path: 'translation',
        keys: [
          { time: 0, value: [0, 0, 0], interpolation: 'bezier', inHandle: null, outHandle: [0.2, 1, 0] },
          { time: 1, value: [1, 0, 0], interpolation: 'linear', inHandle: [0.5, -1, 0], outHandle: null },
          { time: 1.5, value: [1, 2, 0], interpolation: 'linear', inHandle: null, outHandle: null },
        ],
      }),
      wanderingRotation(1.5, 3),
    ]);

  it('plays the clip backwards: reversed at T − t equals the original at t', () => {
    const clip = mixed();
    const reversed = reverseKeys(clip);
    expect(reversed.duration).toBe(clip.duration);
    for (let s = 0; s <= 150; s++) {
      const t = s / 100;
      const a = sampleTrack(reversed.tracks[0], 1.5 - t),
        b = sampleTrack(clip.tracks[0], t);
      a.forEach((x, i) => expect(x).toBeCloseTo(b[i], 5));
      expect(degreesBetween(sampleTrack(reversed.tracks[1], 1.5 - t), sampleTrack(clip.tracks[1], t))).toBeLessThan(
        1e-3,
      );
    }
  });

  it('twice is the identity', () => {
    const clip = mixed();
    const twice = reverseKeys(reverseKeys(clip));
    clip.tracks.forEach((track, i) => {
      expect(twice.tracks[i].interpolation).toBe(track.interpolation);
      Array.from(twice.tracks[i].times).forEach((t, k) => expect(t).toBeCloseTo(track.times[k], 6));
      Array.from(twice.tracks[i].values).forEach((v, k) => expect(v).toBeCloseTo(track.values[k], 6));
    });
  });
});

describe('loopMatch', () => {
  it('gives the last key of every track the value of its first (a rotation in the hemisphere of the key before)', () => {
    const q = turnZ(10);
    const clip = createClip('Loop', [
      track(
        'Hip',
        'translation',
        [0, 1, 2],
        [
          [0, 1, 0],
          [1, 0, 0],
          [0.2, 0.9, 0],
        ],
      ),
      track('Arm', 'rotation', [0, 1, 2], [q, turnZ(200).map((x) => -x), turnZ(40)]),
    ]);
    const matched = loopMatch(clip);
    expect(sampleTrack(matched.tracks[0], 2)).toEqual(sampleTrack(matched.tracks[0], 0));
    const v = matched.tracks[1].values;
    expect(degreesBetween(Array.from(v.subarray(8, 12)), q)).toBeLessThan(1e-4);
    expect(v[4] * v[8] + v[5] * v[9] + v[6] * v[10] + v[7] * v[11]).toBeGreaterThan(0);
    expect(loopMatch(matched)).toBe(matched);
  });
});

describe('setKeyValues', () => {
  it('sets a key’s value and moves its bezier handles with it; a bad reference throws', () => {
    const clip = createClip('Set', [
      toGltfTrack({
        target: 'Hip',
        path: 'translation',
        keys: [
          { time: 0, value: [0, 0, 0], interpolation: 'bezier', inHandle: null, outHandle: [0.3, 0, 0] },
          { time: 1, value: [1, 0, 0], interpolation: 'bezier', inHandle: [0.7, 0.5, 0], outHandle: null },
        ],
      }),
    ]);
    const next = setKeyValues(clip, [{ ref: { track: 0, key: 1 }, value: [1, 2, 0] }]);
    const key = keyedTrack(next.tracks[0]).keys[1];
    expect(key.value).toEqual([1, 2, 0]);
    expect(key.inHandle?.map((x) => Math.fround(x))).toEqual([0.7, 2.5, 0].map(Math.fround));
    expect(sampleTrack(next.tracks[0], 1)).toEqual([1, 2, 0]);
    expect(() => setKeyValues(clip, [{ ref: { track: 0, key: 5 }, value: [0, 0, 0] }])).toThrow(KeyEditError);
  });
});
