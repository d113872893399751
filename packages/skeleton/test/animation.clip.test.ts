// Binding clips to a skeleton, sampling into a Pose, and the thesis's compact per-bone form.
import { describe, expect, it } from 'vitest';
import { compileSkeleton } from '../src/rig/layout';
import { createSkeleton } from '../src/rig/skeleton';
import { Pose } from '../src/pose/pose';
import { compileClip, sampleClip } from '../src/animation/binding';
import { clipFromCompact, clipToCompact, type CompactClip } from '../src/animation/compact';
import { AnimationError } from '../src/animation/errors';
import type { Track } from '../src/animation/clip.types';

const layout = compileSkeleton(
  createSkeleton([
    { name: 'Root', parent: null },
    { name: 'LowerBone', parent: 'Root' },
    {
      name: 'UpperBone',
      parent: 'LowerBone',
      rest: { translation: [0, 1, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] },
    },
  ]),
);
const upper = layout.indexOf('UpperBone');
const lower = layout.indexOf('LowerBone');

const s45 = Math.sin(Math.PI / 8),
  c45 = Math.cos(Math.PI / 8);
const q0 = [0, 0, 0, 1];
const q45 = [0, 0, s45, c45];

describe('compileClip and sampleClip', () => {
  const clip = clipFromCompact('Bend', {
    UpperBone: {
      rotation: [
        [0, q0],
        [1, q45],
        [2, q0],
      ],
    },
    LowerBone: {
      translation: [
        [0, [0, 0, 0]],
        [2, [0, 4, 0]],
      ],
      scale: [
        [0, [1, 1, 1]],
        [2, [3, 3, 3]],
      ],
    },
    Tail: {
      rotation: [
        [0, q0],
        [1, q45],
      ],
    },
    Face: {
      weights: [
        [0, [0, 1]],
        [2, [1, 0]],
      ],
    },
  });

  it('resolves targets by name and reports missing bones instead of throwing', () => {
    const binding = compileClip(clip, layout);
    expect(binding.tracks.map((t) => [t.bone, t.path])).toEqual([
      [upper, 'rotation'],
      [lower, 'translation'],
      [lower, 'scale'],
    ]);
    expect(binding.unresolved).toEqual([
      { track: 3, target: 'Tail' },
      { track: 4, target: 'Face' },
    ]);
  });

  it('writes local TRS of the targeted bones only', () => {
    const pose = new Pose(layout);
    sampleClip(compileClip(clip, layout), 0.5, pose);
    const rotation = Array.from(pose.rotations.subarray(4 * upper, 4 * upper + 4));
    const half = Math.PI / 16; // 22.5° about z
    [0, 0, Math.sin(half), Math.cos(half)].forEach((x, i) => expect(rotation[i]).toBeCloseTo(x, 6));
    expect(Array.from(pose.translations.subarray(3 * lower, 3 * lower + 3))).toEqual([0, 1, 0]);
    expect(Array.from(pose.scales.subarray(3 * lower, 3 * lower + 3))).toEqual([1.5, 1.5, 1.5]);
    // Untouched channels keep the rest pose.
    expect(Array.from(pose.translations.subarray(3 * upper, 3 * upper + 3))).toEqual([0, 1, 0]);
    expect(Array.from(pose.rotations.subarray(0, 4))).toEqual([0, 0, 0, 1]);
  });

  it('creates a morph weight entry once and fills it', () => {
    const morphLayout = compileSkeleton(createSkeleton([{ name: 'Face', parent: null }]));
    const pose = new Pose(morphLayout);
    expect(pose.morphWeights.has(0)).toBe(false);
    const binding = compileClip(clip, morphLayout);
    sampleClip(binding, 0.5, pose);
    const weights = pose.morphWeights.get(0)!;
    expect(Array.from(weights)).toEqual([0.25, 0.75]);
    sampleClip(binding, 1, pose);
    expect(pose.morphWeights.get(0)).toBe(weights); // the same array, refilled
    expect(Array.from(weights)).toEqual([0.5, 0.5]);
  });

  it('refuses a pose of another layout', () => {
    const other = compileSkeleton(createSkeleton([{ name: 'UpperBone', parent: null }]));
    expect(() => sampleClip(compileClip(clip, layout), 0, new Pose(other))).toThrow(AnimationError);
  });
});

