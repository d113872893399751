// The player: play/pause, seek, loop and clamp, speed (negative too), and crossfades between clips.
import { describe, expect, it } from 'vitest';
import { compileSkeleton } from '../src/rig/layout';
import { createSkeleton } from '../src/rig/skeleton';
import { Pose } from '../src/pose/pose';
import { compileClip } from '../src/animation/binding';
import { clipFromCompact } from '../src/animation/compact';
import { blendPoses } from '../src/animation/blend';
import { Player } from '../src/animation/player';

const layout = compileSkeleton(
  createSkeleton([
    { name: 'Hips', parent: null },
    { name: 'Arm', parent: 'Hips' },
  ]),
);
const arm = layout.indexOf('Arm');

// Arm moves along x from 0 to 2 over 2 s: x = time.
const slide = clipFromCompact('Slide', {
  Arm: {
    translation: [
      [0, [0, 0, 0]],
      [2, [2, 0, 0]],
    ],
  },
});
// Arm turns about z from 0° to 90° over 1 s, and sits 4 up.
const zq = (deg: number) => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];
const turn = clipFromCompact('Turn', {
  Arm: {
    rotation: [
      [0, zq(0)],
      [1, zq(90)],
    ],
    translation: [
      [0, [0, 4, 0]],
      [1, [0, 4, 0]],
    ],
  },
});

const armX = (pose: Pose) => pose.translations[3 * arm];
const armAngle = (pose: Pose) =>
  (2 * Math.atan2(pose.rotations[4 * arm + 2], pose.rotations[4 * arm + 3]) * 180) / Math.PI;

function player(clip = slide): Player {
  return new Player(new Pose(layout), compileClip(clip, layout));
}

describe('Player', () => {
  it('plays, pauses and seeks', () => {
    const p = player();
    p.update(0.5);
    expect(armX(p.pose)).toBe(0); // not playing yet
    p.play().update(0.5).update(0.25);
    expect(p.time).toBeCloseTo(0.75, 6);
    expect(armX(p.pose)).toBeCloseTo(0.75, 6);
    p.pause().update(1);
    expect(armX(p.pose)).toBeCloseTo(0.75, 6);
    p.setTime(1.5);
    expect(armX(p.pose)).toBeCloseTo(1.5, 6);
    expect(p.playing).toBe(false);
  });

  it('loops around the end, forwards and backwards', () => {
    const p = player().play();
    p.update(2.5);
    expect(p.time).toBeCloseTo(0.5, 6);
    expect(armX(p.pose)).toBeCloseTo(0.5, 6);
    p.speed = -1;
    p.update(1);
    expect(p.time).toBeCloseTo(1.5, 6); // 0.5 − 1 wraps to 1.5
    expect(p.playing).toBe(true);
  });

  it('clamps at the ends and stops, and plays again from the start', () => {
    const p = player();
    p.mode = 'clamp';
    p.play().update(3);
    expect(p.time).toBe(2);
    expect(armX(p.pose)).toBeCloseTo(2, 6);
    expect(p.playing).toBe(false);
    p.play().update(0.5);
    expect(armX(p.pose)).toBeCloseTo(0.5, 6);
    p.speed = -2;
    p.update(1);
    expect(p.time).toBe(0);
    expect(p.playing).toBe(false);
  });

  it('scales time by speed, negative plays backwards from the end', () => {
    const p = player();
    p.speed = 0.5;
    p.play().update(1);
    expect(armX(p.pose)).toBeCloseTo(0.5, 6);
    const back = player();
    back.speed = -1;
    back.play(compileClip(slide, layout)); // a new clip starts at its end when going backwards
    back.update(0.5);
    expect(armX(back.pose)).toBeCloseTo(1.5, 6);
  });

  it('resets bones the clip does not animate to rest each update', () => {
    const p = player();
    p.pose.translations[0] = 99; // Hips, not in the clip
    p.play().update(0.1);
    expect(p.pose.translations[0]).toBe(0);
  });

  it('crossfades: a lerp of translations and a slerp of rotations, weight growing with time', () => {
    const p = player().play();
    p.update(1); // slide at x = 1
    p.crossfade(compileClip(turn, layout), 0.5);
    expect(p.fadeWeight).toBe(0);
    expect(armX(p.pose)).toBeCloseTo(1, 6); // all of the old clip
    p.update(0.25);
    // slide at 1.25 s: (1.25, 0, 0), angle 0; turn at 0.25 s: (0, 4, 0), 22.5°; weight 0.5
    expect(p.fadeWeight).toBeCloseTo(0.5, 6);
    expect(armX(p.pose)).toBeCloseTo(0.625, 5);
    expect(p.pose.translations[3 * arm + 1]).toBeCloseTo(2, 5);
    expect(armAngle(p.pose)).toBeCloseTo(11.25, 4); // slerp halfway between 0° and 22.5°
    p.update(0.25);
    expect(p.fadeWeight).toBe(1);
    expect(armX(p.pose)).toBe(0);
    expect(armAngle(p.pose)).toBeCloseTo(45, 4);
  });

  it('crossfades morph weights too, toward zero when the new clip has none', () => {
    const smile = clipFromCompact('Smile', {
      Hips: {
        weights: [
          [0, [1, 0.5]],
          [1, [1, 0.5]],
        ],
      },
    });
    const p = player(smile).play();
    p.update(0.1);
    const weights = p.pose.morphWeights.get(0)!;
    expect(Array.from(weights)).toEqual([1, 0.5]);
    p.crossfade(compileClip(slide, layout), 1);
    p.update(0.5);
    expect(Array.from(weights)).toEqual([0.5, 0.25]);
    p.update(0.5);
    expect(Array.from(weights)).toEqual([0, 0]);
  });
});

describe('blendPoses', () => {
  it('takes the shorter arc between rotations stored with opposite signs', () => {
    const a = new Pose(layout),
      b = new Pose(layout),
      out = new Pose(layout);
    b.rotations.set(
      zq(90).map((x) => -x),
      4 * arm,
    );
    blendPoses(a, b, 0.5, out);
    expect(Math.abs(armAngle(out))).toBeCloseTo(45, 4);
    a.translations.set([2, 0, 0], 0);
    b.scales.set([3, 3, 3], 0);
    blendPoses(a, b, 0.25, out);
    expect(Array.from(out.translations.subarray(0, 3))).toEqual([1.5, 0, 0]);
    expect(Array.from(out.scales.subarray(0, 3))).toEqual([1.5, 1.5, 1.5]);
  });
});
