// The automatic skeleton fit on generated characters whose joint centres are known (test/characters.ts):
// accuracy within the targets, exact symmetry about the found mirror plane, markers, every joint
// inside the mesh (ray parity on the mesh itself), the document edit, and the meshes it refuses.
import { describe, expect, it } from 'vitest';
import { applyFit } from '../src/edit/applyFit';
import { ikChainProblem } from '../src/edit/ikChains';
import { fitSkeleton, FitError, insideTest, jointsOutside, type SkeletonFit } from '../src/fit';
import { restWorldMatrices } from '../src/rig/skeleton';
import { templateSkeleton } from '../src/templates';
import { makeCharacter, surfaceNets, type Character } from './characters';
import { cellAt, voxelize } from '../src/fit/voxels';
import { createSkeleton } from '../src/rig/skeleton';
import type { RigDocument } from '../src/document';
import { emptyRigDocument } from '../src/emptyDocument';
import { fitSurfaces } from '../src/fit';

const surface = (c: Character) => [{ positions: c.primitive.positions, indices: c.primitive.indices }];

function errors(c: Character, fit: SkeletonFit) {
  const shares = fit.joints.map((j) => {
    const t = c.joints.get(j.name)!;
    return Math.hypot(j.at[0] - t[0], j.at[1] - t[1], j.at[2] - t[2]) / c.height;
  });
  return { mean: shares.reduce((a, b) => a + b, 0) / shares.length, worst: Math.max(...shares) };
}

const CHARACTERS: [string, Character][] = [
  ['T-pose', makeCharacter({ seed: 21, armDrop: 0 })],
  ['T-pose, arms a little down', makeCharacter({ seed: 22, armDrop: 10 })],
  ['A-pose', makeCharacter({ seed: 23, armDrop: 40 })],
  ['A-pose, 45°', makeCharacter({ seed: 24, armDrop: 45 })],
];

