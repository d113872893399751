// The weight report and its fixes (issue 19 §3) on hand-written weights whose every line is known by
// construction: which vertex bleeds, which is over the limit, unnormalized, unweighted or tiny, and what each
// fix leaves (closed forms: the remaining weights divided by their sum).
import { describe, expect, it } from 'vitest';
import { EditError, edits, templateSkeleton, weightReport, type RigDocument, type SkinWeights } from '../src/index';

// Joint order of the skin is not the skeleton's, so that a mix-up of joint and bone indices shows.
const JOINTS = ['UpperLeg.R', 'Hand.L', 'Hips', 'Chest', 'Head', 'UpperLeg.L', 'Hand.R', 'Spine'];
const J = Object.fromEntries(JOINTS.map((name, j) => [name, j]));

function weights(influences: 4 | 8, rows: readonly (readonly [string, number][])[]): SkinWeights {
  const joints = new Uint16Array(influences * rows.length);
  const w = new Float32Array(influences * rows.length);
  rows.forEach((row, v) =>
    row.forEach(([name, x], s) => {
      joints[influences * v + s] = J[name];
      w[influences * v + s] = x;
    }),
  );
  return { influences, joints, weights: w };
}

const BODY: [string, number][][] = [
  [['UpperLeg.R', 1]], // 0: fine
  [
    ['UpperLeg.R', 0.9],
    ['Hand.L', 0.1],
  ], // 1: a hand on the right leg: bleed
  [
    ['UpperLeg.R', 0.7],
    ['UpperLeg.L', 0.3],
  ], // 2: the left leg on the right leg: bleed
  [
    ['UpperLeg.R', 0.6],
    ['Hips', 0.4],
  ], // 3: the hip joint: leg and pelvis border
  [
    ['Chest', 0.5],
    ['Head', 0.3],
  ], // 4: sums to 0.8; head and chest border
  [], // 5: unweighted
  [
    ['UpperLeg.R', 0.96],
    ['Hand.L', 0.04],
  ], // 6: foreign but not above 0.05
  [
    ['Hips', 0.995],
    ['Chest', 0.005],
  ], // 7: a tiny weight
  // 8: bleeds; the left leg is below 0.05, until renormalized without the hand
  [
    ['UpperLeg.R', 0.8],
    ['Hand.L', 0.155],
    ['UpperLeg.L', 0.045],
  ],
];
// Five influences, all of limbs that border the pelvis, summing to 1.
const WIDE: [string, number][][] = [
  [
    ['Hips', 0.3],
    ['Chest', 0.2],
    ['UpperLeg.R', 0.2],
    ['UpperLeg.L', 0.2],
    ['Spine', 0.1],
  ],
  [['Hips', 1]],
];

function doc(limit?: 4 | 8): RigDocument {
  const prim = (skin: SkinWeights) => {
    const n = skin.weights.length / skin.influences;
    return {
      vertexCount: n,
      positions: new Float32Array(3 * n),
      normals: null,
      uvs: null,
      indices: null,
      skin,
      morphTargets: [],
      material: -1,
    };
  };
  return {
    name: 'report',
    skeleton: templateSkeleton('humanoid'),
    skins: [
      { name: 'skin', joints: JOINTS, inverseBindMatrices: new Float32Array(16 * JOINTS.length), skeletonRoot: null },
    ],
    meshes: [{ name: 'body', primitives: [prim(weights(4, BODY)), prim(weights(8, WIDE))], morphWeights: [] }],
    instances: [{ node: 'Hips', mesh: 0, skin: 0, morphWeights: null }],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Hips'] }],
    scene: 0,
    ...(limit ? { influenceLimit: limit } : {}),
  };
}

const verticesOf = (set: { parts: readonly { primitive: number; vertices: Uint32Array }[] }, primitive = 0) => [
  ...(set.parts.find((p) => p.primitive === primitive)?.vertices ?? []),
];

/** Vertex v's (bone, weight) pairs with weight > 0, strongest first. */
function row(d: RigDocument, primitive: number, v: number): [string, number][] {
  const w = d.meshes[0].primitives[primitive].skin!;
  const k = w.influences;
  const out: [string, number][] = [];
  for (let s = k * v; s < k * v + k; s++) if (w.weights[s] > 0) out.push([JOINTS[w.joints[s]], w.weights[s]]);
  return out.sort((a, b) => b[1] - a[1]);
}

describe('weightReport', () => {
  const report = weightReport(doc());

  it('lists each bone with the vertices it moves and its bleed into other limbs', () => {
    const line = (bone: string) => report.bones.find((b) => b.bone === bone)!;
    expect(report.bones.map((b) => b.bone)).toEqual([
      'Hips',
      'Spine',
      'Chest',
      'Head',
      'Hand.L',
      'UpperLeg.L',
      'Hand.R',
      'UpperLeg.R',
    ]);
    expect(verticesOf(line('UpperLeg.R').weighted)).toEqual([0, 1, 2, 3, 6, 8]);
    expect(verticesOf(line('UpperLeg.R').weighted, 1)).toEqual([0]);
    expect(line('UpperLeg.R').weighted.count).toBe(7);
    expect(verticesOf(line('Hand.L').bleed)).toEqual([1, 8]);
    expect(verticesOf(line('UpperLeg.L').bleed)).toEqual([2]);
    expect(line('Hips').bleed.count).toBe(0);
    expect(line('Head').bleed.count).toBe(0);
    expect(line('Hand.L').limb).toBe('leftArm');
  });

  it('finds bleed, over-limit, unnormalized, unweighted and tiny vertices, and the bones that deform nothing', () => {
    expect(report.vertexCount).toBe(11);
    expect(verticesOf(report.bleeding)).toEqual([1, 2, 8]);
    expect(report.bleeding.count).toBe(3);
    expect(verticesOf(report.overLimit, 1)).toEqual([0]);
    expect(report.overLimit.count).toBe(1);
    expect(verticesOf(report.unnormalized)).toEqual([4]);
    expect(verticesOf(report.unweighted)).toEqual([5]);
    expect(verticesOf(report.tiny)).toEqual([7]);
    expect(report.idle).toEqual(['Hand.R']);
    expect(report.limit).toBe(4);
  });

  it('counts nothing over the limit when the document allows 8', () => {
    expect(weightReport(doc(8)).overLimit.count).toBe(0);
  });
});

