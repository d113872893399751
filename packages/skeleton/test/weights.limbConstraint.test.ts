// The voxel bind's limb constraint (issue 19): a vertex keeps only the weights of its own limb and the limbs that
// meet it. Hand-built weights whose answer is known by construction, and the messy character, whose every vertex
// has a limb by construction (the capsule it was built from): the constraint removes all bleed and the limbs it
// keeps are the built ones.
import { describe, expect, it } from 'vitest';
import { edits, keepToOwnLimb, limbsOfJoints, limbsBorder, measureBleed, type Limb, type SkinWeights } from '../src';
import { makeMessyCharacter } from './messyCharacter';

const LIMBS: (Limb | null)[] = ['leftLeg', 'rightLeg', 'lowerTorso', 'leftArm', null];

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

describe('keepToOwnLimb', () => {
  it('drops the foreign limbs of a vertex and renormalizes the rest, strongest first', () => {
    const out = keepToOwnLimb(
      skin([
        [
          [0, 0.6],
          [1, 0.2],
          [2, 0.15],
          [3, 0.05],
        ],
      ]),
      LIMBS,
    );
    // The right leg and the arm neither are nor border the left leg; the lower torso borders it.
    expect(Array.from(out.joints)).toEqual([0, 2, 0, 0]);
    expect(out.weights[0]).toBeCloseTo(0.6 / 0.75, 6);
    expect(out.weights[1]).toBeCloseTo(0.15 / 0.75, 6);
    expect(out.weights[2] + out.weights[3]).toBe(0);
    expect(out.weights[0] + out.weights[1]).toBeCloseTo(1, 6);
  });

  it('keeps joints of unknown limb, leaves vertices with no known limb, and returns the input when nothing bleeds', () => {
    const clean = skin([
      [
        [2, 0.5],
        [0, 0.3],
        [4, 0.2],
      ],
      [[4, 1]],
    ]);
    expect(keepToOwnLimb(clean, LIMBS)).toBe(clean);
    const out = keepToOwnLimb(
      skin([
        [
          [3, 0.5],
          [4, 0.3],
          [1, 0.2],
        ],
      ]),
      LIMBS,
    );
    expect(Array.from(out.joints)).toEqual([3, 4, 0, 0]);
    expect(out.weights[0]).toBeCloseTo(0.625, 6);
  });
});

describe('the voxel bind held to the limbs, on the messy character', () => {
  const character = makeMessyCharacter({ resolution: 48 });
  const target = edits.bindTarget(character.document, 0);
  const limbs = limbsOfJoints(character.document.skeleton, target.joints);
  const weights = edits.bindWeights(target, 'voxel');

  it('bleeds on no vertex, with every vertex weighted', () => {
    const report = measureBleed(weights, limbs);
    expect(report.bleeding.length).toBe(0);
    expect(report.unweighted).toBe(0);
  });

  it('gives the vertices the limb they were built from (the strongest bone decides it)', () => {
    const P = target.input.positions;
    const k = weights.influences;
    let counted = 0,
      wrong = 0;
    for (let v = 0; v < P.length / 3; v++) {
      const truth = character.limbAt([P[3 * v], P[3 * v + 1], P[3 * v + 2]]);
      if (truth.clearance < 0.01) continue; // where two limbs touch, either could be meant
      counted++;
      let own: Limb | null = null,
        best = 0;
      for (let s = k * v; s < k * v + k; s++) {
        const limb = limbs[weights.joints[s]];
        if (limb && weights.weights[s] > best) [best, own] = [weights.weights[s], limb];
      }
      if (!own || !limbsBorder(own, truth.limb)) wrong++;
    }
    expect(counted).toBeGreaterThan(0.9 * (P.length / 3));
    expect(wrong / counted).toBeLessThan(0.02);
  });
});

describe('the automatic choice held to the limb pairs no rig blends, on the messy character', () => {
  it('leaves no leg weighted off the leg and pelvis nor a limb on a leg (the thighs, a hand on the thigh), no arm on the other arm or the head', () => {
    const character = makeMessyCharacter({ resolution: 48 });
    const target = edits.bindTarget(character.document, 0);
    const limbs = limbsOfJoints(character.document.skeleton, target.joints);
    const weights = edits.bindWeights(target, 'automatic');
    const isLeg = (l: Limb | null) => l === 'leftLeg' || l === 'rightLeg';
    const isArm = (l: Limb | null) => l === 'leftArm' || l === 'rightArm';
    const apart = (a: Limb, b: Limb) =>
      isLeg(a) || isLeg(b) || (isArm(a) && isArm(b)) || (isArm(a) && b === 'head') || (a === 'head' && isArm(b));
    const k = weights.influences;
    let apartPairs = 0;
    for (let v = 0; v < weights.joints.length / k; v++) {
      // The vertex's own limb is that of its strongest bone (slots are strongest first), as bleed.ts has it.
      const own = limbs[weights.joints[k * v]]!;
      for (let s = k * v + 1; s < k * v + k; s++) {
        const limb = limbs[weights.joints[s]];
        if (limb && weights.weights[s] > 0 && !limbsBorder(limb, own) && apart(own, limb)) apartPairs++;
      }
    }
    expect(apartPairs).toBe(0);
    expect(measureBleed(weights, limbs).unweighted).toBe(0);
  });
});