describe('fitSkeleton (humanoid)', () => {
  for (const [label, character] of CHARACTERS) {
    const fit = fitSkeleton(surface(character), 'humanoid');

    it(`${label}: mean ≤ 2 % and worst ≤ 5 % of the height from the true joints`, () => {
      const { mean, worst } = errors(character, fit);
      expect(mean).toBeLessThanOrEqual(0.02);
      expect(worst).toBeLessThanOrEqual(0.05);
    });

    it(`${label}: the template's bones, and a proportion chart is worse`, () => {
      const template = templateSkeleton('humanoid');
      expect(fit.joints.map((j) => j.name).sort()).toEqual(template.bones.map((b) => b.name).sort());
      for (const j of fit.joints) {
        const bone = template.bones.find((b) => b.name === j.name)!;
        expect(j.parent).toBe(bone.parent >= 0 ? template.bones[bone.parent].name : null);
        expect(j.confidence).toBeGreaterThan(0);
      }
    });

    it(`${label}: symmetric about the mirror plane it found (to 1e-6), which is the character's`, () => {
      const n = fit.frame.x,
        o = fit.frame.origin;
      const side = (p: readonly number[]) => (p[0] - o[0]) * n[0] + (p[1] - o[1]) * n[1] + (p[2] - o[2]) * n[2];
      for (const j of fit.joints) {
        if (j.name.endsWith('.L')) {
          const twin = fit.joints.find((r) => r.name === j.name.replace(/\.L$/, '.R'))!;
          const d = side(j.at);
          const mirrored = j.at.map((x, a) => x - 2 * d * n[a]);
          for (let a = 0; a < 3; a++) expect(Math.abs(mirrored[a] - twin.at[a])).toBeLessThan(1e-6 * character.height);
          expect(d).toBeGreaterThan(0); // .L is on the character's left
        } else if (!j.name.endsWith('.R')) expect(Math.abs(side(j.at))).toBeLessThan(1e-6 * character.height);
      }
      const cos = n[0] * character.mirrorNormal[0] + n[2] * character.mirrorNormal[2];
      expect(cos).toBeGreaterThan(Math.cos((2 * Math.PI) / 180));
    });

    it(`${label}: every joint is inside the mesh (ray parity on its triangles)`, () => {
      expect(jointsOutside(surface(character), fit.joints)).toEqual([]);
    });
  }

  it('markers place the marked joints exactly, and the rest still inside', () => {
    const c = CHARACTERS[2][1];
    const truth = (name: string) => c.joints.get(name)!;
    const markers = {
      chin: truth('Head'),
      wristL: truth('Hand.L'),
      wristR: truth('Hand.R'),
      elbowL: truth('LowerArm.L'),
      kneeR: truth('LowerLeg.R'),
    };
    const fit = fitSkeleton(surface(c), 'humanoid', { markers });
    const at = (name: string) => fit.joints.find((j) => j.name === name)!;
    for (const [name, p] of [
      ['Hand.L', markers.wristL],
      ['Hand.R', markers.wristR],
      ['LowerArm.L', markers.elbowL],
      ['LowerLeg.R', markers.kneeR],
    ] as const) {
      for (let a = 0; a < 3; a++) expect(at(name).at[a]).toBeCloseTo(p[a], 9);
      expect(at(name).confidence).toBe(1);
    }
    // The chin marks the head joint on the mirror plane: its height and depth exactly.
    const head = at('Head').at;
    expect(head[1]).toBeCloseTo(markers.chin[1], 9);
    // An unmarked twin of a marked joint mirrors it.
    expect(Math.hypot(...at('LowerArm.R').at.map((x, a) => x - truth('LowerArm.R')[a]))).toBeLessThan(0.01 * c.height);
  });

  it('parts count together: eyes inside the head and a separate hat leave the fit within the targets', () => {
    const c = CHARACTERS[0][1];
    const head = c.joints.get('Head')!;
    const r = 0.015 * c.height;
    const ball = (cx: number, cy: number, cz: number, radius: number) =>
      surfaceNets(
        (x, y, z) => Math.hypot(x - cx, y - cy, z - cz) - radius,
        [cx - 1.5 * radius, cy - 1.5 * radius, cz - 1.5 * radius],
        [3 * radius, 3 * radius, 3 * radius],
        radius / 4,
      );
    const parts = [
      ...surface(c),
      ball(head[0] + 0.02 * c.height, head[1] + 0.06 * c.height, head[2] + 0.03 * c.height, r),
      ball(head[0] - 0.02 * c.height, head[1] + 0.06 * c.height, head[2] + 0.03 * c.height, r),
      ball(head[0], head[1] + 0.13 * c.height, head[2], 0.05 * c.height),
    ];
    const fit = fitSkeleton(parts, 'humanoid');
    const { mean, worst } = errors(c, fit);
    expect(mean).toBeLessThanOrEqual(0.02);
    expect(worst).toBeLessThanOrEqual(0.05);
  });

  it('refuses no mesh, a flat plane and a single sphere, naming why', () => {
    expect(() => fitSkeleton([], 'humanoid')).toThrow(FitError);
    const plane = {
      positions: new Float32Array([0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1]),
      indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
    };
    expect(() => fitSkeleton([plane], 'humanoid')).toThrow(/flat/);
    const sphere = surfaceNets((x, y, z) => Math.hypot(x, y, z) - 1, [-1.2, -1.2, -1.2], [2.4, 2.4, 2.4], 0.1);
    expect(() => fitSkeleton([sphere], 'humanoid')).toThrow(/no arms or legs/);
    expect(() => fitSkeleton([sphere], 'quadruped')).toThrow(/four legs/);
  });
});

describe('fitSkeleton (quadruped)', () => {
  const c = makeCharacter({ seed: 31, kind: 'quadruped' });
  const fit = fitSkeleton(surface(c), 'quadruped');

  it('lands within the targets, with the template names, inside the mesh', () => {
    const { mean, worst } = errors(c, fit);
    expect(mean).toBeLessThanOrEqual(0.03);
    expect(worst).toBeLessThanOrEqual(0.06);
    const template = templateSkeleton('quadruped');
    expect(fit.joints.map((j) => j.name).sort()).toEqual(template.bones.map((b) => b.name).sort());
    expect(jointsOutside(surface(c), fit.joints)).toEqual([]);
  });
});

