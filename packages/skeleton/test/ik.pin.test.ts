// Pins: a foot or hand held in world space while the hips or chest move, solved after each pose change.
import { quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { compileSkeleton, createPin, createTwoBoneChain, Pose, templateSkeleton } from '../src/index';
import { random } from './fixtures';

const at = (pose: Pose, bone: number) => Array.from(pose.worldViews[bone].subarray(12, 15));
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
/** Largest difference between the rotation parts (columns) of two world matrices. */
const turn = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.max(...[0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => Math.abs(a[i] - b[i])));

describe('IK pins', () => {
  it('keeps both feet where they are (< 1e-5, orientation too) while the hips move and turn', () => {
    const layout = compileSkeleton(templateSkeleton('humanoid'));
    const pose = new Pose(layout);
    const hips = layout.indexOf('Hips');
    const feet = ['Foot.L', 'Foot.R'].map((name) => layout.indexOf(name));
    const pins = feet.map((foot) => {
      const pin = createPin(createTwoBoneChain(layout, foot), pose);
      pin.pole = Float64Array.from(at(pose, layout.parents[foot])).map((x, i) => x + (i === 2 ? 1 : 0));
      return pin;
    });
    const planted = feet.map((foot) => at(pose, foot));
    const plantedTurn = feet.map((foot) => Array.from(pose.worldViews[foot]));
    const rest = Array.from(pose.translations.subarray(3 * hips, 3 * hips + 3));
    const rand = random(1);
    let unpinnedMoved = 0;
    for (let k = 0; k < 200; k++) {
      // The hips crouch 8–16 cm, sway, and turn up to 15° about any axis.
      pose.translations.set(
        [rest[0] + 0.06 * (rand() - 0.5), rest[1] - 0.08 - 0.08 * rand(), rest[2] + 0.06 * (rand() - 0.5)],
        3 * hips,
      );
      const axis = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
      const n = Math.hypot(...axis);
      pose.rotations.set(
        quat.setAxisAngle(
          quat.create(),
          axis.map((x) => x / n),
          ((rand() * 2 - 1) * 15 * Math.PI) / 180,
        ),
        4 * hips,
      );
      pose.computeWorld();
      unpinnedMoved = Math.max(unpinnedMoved, dist(at(pose, feet[0]), planted[0]));
      pins.forEach((pin, i) => {
        expect(pin.solve(pose)).toBe('reached');
        expect(dist(at(pose, feet[i]), planted[i])).toBeLessThan(1e-5);
        expect(turn(pose.worldViews[feet[i]], plantedTurn[i])).toBeLessThan(1e-5);
      });
    }
    // Without the pin the foot would have gone with the hips.
    expect(unpinnedMoved).toBeGreaterThan(0.05);
  });

  it('keeps a hand on the table while the chest bends', () => {
    const layout = compileSkeleton(templateSkeleton('humanoid'));
    const pose = new Pose(layout);
    const chest = layout.indexOf('Chest');
    const hand = layout.indexOf('Hand.L');
    const arm = createTwoBoneChain(layout, hand);
    // Put the hand down in front first (a bent arm), then pin it there.
    const shoulder = at(pose, arm.upper);
    arm.solve(
      pose,
      [shoulder[0] + 0.2, shoulder[1] - 0.3, shoulder[2] + 0.25],
      [shoulder[0] + 0.3, shoulder[1], shoulder[2] - 1],
    );
    const pin = createPin(arm, pose);
    pin.pole = Float64Array.of(shoulder[0] + 0.3, shoulder[1], shoulder[2] - 1);
    const held = at(pose, hand);
    for (let k = 0; k < 20; k++) {
      pose.rotations.set(quat.setAxisAngle(quat.create(), [1, 0, 0], 0.02 * k), 4 * chest);
      pose.computeWorld();
      expect(pin.solve(pose)).toBe('reached');
      expect(dist(at(pose, hand), held)).toBeLessThan(1e-5);
    }
  });
});
