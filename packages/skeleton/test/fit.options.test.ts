// The fit's template options on generated characters whose joints are known (test/characters.ts): fingers found
// from the hand's shape (a five-fingered T-pose and a three-fingered A-pose), toes off, three or four spine
// bones; and the template's finger and spine bones named so that retarget's role finder reads them.
import { describe, expect, it } from 'vitest';
import { fitSkeleton, jointsOutside, type SkeletonFit } from '../src/fit';
import { humanoidRoles, HUMANOID_ROLES } from '../src/retarget';
import { fingersOf, humanoidJoints, templateSkeleton } from '../src/templates';
import { makeCharacter, type Character } from './characters';

const surface = (c: Character) => [{ positions: c.primitive.positions, indices: c.primitive.indices }];
const isFinger = (name: string) => /^(Thumb|Index|Middle|Ring|Little)\d/.test(name);

function errors(c: Character, fit: SkeletonFit, which: (name: string) => boolean) {
  const shares = fit.joints
    .filter((j) => which(j.name))
    .map((j) => {
      const t = c.joints.get(j.name)!;
      return Math.hypot(j.at[0] - t[0], j.at[1] - t[1], j.at[2] - t[2]) / c.height;
    });
  return { count: shares.length, mean: shares.reduce((a, b) => a + b, 0) / shares.length, worst: Math.max(...shares) };
}

describe('fitSkeleton fingers', () => {
  for (const [label, fingers, character] of [
    ['five fingers, T-pose', 5, makeCharacter({ seed: 21, armDrop: 0, fingers: 5, resolution: 150 })],
    ['three fingers, A-pose', 3, makeCharacter({ seed: 29, armDrop: 40, fingers: 3, resolution: 150 })],
  ] as const) {
    const fit = fitSkeleton(surface(character), 'humanoid', { fingers });

    it(`${label}: every finger joint within 1 % of the height on average, 2.5 % at worst`, () => {
      const f = errors(character, fit, isFinger);
      expect(f.count).toBe(2 * 3 * fingers);
      expect(f.mean).toBeLessThanOrEqual(0.01);
      expect(f.worst).toBeLessThanOrEqual(0.025);
      // Seen in the mesh, not guessed from proportions.
      for (const j of fit.joints.filter((j) => isFinger(j.name))) expect(j.confidence).toBeGreaterThanOrEqual(0.5);
    });

    it(`${label}: the body still within the targets, the fingers inside the mesh`, () => {
      const body = errors(character, fit, (n) => !isFinger(n));
      expect(body.mean).toBeLessThanOrEqual(0.02);
      expect(body.worst).toBeLessThanOrEqual(0.05);
      expect(jointsOutside(surface(character), fit.joints)).toEqual([]);
    });

    it(`${label}: the template's names and parents, finger chains under the hand`, () => {
      const template = templateSkeleton('humanoid', { fingers });
      const names = (bones: { name: string }[]) => bones.map((b) => b.name).sort();
      expect(names([...fit.joints])).toEqual(names([...template.bones]));
      const parent = new Map(fit.joints.map((j) => [j.name, j.parent]));
      for (const finger of fingersOf(fingers))
        for (const side of ['.L', '.R']) {
          expect(parent.get(`${finger}1${side}`)).toBe(`Hand${side}`);
          expect(parent.get(`${finger}3${side}`)).toBe(`${finger}2${side}`);
        }
    });
  }

  it('a mitten asked for fingers gets them by proportion, with a low confidence, inside the hand', () => {
    const c = makeCharacter({ seed: 22, armDrop: 10 });
    const fit = fitSkeleton(surface(c), 'humanoid', { fingers: 5 });
    const fingers = fit.joints.filter((j) => isFinger(j.name));
    expect(fingers).toHaveLength(30);
    for (const j of fingers) expect(j.confidence).toBeLessThan(0.5);
    expect(jointsOutside(surface(c), fit.joints)).toEqual([]);
  });
});

