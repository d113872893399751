// Clip JSON: versioned, round trips to an identical clip, and malformed files name the field.
import { describe, expect, it } from 'vitest';
import { clipFromCompact } from '../src/animation/compact';
import { clipFromJson, clipToJson, parseClip, stringifyClip } from '../src/serialize/clip';
import { SerializeError } from '../src/errors';
import type { Clip } from '../src/animation/clip.types';

const s = Math.sin(Math.PI / 8),
  c = Math.cos(Math.PI / 8);
const clip: Clip = clipFromCompact(
  'Bend',
  {
    UpperBone: {
      rotation: [
        [0, [0, 0, 0, 1]],
        [1, [0, 0, s, c]],
        [2, [0, 0, 0, 1]],
      ],
    },
    LowerBone: {
      translation: {
        interpolation: 'STEP',
        keys: [
          [0, [0, 0, 0]],
          [0.1, [0.1, 0.2, 0.3]],
        ],
      },
      scale: {
        interpolation: 'CUBICSPLINE',
        keys: [
          [0, [1, 1, 1], [0, 0, 0], [1 / 3, 0, 0]],
          [2, [2, 2, 2]],
        ],
      },
    },
    Face: {
      weights: [
        [0, [0, 1 / 7]],
        [1.7, [1, 0]],
      ],
    },
  },
  { duration: 2.5 },
);

/** Deep copy of a plain JSON value, so tests can break one field at a time. */
const copy = <T>(value: T): T => JSON.parse(JSON.stringify(value));

function problemAt(file: unknown): string {
  try {
    clipFromJson(file);
  } catch (e) {
    expect(e).toBeInstanceOf(SerializeError);
    return (e as SerializeError).message;
  }
  return 'no error';
}

describe('clip JSON', () => {
  it('is versioned', () => {
    const file = clipToJson(clip);
    expect(file.format).toBe('bonework.clip');
    expect(file.version).toBe(1);
  });

  it('round trips to an identical clip, float32 values bit for bit', () => {
    const back = parseClip(stringifyClip(clip));
    expect(back).toEqual(clip);
    back.tracks.forEach((t, i) => {
      expect(t.values).toBeInstanceOf(Float32Array);
      expect(new Uint32Array(t.values.buffer)).toEqual(new Uint32Array(clip.tracks[i].values.buffer));
    });
    expect(stringifyClip(back)).toBe(stringifyClip(clip));
  });

  it('names the field of malformed input', () => {
    const good = clipToJson(clip);
    const broken = (edit: (f: ReturnType<typeof copy<typeof good>>) => void) => {
      const f = copy(good);
      edit(f);
      return problemAt(f);
    };
    expect(broken((f) => (f.tracks[0].times = [0, 1, 1]))).toMatch(/^tracks\[0\]\.times\[2\]: not increasing/);
    expect(broken((f) => (f.tracks[3].values.length = 3))).toMatch(/^tracks\[3\]\.values: /);
    expect(broken((f) => (f.tracks[2].values.length = 9))).toMatch(/^tracks\[2\]\.values: expected 3 × 2 keys × 3/);
    expect(broken((f) => ((f.tracks[1] as { path: string }).path = 'position'))).toMatch(
      /^tracks\[1\]\.path: expected one of/,
    );
    expect(broken((f) => ((f.tracks[1] as { interpolation: string }).interpolation = 'linear'))).toMatch(
      /^tracks\[1\]\.interpolation/,
    );
    expect(broken((f) => ((f.tracks[0].values as unknown[])[5] = null))).toMatch(
      /^tracks\[0\]\.values\[5\]: expected a number/,
    );
    expect(broken((f) => (f.tracks[0].values[2] = 1e39))).toMatch(/^tracks\[0\]\.values\[2\]: out of float32 range/);
    expect(broken((f) => delete (f.tracks[2] as Partial<(typeof f.tracks)[2]>).target)).toMatch(
      /^tracks\[2\]\.target: missing/,
    );
    expect(broken((f) => (f.tracks[0].times = []))).toMatch(/^tracks\[0\]\.times: expected at least one key/);
    expect(broken((f) => (f.duration = 1))).toMatch(/^duration: 1 is before the last key at 2/);
    expect(broken((f) => ((f as { format: string }).format = 'bonework.skeleton'))).toMatch(/^format: /);
    expect(broken((f) => ((f as { version: number }).version = 2))).toMatch(/^version: /);
    expect(broken((f) => ((f as { tracks: unknown }).tracks = {}))).toMatch(/^tracks: expected an array/);
    expect(() => parseClip('{"format": "bonework.clip",')).toThrow(SerializeError);
  });
});