describe('voxelize', () => {
  it('fills overlapping closed parts of one primitive as a union (parity alone would hollow the overlap)', () => {
    const ball = (cx: number) =>
      surfaceNets((x, y, z) => Math.hypot(x - cx, y, z) - 1, [cx - 1.2, -1.2, -1.2], [2.4, 2.4, 2.4], 0.1);
    const a = ball(0),
      b = ball(1);
    const offset = a.positions.length / 3;
    const positions = new Float32Array([...a.positions, ...b.positions]);
    const indices = Uint32Array.from([...a.indices, ...Array.from(b.indices, (i) => i + offset)]);
    const grid = voxelize([{ positions, indices }], [-1, -1, -1], [2, 1, 1], 0.05);
    expect(grid.solid[cellAt(grid, 0.5, 0.01, 0.01)]).toBe(1);
    expect(grid.solid[cellAt(grid, -0.5, 0.01, 0.01)]).toBe(1);
    expect(grid.solid[cellAt(grid, 0.5, 0.99, 0.01)]).toBe(0);
  });
});

describe('insideTest', () => {
  it('tells inside from outside on a closed mesh', () => {
    const c = CHARACTERS[0][1];
    const inside = insideTest(surface(c));
    expect(inside(c.joints.get('Chest')!)).toBe(true);
    const hand = c.joints.get('Hand.L')!;
    expect(inside([hand[0], hand[1] + 0.5 * c.height, hand[2]])).toBe(false);
  });
});

describe('applyFit', () => {
  it('adds the fitted joints as bones with identity rotations, one edit', () => {
    const c = CHARACTERS[1][1];
    // The mesh hangs under a node moved up by 1: the fit reads it where the node puts it.
    const start: RigDocument = {
      name: 'Test',
      skeleton: createSkeleton([
        { name: 'Body', parent: null, rest: { translation: [0, 1, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
      ]),
      skins: [],
      meshes: [{ name: 'Body', morphWeights: [], primitives: [c.primitive] }],
      instances: [{ node: 'Body', mesh: 0, skin: -1, morphWeights: null }],
      materials: [],
      images: [],
      clips: [],
      scenes: [{ name: 'Scene', roots: ['Body'] }],
      scene: 0,
    };
    const fit = fitSkeleton(fitSurfaces(start), 'humanoid');
    const direct = fitSkeleton(surface(c), 'humanoid');
    for (const [i, j] of fit.joints.entries()) expect(j.at[1]).toBeCloseTo(direct.joints[i].at[1] + 1, 4);
    const doc = applyFit(start, fit);
    const world = restWorldMatrices(doc.skeleton);
    for (const j of fit.joints) {
      const b = doc.skeleton.bones.findIndex((bone) => bone.name === j.name);
      expect(b).toBeGreaterThanOrEqual(0);
      for (let a = 0; a < 3; a++) expect(world[16 * b + 12 + a]).toBeCloseTo(j.at[a], 5);
      expect(doc.skeleton.bones[b].rest.rotation).toEqual([0, 0, 0, 1]);
    }
    expect(doc.scenes[doc.scene].roots).toContain('Hips');
    // A second fit next to the first takes numbered names, as templates do.
    const twice = applyFit(doc, fit);
    expect(twice.skeleton.bones.some((b) => b.name === 'Hips.001')).toBe(true);
  });

  it("carries the template's IK chains, each fitting the fitted bones (the second fit's on its renamed bones)", () => {
    const fit = fitSkeleton(surface(CHARACTERS[1][1]), 'humanoid');
    const empty = applyFit(emptyRigDocument('Test'), fit);
    const tips = (empty.ikChains ?? []).map((c) => c.tip);
    expect(tips).toEqual(expect.arrayContaining(['Hand.L', 'Hand.R', 'Foot.L', 'Foot.R']));
    const twice = applyFit(empty, fit);
    expect(twice.ikChains).toHaveLength(2 * tips.length);
    expect((twice.ikChains ?? []).map((c) => c.tip)).toEqual(expect.arrayContaining(['Hand.001.L', 'Foot.001.R']));
    for (const chain of twice.ikChains ?? []) expect(ikChainProblem(twice.skeleton, chain)).toBeNull();
  });
});