describe('fitSkeleton toes and spine', () => {
  const c = makeCharacter({ seed: 23, armDrop: 40 });
  it('toes off: no Toe bones; spine 3 and 4: the spine bones in order between hips and neck', () => {
    const none = fitSkeleton(surface(c), 'humanoid', { toes: false });
    expect(none.joints.some((j) => j.name.startsWith('Toe'))).toBe(false);
    for (const [spine, names] of [
      [3, ['Spine', 'Chest', 'UpperChest']],
      [4, ['Spine', 'Spine1', 'Chest', 'UpperChest']],
    ] as const) {
      const fit = fitSkeleton(surface(c), 'humanoid', { spine });
      const at = new Map(fit.joints.map((j) => [j.name, j]));
      let below = at.get('Hips')!;
      for (const name of [...names, 'Neck']) {
        const joint = at.get(name)!;
        expect(joint.parent).toBe(below.name);
        expect(joint.at[1]).toBeGreaterThan(below.at[1]);
        below = joint;
      }
      expect(at.get('Shoulder.L')!.parent).toBe('UpperChest');
      expect(jointsOutside(surface(c), fit.joints)).toEqual([]);
    }
  });
});

describe('template options', () => {
  it("five fingers and four spine bones: every finger role found by its name, as retarget's finder reads it", () => {
    const skeleton = templateSkeleton('humanoid', { fingers: 5, spine: 4 });
    const roles = humanoidRoles(skeleton);
    const fingerRoles = HUMANOID_ROLES.filter((r) => /(Thumb|Index|Middle|Ring|Little)/.test(r));
    expect(fingerRoles).toHaveLength(30);
    for (const role of fingerRoles) {
      const found = roles.get(role);
      expect(found, role).toBeDefined();
      expect(found!.by).toBe('name');
    }
    for (const role of ['hips', 'neck', 'head', 'leftHand', 'rightToes']) expect(roles.get(role)).toBeDefined();
  });

  it('the default is what it was: 2 spine bones, toes, no fingers', () => {
    expect(humanoidJoints().map((j) => j.name)).toEqual([
      'Hips',
      'Spine',
      'Chest',
      'Neck',
      'Head',
      'Shoulder',
      'UpperArm',
      'LowerArm',
      'Hand',
      'UpperLeg',
      'LowerLeg',
      'Foot',
      'Toe',
    ]);
  });
});

describe('fitSkeleton facing', () => {
  // The generated character turned about the vertical through its mirror plane: it faces +X, -Z, -X.
  const c = makeCharacter({ seed: 22, armDrop: 10 });
  const turn = (p: ArrayLike<number>, angle: number): [number, number, number] => {
    const o = c.mirrorPoint;
    const x = p[0] - o[0],
      z = p[2] - o[2];
    const cs = Math.cos(angle),
      sn = Math.sin(angle);
    return [o[0] + cs * x + sn * z, p[1], o[2] - sn * x + cs * z];
  };
  const forward = (): [number, number, number] => [-c.mirrorNormal[2], 0, c.mirrorNormal[0]];
  for (const degrees of [90, 180, -90]) {
    it(`turned ${degrees}°: the feet tell which way it faces, and the fit lands within the targets`, () => {
      const angle = (degrees * Math.PI) / 180;
      const positions = new Float32Array(c.primitive.positions.length);
      for (let v = 0; v < positions.length; v += 3)
        positions.set(turn(c.primitive.positions.subarray(v, v + 3), angle), v);
      const fit = fitSkeleton([{ positions, indices: c.primitive.indices }], 'humanoid');
      // The turned forward: a point one unit ahead of the mirror point, turned with the character.
      const o = c.mirrorPoint;
      const tip = turn([o[0] + forward()[0], o[1], o[2] + forward()[2]], angle);
      const dir = [tip[0] - o[0], 0, tip[2] - o[2]];
      expect(fit.frame.z[0] * dir[0] + fit.frame.z[2] * dir[2]).toBeGreaterThan(0.99);
      const shares = fit.joints.map((j) => {
        const t = turn(c.joints.get(j.name)!, angle);
        return Math.hypot(j.at[0] - t[0], j.at[1] - t[1], j.at[2] - t[2]) / c.height;
      });
      expect(shares.reduce((a, b) => a + b, 0) / shares.length).toBeLessThanOrEqual(0.02);
      expect(Math.max(...shares)).toBeLessThanOrEqual(0.05);
    });
  }
});
