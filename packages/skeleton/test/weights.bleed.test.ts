// The bleed measure (issue 19): limbs of a skeleton's bones from names and, where names say nothing, from its
// shape; and the per-vertex rule on hand-built weights whose answer is known by construction.
import { describe, expect, it } from 'vitest';
import { limbsOfBones, limbsOfJoints, measureBleed, templateSkeleton, type Limb, type SkinWeights } from '../src/index';
import { buildRig, CONVENTIONS, humanoidJoints, nameless } from './humanoidRigs';

/** The limb each joint id of humanoidJoints belongs to, written out by hand. */
function expectedLimb(id: string): Limb {
  if (/^(hips|spine)$/.test(id)) return 'lowerTorso';
  if (/^(chest|upperChest)$/.test(id)) return 'upperTorso';
  if (/^(neck|head|headEnd)$/.test(id)) return 'head';
  const side = id.startsWith('left') ? 'left' : 'right';
  return /Leg|Foot|Toes/.test(id) ? (`${side}Leg` as Limb) : (`${side}Arm` as Limb);
}

/** Weights with up to 4 (joint, weight) pairs per vertex. */
function skin(rows: readonly (readonly [number, number][])[]): SkinWeights {
  const joints = new Uint16Array(4 * rows.length);
  const weights = new Float32Array(4 * rows.length);
  rows.forEach((row, v) =>
    row.forEach(([j, w], s) => {
      joints[4 * v + s] = j;
      weights[4 * v + s] = w;
    }),
  );
  return { influences: 4, joints, weights };
}

describe('limbsOfBones', () => {
  const joints = humanoidJoints();
  for (const [convention, name] of [...Object.entries(CONVENTIONS), ['nameless (shape only)', nameless] as const]) {
    it(`gives every bone its limb: ${convention}`, () => {
      const limbs = limbsOfBones(buildRig(joints, name));
      expect(limbs).toEqual(joints.map((j) => expectedLimb(j.id)));
    });
  }

  it('gives the template its limbs, a bone above the hips none, and an added hair bone the head', () => {
    const t = templateSkeleton('humanoid');
    const skeleton = {
      bones: [
        { name: 'Armature', parent: -1, rest: t.bones[0].rest },
        ...t.bones.map((b) => ({ ...b, parent: b.parent + 1 })),
        { name: 'hair_strand', parent: 1 + t.bones.findIndex((b) => b.name === 'Head'), rest: t.bones[0].rest },
      ],
    };
    const limbs = limbsOfJoints(skeleton, ['Armature', 'Hips', 'Chest', 'Neck', 'Toe.R', 'Hand.L', 'hair_strand', 'x']);
    expect(limbs).toEqual([null, 'lowerTorso', 'upperTorso', 'head', 'rightLeg', 'leftArm', 'head', null]);
  });
});

describe('measureBleed', () => {
  const limbs: (Limb | null)[] = [
    'leftLeg',
    'rightLeg',
    'leftArm',
    'lowerTorso',
    'upperTorso',
    'head',
    null,
    'rightArm',
  ];
  const [LL, RL, LA, LT, UT, HD, ROOT, RA] = [0, 1, 2, 3, 4, 5, 6, 7];

  it('counts foreign limbs above the threshold, not bordering ones', () => {
    const report = measureBleed(
      skin([
        [[LL, 1]], // clean
        [
          [LL, 0.9],
          [RL, 0.1],
        ], // inner thigh: right leg on the left leg
        [
          [LL, 0.96],
          [RL, 0.04],
        ], // below the threshold
        [
          [LT, 0.7],
          [LA, 0.3],
        ], // a hand on the hip
        [
          [UT, 0.7],
          [LA, 0.3],
        ], // shoulder: arm on the chest borders
        [
          [LT, 0.6],
          [LL, 0.4],
        ], // hip joint: borders
        [
          [HD, 0.8],
          [RA, 0.2],
        ], // hair pulled by the arm
        [
          [HD, 0.5],
          [UT, 0.5],
        ], // neck
        [
          [ROOT, 0.9],
          [LA, 0.1],
        ], // the root is no limb: own is the arm
        [
          [UT, 0.5],
          [LT, 0.3],
          [LL, 0.2],
        ], // a leg on the chest
        [], // unweighted
      ]),
      limbs,
    );
    expect([...report.bleeding]).toEqual([1, 3, 6, 9]);
    expect(report.share).toBeCloseTo(4 / 11, 12);
    expect(report.unweighted).toBe(1);
    expect([...report.perJoint]).toEqual([1, 1, 1, 0, 0, 0, 0, 1]);
  });

  it('takes the threshold as an option and counts exactly at it as clean', () => {
    const weights = skin([
      [
        [LL, 0.95],
        [RL, 0.05],
      ],
      [
        [LL, 0.99],
        [RL, 0.01],
      ],
    ]);
    expect(measureBleed(weights, limbs).bleeding.length).toBe(0);
    expect([...measureBleed(weights, limbs, { threshold: 0.005 }).bleeding]).toEqual([0, 1]);
  });
});