describe('compact form', () => {
  it('round trips: compact → clip → compact is identical', () => {
    const compact: CompactClip = {
      UpperBone: {
        rotation: [
          [0, q0],
          [1, q45],
          [2, q0],
        ],
        translation: {
          interpolation: 'STEP',
          keys: [
            [0, [0, 1, 0]],
            [1.5, [0, 2, 0]],
          ],
        },
      },
      LowerBone: {
        scale: {
          interpolation: 'CUBICSPLINE',
          keys: [
            [0, [1, 1, 1], [0, 0, 0], [1, 0, 0]],
            [2, [2, 2, 2], [0, 1, 0], [0, 0, 0]],
          ],
        },
        weights: [
          [0, [0, 0.5, 1]],
          [2, [1, 0.5, 0]],
        ],
      },
    };
    const clip = clipFromCompact('Mixed', compact);
    expect(clip.duration).toBe(2);
    expect(clip.tracks.map((t: Track) => `${t.target}.${t.path}:${t.interpolation}`)).toEqual([
      'UpperBone.rotation:LINEAR',
      'UpperBone.translation:STEP',
      'LowerBone.scale:CUBICSPLINE',
      'LowerBone.weights:LINEAR',
    ]);
    // CUBICSPLINE keys are stored in glTF order: in-tangent, value, out-tangent.
    expect(Array.from(clip.tracks[2].values.subarray(0, 9))).toEqual([0, 0, 0, 1, 1, 1, 1, 0, 0]);
    const back = clipToCompact(clip);
    // Float32 storage rounds values like sin(22.5°); compare against the rounded inputs.
    const f32 = (x: unknown): unknown =>
      typeof x === 'number'
        ? Math.fround(x)
        : Array.isArray(x)
          ? x.map(f32)
          : x && typeof x === 'object'
            ? Object.fromEntries(Object.entries(x).map(([k, v]) => [k, f32(v)]))
            : x;
    expect(back).toEqual(f32(compact));
    expect(clipFromCompact('Mixed', back)).toEqual(clip);
  });

  it('defaults to the interpolation given in the options', () => {
    const clip = clipFromCompact(
      'S',
      {
        UpperBone: {
          rotation: [
            [0, q0],
            [1, q45],
          ],
        },
      },
      { interpolation: 'STEP', duration: 3 },
    );
    expect(clip.tracks[0].interpolation).toBe('STEP');
    expect(clip.duration).toBe(3);
    expect(clipToCompact(clip, 'STEP')).toEqual({
      UpperBone: {
        rotation: [
          [0, q0],
          [1, Array.from(new Float32Array(q45))],
        ],
      },
    });
  });

  it('takes rotations in degrees per axis, as the thesis writes them', () => {
    const clip = clipFromCompact('Thesis', {
      UpperBone: {
        rotation: {
          z: [
            [0, 0],
            [1, 45],
            [2, 0],
          ],
        },
      },
    });
    const values = Array.from(clip.tracks[0].values);
    [...q0, ...q45, ...q0].forEach((x, i) => expect(values[i]).toBeCloseTo(x, 6));
    expect(Array.from(clip.tracks[0].times)).toEqual([0, 1, 2]);
    // two axes at once: x then y (fixed axes), i.e. q = qy · qx
    const both = clipFromCompact('XY', { B: { rotation: { x: [[0, 90]], y: [[0, 90]] } } });
    // qy·qx = (0, h, 0, h)·(h, 0, 0, h) = (h², h², −h², h²) with h = √½
    Array.from(both.tracks[0].values).forEach((x, i) => expect(x).toBeCloseTo([0.5, 0.5, -0.5, 0.5][i], 6));
  });

  it('names the bone, channel and key of malformed input', () => {
    const expectBad = (compact: unknown, where: string) => {
      try {
        clipFromCompact('Bad', compact as CompactClip);
        expect.unreachable();
      } catch (e) {
        expect(e).toBeInstanceOf(AnimationError);
        expect((e as AnimationError).message).toContain(where);
      }
    };
    expectBad({ Arm: { rotation: [[0, [0, 0, 1]]] } }, 'Arm.rotation[0]');
    expectBad(
      {
        Arm: {
          translation: [
            [0, [0, 0, 0]],
            ['1', [0, 0, 0]],
          ],
        },
      },
      'Arm.translation[1]',
    );
    expectBad({ Arm: { spin: [[0, [0]]] } }, 'Arm.spin');
    expectBad({ Arm: { rotation: { x: [[0, 1]], z: [[1, 1]] } } }, 'Arm.rotation.z');
    expectBad({ Arm: { translation: [] } }, 'Arm.translation');
    // times out of order are caught by track validation
    expect(() =>
      clipFromCompact('Bad', {
        Arm: {
          scale: [
            [1, [1, 1, 1]],
            [0, [1, 1, 1]],
          ],
        },
      }),
    ).toThrow(/times\[1\]/);
  });
});
