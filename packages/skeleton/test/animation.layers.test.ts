// Clip layers held against closed forms: quaternion products and half angles, not our own earlier output.
import { describe, expect, it } from 'vitest';
import { quat } from 'gl-matrix';
import { compileSkeleton } from '../src/rig/layout';
import { createSkeleton } from '../src/rig/skeleton';
import { Pose } from '../src/pose/pose';
import { clipFromCompact } from '../src/animation/compact';
import { bakeLayers, LayeredSampler } from '../src/animation/layers';
import { AnimationError } from '../src/animation/errors';
import { TrackSampler } from '../src/animation/trackSampler';
import { RigRuntime } from '../src/runtime';
import type { RigDocument } from '../src/document';

const axisAngle = (axis: [number, number, number], deg: number): number[] => {
  const h = (deg * Math.PI) / 360;
  const n = Math.hypot(...axis);
  return [...axis.map((a) => (a / n) * Math.sin(h)), Math.cos(h)];
};
const mul = (a: number[], b: number[]) => Array.from(quat.multiply(quat.create(), a, b));
/** Equal as rotations (q and −q are one rotation). */
function expectSameRotation(actual: ArrayLike<number>, expected: number[], digits = 6): void {
  const a = Array.from(actual);
  const sign = a.reduce((s, v, i) => s + v * expected[i], 0) < 0 ? -1 : 1;
  a.forEach((v, i) => expect(v * sign).toBeCloseTo(expected[i], digits));
}

