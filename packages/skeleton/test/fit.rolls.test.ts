// Bone rolls of a fitted skeleton (fit/rolls.ts, applyFit's `rolls`), held against closed forms: +Y along each
// bone, the elbow's and knee's hinge (+X) the normal of the limb's plane, a positive turn about it bending the
// forearm forward and the shin back, the .R bones the mirror images (X_R = -mirror(X_L), Z_R = mirror(Z_L)), and
// the joints and IK poles where they are without rolls.
import { describe, expect, it } from 'vitest';
import { applyFit } from '../src/edit/applyFit';
import { ikChainProblem } from '../src/edit/ikChains';
import { fitSkeleton } from '../src/fit';
import { boneIndex, restWorldMatrices } from '../src/rig/skeleton';
import type { RigDocument } from '../src/document';
import { emptyRigDocument } from '../src/emptyDocument';
import { makeCharacter } from './characters';

const empty: RigDocument = emptyRigDocument('Test');

type V = [number, number, number];
const sub = (a: readonly number[], b: readonly number[]): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: readonly number[], b: readonly number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const unit = (a: readonly number[]): V => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
};
const cross = (a: readonly number[], b: readonly number[]): V => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
/** Rodrigues: v turned by `angle` about the unit `axis`. */
const turn = (v: readonly number[], axis: readonly number[], angle: number): V => {
  const c = Math.cos(angle),
    s = Math.sin(angle),
    k = cross(axis, v),
    d = dot(axis, v);
  return [0, 1, 2].map((i) => v[i] * c + k[i] * s + axis[i] * d * (1 - c)) as V;
};

describe('fitted bone rolls', () => {
  // Seed 25 bends its elbows by about 11° and its knees a little: a real bend plane to hinge in.
  const c = makeCharacter({ seed: 25, armDrop: 30 });
  const fit = fitSkeleton([{ positions: c.primitive.positions, indices: c.primitive.indices }], 'humanoid');
  const doc = applyFit(empty, fit, { rolls: true });
  const plain = applyFit(empty, fit);
  const world = restWorldMatrices(doc.skeleton);
  const m = (name: string) =>
    world.subarray(16 * boneIndex(doc.skeleton, name), 16 * boneIndex(doc.skeleton, name) + 16);
  const axis = (name: string, k: number): V => unit([m(name)[4 * k], m(name)[4 * k + 1], m(name)[4 * k + 2]]);
  const joint = (name: string): V => [m(name)[12], m(name)[13], m(name)[14]];
  const n = fit.frame.x;
  const mirror = (v: readonly number[]): V =>
    sub(
      v,
      n.map((x) => 2 * dot(v, n) * x),
    );

  it('keeps every joint where the fit put it, and +Y along each bone to its next joint', () => {
    for (const j of fit.joints) for (let a = 0; a < 3; a++) expect(joint(j.name)[a]).toBeCloseTo(j.at[a], 5);
    for (const [bone, next] of [
      ['Hips', 'Spine'],
      ['Spine', 'Chest'],
      ['UpperArm.L', 'LowerArm.L'],
      ['LowerArm.R', 'Hand.R'],
      ['UpperLeg.L', 'LowerLeg.L'],
      ['LowerLeg.R', 'Foot.R'],
    ])
      expect(dot(axis(bone, 1), unit(sub(joint(next), joint(bone))))).toBeGreaterThan(1 - 1e-9);
  });

  it("the elbow's and knee's hinge (+X) is perpendicular to the limb's plane (or across forward when straight), and +X turns bend them the natural way", () => {
    for (const side of ['.L', '.R']) {
      for (const [upper, lower, end, swing] of [
        ['UpperArm', 'LowerArm', 'Hand', 1],
        ['UpperLeg', 'LowerLeg', 'Foot', -1],
      ] as const) {
        const a = joint(upper + side),
          b = joint(lower + side),
          e = joint(end + side);
        const normal = unit(cross(sub(b, a), sub(e, b)));
        const x = axis(lower + side, 0);
        const bend = (Math.acos(dot(unit(sub(b, a)), unit(sub(e, b)))) * 180) / Math.PI;
        if (bend > 4) {
          // A bent limb hinges about its plane's normal.
          expect(Math.abs(dot(x, normal))).toBeGreaterThan(0.999);
          expect(Math.abs(dot(axis(upper + side, 0), normal))).toBeGreaterThan(0.999);
        } else expect(Math.abs(dot(x, fit.frame.z))).toBeLessThan(0.01); // straight: across the body's forward (within 0.6°)
        expect(Math.abs(dot(x, axis(lower + side, 1)))).toBeLessThan(1e-6); // float32 world matrices
        // 30° about the lower bone's +X: its end moves forward (arm) or back (leg).
        const moved = turn(sub(e, b), x, Math.PI / 6);
        expect(swing * dot(sub(moved, sub(e, b)), fit.frame.z)).toBeGreaterThan(0);
      }
    }
  });

  it('left and right are mirror images: X_R = -mirror(X_L), Y_R and Z_R = mirror(Y_L, Z_L)', () => {
    for (const bone of ['Shoulder', 'UpperArm', 'LowerArm', 'Hand', 'UpperLeg', 'LowerLeg', 'Foot', 'Toe']) {
      const l = bone + '.L',
        r = bone + '.R';
      const xm = mirror(axis(l, 0)),
        ym = mirror(axis(l, 1)),
        zm = mirror(axis(l, 2));
      for (let a = 0; a < 3; a++) {
        expect(axis(r, 0)[a]).toBeCloseTo(-xm[a], 6);
        expect(axis(r, 1)[a]).toBeCloseTo(ym[a], 6);
        expect(axis(r, 2)[a]).toBeCloseTo(zm[a], 6);
      }
    }
  });

  it('the IK chains still fit, their poles at the same world points as without rolls', () => {
    for (const chain of doc.ikChains ?? []) expect(ikChainProblem(doc.skeleton, chain)).toBeNull();
    const plainWorld = restWorldMatrices(plain.skeleton);
    for (const chain of doc.ikChains ?? []) {
      if (!chain.pole) continue;
      const other = (plain.ikChains ?? []).find((p) => p.tip === chain.tip)!;
      // The pole's frame: the parent of the chain's first bone (two bones above the tip's parent).
      let b = boneIndex(doc.skeleton, chain.tip);
      for (let k = 0; k < chain.length; k++) b = doc.skeleton.bones[b].parent;
      const parent = doc.skeleton.bones[b].parent;
      const at = (w: Float32Array | Float64Array, pole: readonly number[]) =>
        [0, 1, 2].map(
          (i) =>
            w[16 * parent + i] * pole[0] +
            w[16 * parent + 4 + i] * pole[1] +
            w[16 * parent + 8 + i] * pole[2] +
            w[16 * parent + 12 + i],
        );
      const rolled = at(world, chain.pole),
        unrolled = at(plainWorld, other.pole!);
      for (let a = 0; a < 3; a++) expect(rolled[a]).toBeCloseTo(unrolled[a], 5);
    }
  });
});