describe('fixWeights', () => {
  it('remove bleed zeroes the foreign limbs and renormalizes, and leaves every other vertex exactly', () => {
    const before = doc();
    const after = edits.fixWeights(before, { kind: 'remove-bleed' });
    expect(row(after, 0, 1)).toEqual([['UpperLeg.R', 1]]);
    expect(row(after, 0, 2)).toEqual([['UpperLeg.R', 1]]);
    // The left leg's 0.045 goes too: renormalized after the hand alone it would be 0.053, bleed again.
    expect(row(after, 0, 8)).toEqual([['UpperLeg.R', 1]]);
    for (const v of [0, 3, 4, 5, 6, 7]) expect(row(after, 0, v)).toEqual(row(before, 0, v));
    expect(weightReport(after).bleeding.count).toBe(0);
    expect(after.meshes[0].primitives[1]).toBe(before.meshes[0].primitives[1]);
    expect(row(before, 0, 1)).toEqual([
      ['UpperLeg.R', Math.fround(0.9)],
      ['Hand.L', Math.fround(0.1)],
    ]);
  });

  it('remove bleed of one bone zeroes its limb where it bleeds, and leaves the other limbs', () => {
    const after = edits.fixWeights(doc(), { kind: 'remove-bleed', bone: 'Hand.L' });
    expect(row(after, 0, 1)).toEqual([['UpperLeg.R', 1]]);
    expect(row(after, 0, 2)).toEqual(row(doc(), 0, 2));
    const [[r, wr], [l, wl]] = row(after, 0, 8);
    expect([r, l]).toEqual(['UpperLeg.R', 'UpperLeg.L']);
    expect(wr).toBeCloseTo(0.8 / 0.845, 6);
    expect(wl).toBeCloseTo(0.045 / 0.845, 6);
    // Now above 0.05, the left leg's weight on vertex 8 is reported under its own bone.
    expect(verticesOf(weightReport(after).bones.find((b) => b.bone === 'UpperLeg.L')!.bleed)).toEqual([2, 8]);
  });

  it('normalize scales to a sum of 1', () => {
    const after = edits.fixWeights(doc(), { kind: 'normalize' });
    const [[a, wa], [b, wb]] = row(after, 0, 4);
    expect([a, b]).toEqual(['Chest', 'Head']);
    expect(wa).toBeCloseTo(0.5 / 0.8, 6);
    expect(wb).toBeCloseTo(0.3 / 0.8, 6);
    expect(weightReport(after).unnormalized.count).toBe(0);
  });

  it('limit keeps the largest four of five, renormalized, in four slots', () => {
    const after = edits.fixWeights(doc(), { kind: 'limit' });
    const skin = after.meshes[0].primitives[1].skin!;
    expect(skin.influences).toBe(4);
    const r = row(after, 1, 0);
    expect(r.map(([b]) => b)).toEqual(['Hips', 'Chest', 'UpperLeg.R', 'UpperLeg.L']);
    expect(r[0][1]).toBeCloseTo(0.3 / 0.9, 6);
    for (const [, w] of r.slice(1)) expect(w).toBeCloseTo(0.2 / 0.9, 6);
    expect(row(after, 1, 1)).toEqual([['Hips', 1]]);
    expect(weightReport(after).overLimit.count).toBe(0);
  });

  it('clean drops the tiny weight beside a larger one', () => {
    const after = edits.fixWeights(doc(), { kind: 'clean' });
    expect(row(after, 0, 7)).toEqual([['Hips', 1]]);
    expect(row(after, 0, 6)).toEqual(row(doc(), 0, 6));
  });

  it('returns the document itself when there is nothing to fix', () => {
    const fixed = edits.fixWeights(doc(), { kind: 'remove-bleed' });
    expect(edits.fixWeights(fixed, { kind: 'remove-bleed' })).toBe(fixed);
    const eight = doc(8);
    expect(edits.fixWeights(eight, { kind: 'limit' })).toBe(eight);
  });

  it('refuses a bone no skin has, or a bad threshold, with an EditError naming it', () => {
    const d = doc();
    expect(() => edits.fixWeights(d, { kind: 'remove-bleed', bone: 'Tail' })).toThrow(EditError);
    expect(() => edits.fixWeights(d, { kind: 'remove-bleed', bone: 'Tail' })).toThrow(/"Tail"/);
    expect(() => edits.fixWeights(d, { kind: 'clean', threshold: 2 })).toThrow(/threshold 2/);
  });
});