// Hips turned 30° about Y at rest, Arm turned 40° about X at rest: non-identity rests, so an additive delta that
// forgot the rest (layer instead of rest⁻¹·layer) would fail.
const restHips = axisAngle([0, 1, 0], 30);
const restArm = axisAngle([1, 0, 0], 40);
const skeleton = createSkeleton([
  { name: 'Hips', parent: null, rest: { translation: [0, 1, 0], rotation: restHips as never, scale: [1, 1, 1] } },
  { name: 'Arm', parent: 'Hips', rest: { translation: [0.5, 0, 0], rotation: restArm as never, scale: [1, 1, 1] } },
  { name: 'Head', parent: 'Hips', rest: { translation: [0, 0.6, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
]);
const layout = compileSkeleton(skeleton);
const ARM = layout.indexOf('Arm');
const HEAD = layout.indexOf('Head');
const rot = (pose: Pose, bone: number) => pose.rotations.subarray(4 * bone, 4 * bone + 4);

// The base: Arm turns about Z from 0° to 90° over 1 s, Head slides up.
const base = clipFromCompact('Walk', {
  Arm: {
    rotation: [
      [0, axisAngle([0, 0, 1], 0)],
      [1, axisAngle([0, 0, 1], 90)],
    ],
  },
  Head: {
    translation: [
      [0, [0, 0.6, 0]],
      [1, [0, 0.8, 0]],
    ],
  },
});

function layered(layers: ConstructorParameters<typeof LayeredSampler>[2], time: number): Pose {
  const pose = new Pose(layout);
  pose.resetToRest();
  new LayeredSampler(layout, base, layers).sample(time, pose);
  return pose;
}

describe('clip layers', () => {
  it('an additive layer at rest (identity delta) changes nothing', () => {
    const atRest = clipFromCompact('Rest', {
      Arm: {
        rotation: [
          [0, restArm],
          [1, restArm],
        ],
        translation: [
          [0, [0.5, 0, 0]],
          [1, [0.5, 0, 0]],
        ],
      },
      Head: {
        scale: [
          [0, [1, 1, 1]],
          [1, [1, 1, 1]],
        ],
      },
    });
    const plain = layered([], 0.4);
    const withLayer = layered([{ clip: atRest, mode: 'additive', weight: 1 }], 0.4);
    for (const key of ['translations', 'rotations', 'scales'] as const)
      Array.from(withLayer[key]).forEach((v, i) => expect(v).toBeCloseTo(plain[key][i], 7));
  });

  it('additive: base · (rest⁻¹ · layer), and weight 0.5 of a rotation gives the half angle', () => {
    const delta = axisAngle([0, 1, 0], 60);
    const wave = clipFromCompact('Wave', {
      Arm: {
        rotation: [
          [0, mul(restArm, delta)],
          [1, mul(restArm, delta)],
        ],
      },
    });
    const t = 0.5;
    const baseArm = axisAngle([0, 0, 1], 45); // half way from 0° to 90°
    expectSameRotation(rot(layered([{ clip: wave, mode: 'additive', weight: 1 }], t), ARM), mul(baseArm, delta));
    expectSameRotation(
      rot(layered([{ clip: wave, mode: 'additive', weight: 0.5 }], t), ARM),
      mul(baseArm, axisAngle([0, 1, 0], 30)),
    );
  });

  it('override: weight 0.5 slerps half way from the base to the layer, on the bones the layer animates only', () => {
    const pose = axisAngle([0, 0, 1], 90);
    const hold = clipFromCompact('Hold', {
      Arm: {
        rotation: [
          [0, pose],
          [1, pose],
        ],
      },
    });
    const p = layered([{ clip: hold, mode: 'override', weight: 0.5 }], 0); // base at 0°: Arm rotation identity
    expectSameRotation(rot(p, ARM), axisAngle([0, 0, 1], 45));
    // Head is not in the layer: it keeps the base's translation.
    expect(p.translations[3 * HEAD + 1]).toBeCloseTo(0.6, 6);
  });

  it('a mask keeps the layer off the bones it does not name', () => {
    const nod = clipFromCompact('Nod', {
      Arm: {
        rotation: [
          [0, axisAngle([1, 0, 0], 10)],
          [1, axisAngle([1, 0, 0], 10)],
        ],
      },
      Head: {
        translation: [
          [0, [0, 2, 0]],
          [1, [0, 2, 0]],
        ],
      },
    });
    const p = layered([{ clip: nod, mode: 'override', weight: 1, mask: ['Head'] }], 0);
    expectSameRotation(rot(p, ARM), axisAngle([0, 0, 1], 0)); // the base's
    expect(p.translations[3 * HEAD + 1]).toBeCloseTo(2, 6);
  });

  it('refuses a weight out of 0..1, an unknown mode and a mask naming no bone, naming the layer', () => {
    const make = (layer: object) => () => new LayeredSampler(layout, base, [{ clip: base, ...layer } as never]);
    expect(make({ mode: 'additive', weight: 1.5 })).toThrow(/layer 0 \("Walk"\): weight 1.5/);
    expect(make({ mode: 'additive', weight: NaN })).toThrow(AnimationError);
    expect(make({ mode: 'multiply', weight: 1 })).toThrow(/mode "multiply"/);
    expect(make({ mode: 'additive', weight: 1, mask: ['Tail'] })).toThrow(/no bone "Tail"/);
  });

  it('bakes to one plain LINEAR clip whose keys are the closed-form layered rotation at every frame', () => {
    // Base: Arm about Z at 90°/s; additive layer: about the rest-frame Y at 120°/s, weight 0.5 → 60°/s.
    const spin = clipFromCompact('Spin', {
      Arm: {
        rotation: [0, 0.25, 0.5, 0.75, 1].map((t): [number, number[]] => [
          t,
          mul(restArm, axisAngle([0, 1, 0], 120 * t)),
        ]),
      },
    });
    const baked = bakeLayers(layout, base, [{ clip: spin, mode: 'additive', weight: 0.5 }], { fps: 10, name: 'Baked' });
    expect(baked.name).toBe('Baked');
    const track = baked.tracks.find((t) => t.target === 'Arm' && t.path === 'rotation')!;
    expect(track.interpolation).toBe('LINEAR');
    expect(track.times.length).toBe(11);
    const sampler = new TrackSampler(track);
    const out = new Float32Array(4);
    for (let f = 0; f <= 10; f++) {
      const t = f / 10;
      sampler.sample(Math.fround(t), out, 0);
      expectSameRotation(out, mul(axisAngle([0, 0, 1], 90 * t), axisAngle([0, 1, 0], 60 * t)), 5);
    }
    // The base's Head slide is kept.
    expect(baked.tracks.some((t) => t.target === 'Head' && t.path === 'translation')).toBe(true);
    expect(() => bakeLayers(layout, base, [], { fps: 0, name: 'x' })).toThrow(AnimationError);
  });

  it('runs in the runtime: evaluateLayered over document clips, the same as the sampler', () => {
    const wave = clipFromCompact('Wave', { Arm: { rotation: [[0, mul(restArm, axisAngle([0, 1, 0], 60))]] } });
    const doc = {
      name: 'd',
      skeleton,
      skins: [],
      meshes: [],
      instances: [],
      materials: [],
      images: [],
      clips: [base, wave],
      scenes: [],
      scene: -1,
    } as unknown as RigDocument;
    const runtime = new RigRuntime(doc);
    const layers = [{ clip: 1, mode: 'additive' as const, weight: 0.5 }];
    runtime.evaluateLayered(0, layers, 0.5);
    expectSameRotation(rot(runtime.pose, ARM), mul(axisAngle([0, 0, 1], 45), axisAngle([0, 1, 0], 30)));
    expect(() => runtime.evaluateLayered(0, [{ clip: 7, mode: 'additive', weight: 1 }], 0)).toThrow(/no clip 7/);
  });
});
