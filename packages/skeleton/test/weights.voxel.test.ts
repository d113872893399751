// Geodesic voxel binding (issue 19): the solid against closed-form volumes, distances through the solid rather
// than the air, a part inside the body rigid to its bone, a shell following the surface under it, progress,
// cancel and bad input; and the automatic choice between bone heat and voxels, measured with bleed.ts.
import { describe, expect, it } from 'vitest';
import {
  CancelledError,
  computeAutomaticWeights,
  computeVoxelWeights,
  edits,
  limbsOfJoints,
  measureBleed,
  voxelizeSolid,
  WeightsInputError,
  type BindInput,
  type BoneSegment,
  type SkinWeights,
} from '../src/index';
import { surfaceNets, type V3 } from './characters';
import { makeMessyCharacter } from './messyCharacter';

type Field = (x: number, y: number, z: number) => number;
const capsule =
  (a: V3, b: V3, r: number): Field =>
  (x, y, z) => {
    const d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const p = [x - a[0], y - a[1], z - a[2]];
    const l2 = d[0] ** 2 + d[1] ** 2 + d[2] ** 2;
    const t = l2 > 0 ? Math.min(1, Math.max(0, (p[0] * d[0] + p[1] * d[1] + p[2] * d[2]) / l2)) : 0;
    return Math.hypot(p[0] - d[0] * t, p[1] - d[1] * t, p[2] - d[2] * t) - r;
  };
const union =
  (...fields: Field[]): Field =>
  (x, y, z) =>
    Math.min(...fields.map((f) => f(x, y, z)));
const mesh = (field: Field, min: V3, max: V3, cell: number) =>
  surfaceNets(field, min, [max[0] - min[0], max[1] - min[1], max[2] - min[2]], cell);

/** Several meshes as one bind input. */
function input(parts: { positions: Float32Array; indices: Uint32Array }[], bones: BoneSegment[]): BindInput {
  const positions = new Float32Array(parts.reduce((n, p) => n + p.positions.length, 0));
  const indices = new Uint32Array(parts.reduce((n, p) => n + p.indices.length, 0));
  let v = 0,
    i = 0;
  for (const p of parts) {
    positions.set(p.positions, 3 * v);
    indices.set(
      p.indices.map((x) => x + v),
      i,
    );
    v += p.positions.length / 3;
    i += p.indices.length;
  }
  return { positions, indices, bones };
}

const weightOf = (w: SkinWeights, v: number, joint: number) => {
  let s = 0;
  for (let k = 0; k < w.influences; k++)
    if (w.joints[w.influences * v + k] === joint) s += w.weights[w.influences * v + k];
  return s;
};

describe('voxelizeSolid', () => {
  it('fills a closed sphere to its volume, and leaves an open cap hollow', () => {
    const r = 0.5;
    const sphere = mesh(capsule([0, 0, 0], [0, 0, 0], r), [-0.6, -0.6, -0.6], [0.6, 0.6, 0.6], 0.025);
    const grid = voxelizeSolid(sphere.positions, sphere.positions.length / 3, sphere.indices, 50);
    const h = grid.size;
    const volume = grid.solid.reduce((n, x) => n + x, 0) * h ** 3;
    // Surface voxels reach at most a voxel's diagonal out of the sphere, the filled ones lie inside it.
    expect(volume).toBeGreaterThan((4 / 3) * Math.PI * r ** 3 * 0.97);
    expect(volume).toBeLessThan((4 / 3) * Math.PI * (r + Math.sqrt(3) * h) ** 3);

    // The same sphere cut open below its equator: the outside flows in, only the sheet is solid.
    const cap = { positions: sphere.positions, indices: sphere.indices.filter(() => true) };
    const kept: number[] = [];
    for (let t = 0; t < cap.indices.length; t += 3) {
      const low = [0, 1, 2].some((c) => sphere.positions[3 * cap.indices[t + c] + 1] < 0.1);
      if (!low) kept.push(cap.indices[t], cap.indices[t + 1], cap.indices[t + 2]);
    }
    const open = voxelizeSolid(sphere.positions, sphere.positions.length / 3, Uint32Array.from(kept), 50);
    const solid = open.solid.reduce((n, x) => n + x, 0);
    const surface = open.surface.reduce((n, x) => n + x, 0);
    expect(solid).toBe(surface);
  });
});

describe('computeVoxelWeights', () => {
  it('measures through the solid: two tubes 2 cm apart through the air share no weight above their join', () => {
    // A U: two upright tubes joined at the bottom; through the air the other tube's bone is 7 cm from the inner
    // side, through the solid over a metre.
    const u = mesh(
      union(
        capsule([-0.06, 0.05, 0], [-0.06, 1, 0], 0.05),
        capsule([0.06, 0.05, 0], [0.06, 1, 0], 0.05),
        capsule([-0.06, 0.05, 0], [0.06, 0.05, 0], 0.05),
      ),
      [-0.15, -0.05, -0.1],
      [0.15, 1.1, 0.1],
      0.01,
    );
    const bones: BoneSegment[] = [
      { name: 'left', head: [-0.06, 0.05, 0], tail: [-0.06, 1, 0] },
      { name: 'right', head: [0.06, 0.05, 0], tail: [0.06, 1, 0] },
    ];
    const w = computeVoxelWeights(input([u], bones), { resolution: 160 });
    const P = u.positions;
    let checked = 0;
    for (let v = 0; v < P.length / 3; v++) {
      if (P[3 * v + 1] < 0.4) continue;
      const own = P[3 * v] < 0 ? 0 : 1;
      expect(weightOf(w, v, 1 - own)).toBe(0);
      checked++;
    }
    expect(checked).toBeGreaterThan(500);
  });

  it("measures in units of each bone's depth: a thin arm resting on a thick torso owns none of its skin", () => {
    // A torso 15 cm thick round its bone and an arm 3 cm thick round its own, touching the torso's side at
    // x = 0.15. Through the solid the torso's skin 6 cm from the contact is nearer the arm's bone (≈ 9 cm) than
    // its own (15 cm); in units of depth it is 1 from the spine and about 3 from the arm.
    const torso = capsule([0, 0, 0], [0, 0.6, 0], 0.15);
    const arm = capsule([0.18, 0.05, 0], [0.18, 0.55, 0], 0.03);
    const body = mesh(union(torso, arm), [-0.2, -0.2, -0.2], [0.25, 0.8, 0.2], 0.01);
    const bones: BoneSegment[] = [
      { name: 'spine', head: [0, 0, 0], tail: [0, 0.6, 0] },
      { name: 'arm', head: [0.18, 0.05, 0], tail: [0.18, 0.55, 0] },
    ];
    const w = computeVoxelWeights(input([body], bones));
    const P = body.positions;
    let checked = 0;
    for (let v = 0; v < P.length / 3; v++) {
      const [x, y, z] = [P[3 * v], P[3 * v + 1], P[3 * v + 2]];
      if (y < 0.1 || y > 0.5 || Math.abs(torso(x, y, z)) > 0.01) continue; // the torso's skin, clear of the caps
      if (Math.hypot(x - 0.15, z) < 0.06) continue; // the contact and 6 cm round it
      expect(weightOf(w, v, 1)).toBeLessThan(0.05);
      checked++;
    }
    expect(checked).toBeGreaterThan(300);
  });

  it('binds an eye sunk into the head rigid to the head, and a sleeve around an arm like the arm under it', () => {
    const head = mesh(
      union(capsule([0, 0.8, 0], [0, 0.95, 0], 0.04), capsule([0, 1, 0], [0, 1, 0], 0.1)),
      [-0.15, 0.7, -0.15],
      [0.15, 1.15, 0.15],
      0.01,
    );
    const eye = mesh(
      capsule([0.03, 1.02, 0.09], [0.03, 1.02, 0.09], 0.015),
      [0, 0.99, 0.06],
      [0.06, 1.05, 0.12],
      0.005,
    );
    // An arm along +X bending at x = 0.5, and a sleeve 3 cm out, open at both ends (x = 0.2 and x = 0.8).
    const arm = mesh(capsule([0.1, 0, 0], [0.9, 0, 0], 0.05), [0, -0.1, -0.1], [1, 0.1, 0.1], 0.01);
    const sleeveFull = mesh(capsule([0.1, 0, 0], [0.9, 0, 0], 0.08), [0, -0.15, -0.15], [1, 0.15, 0.15], 0.01);
    const keptTriangles: number[] = [];
    for (let t = 0; t < sleeveFull.indices.length; t += 3) {
      const xs = [0, 1, 2].map((c) => sleeveFull.positions[3 * sleeveFull.indices[t + c]]);
      if (xs.every((x) => x > 0.2 && x < 0.8)) keptTriangles.push(...sleeveFull.indices.subarray(t, t + 3));
    }
    const sleeve = { positions: sleeveFull.positions, indices: Uint32Array.from(keptTriangles) };
    const bones: BoneSegment[] = [
      { name: 'neck', head: [0, 0.8, 0], tail: [0, 0.95, 0] },
      { name: 'head', head: [0, 0.95, 0], tail: [0, 1.1, 0] },
      { name: 'upper', head: [0.1, 0, 0], tail: [0.5, 0, 0] },
      { name: 'fore', head: [0.5, 0, 0], tail: [0.9, 0, 0] },
    ];
    const all = input([head, eye, arm, sleeve], bones);
    const w = computeVoxelWeights(all);
    const first = (k: number) => [head, eye, arm, sleeve].slice(0, k).reduce((n, p) => n + p.positions.length / 3, 0);
    for (let v = first(1); v < first(2); v++) expect(weightOf(w, v, 1)).toBeGreaterThan(0.95);

    const P = all.positions;
    let checked = 0;
    for (let v = first(3); v < first(4); v++) {
      const x = P[3 * v];
      if (!sleeve.indices.includes(v - first(3))) continue;
      // The arm's vertex nearest to this one, straight in.
      let best = -1,
        bestD = Infinity;
      for (let a = first(2); a < first(3); a++) {
        const d = Math.hypot(P[3 * a] - x, P[3 * a + 1] - P[3 * v + 1], P[3 * a + 2] - P[3 * v + 2]);
        if (d < bestD) {
          bestD = d;
          best = a;
        }
      }
      for (const bone of [2, 3]) expect(Math.abs(weightOf(w, v, bone) - weightOf(w, best, bone))).toBeLessThan(0.1);
      checked++;
      if (checked > 300) break;
    }
    expect(checked).toBeGreaterThan(100);
  });

  it('reports progress per bone, stops on cancel, and refuses input no bind can mean', () => {
    const blob = mesh(capsule([0, 0, 0], [0, 1, 0], 0.1), [-0.2, -0.2, -0.2], [0.2, 1.2, 0.2], 0.04);
    const bones: BoneSegment[] = [
      { name: 'a', head: [0, 0, 0], tail: [0, 0.5, 0] },
      { name: 'b', head: [0, 0.5, 0], tail: [0, 1, 0] },
      { name: 'c', head: [0, 1, 0], tail: [0, 1.2, 0] },
    ];
    const calls: [number, number][] = [];
    computeVoxelWeights(input([blob], bones), { onProgress: (j, n) => calls.push([j, n]) });
    expect(calls).toEqual([
      [0, 3],
      [1, 3],
      [2, 3],
    ]);
    const signal = { aborted: false };
    expect(() =>
      computeVoxelWeights(input([blob], bones), { signal, onProgress: () => (signal.aborted = true) }),
    ).toThrow(CancelledError);
    expect(() => computeVoxelWeights(input([blob], []))).toThrow(WeightsInputError);
    // A NaN vertex (a broken exporter) binds like any other: valid weights, nothing thrown.
    const broken = input([blob], bones);
    broken.positions[0] = NaN;
    const w = computeVoxelWeights(broken);
    for (let v = 0; v < broken.positions.length / 3; v++) {
      const sum = [0, 1, 2, 3].reduce((s, k) => s + w.weights[4 * v + k], 0);
      expect(sum).toBeCloseTo(1, 5);
    }
  });
});

describe('the automatic choice (edits.bindWeights "automatic")', () => {
  const character = makeMessyCharacter({ resolution: 40 });
  const target = edits.bindTarget(character.document, 0);
  const limbs = limbsOfJoints(character.document.skeleton, target.joints);
  const bleed = (w: SkinWeights) => measureBleed(w, limbs).bleeding.length;

  it('takes voxels on the parts where heat bleeds badly: far less bleed than heat, the jacket as voxels bind it', () => {
    const heat = edits.bindWeights(target, 'heat');
    const voxel = edits.bindWeights(target, 'voxel');
    const chosen = edits.bindWeights(target, 'automatic');
    expect(bleed(voxel)).toBeLessThan(0.2 * bleed(heat));
    expect(bleed(chosen)).toBeLessThan(0.6 * bleed(heat));
    const jacket = character.parts.find((p) => p.name === 'jacket')!;
    const inJacket = (w: SkinWeights) =>
      measureBleed(w, limbs).bleeding.filter(
        (v) => v >= jacket.firstVertex && v < jacket.firstVertex + jacket.vertexCount,
      ).length;
    expect(inJacket(heat)).toBeGreaterThan(0.3 * jacket.vertexCount);
    expect(inJacket(chosen)).toBe(inJacket(voxel));
    expect(measureBleed(chosen, limbs).unweighted).toBe(0);
  });

  it('is bone heat exactly where no limb is known', () => {
    const unknown = { ...target, jointLimbs: undefined };
    const heat = computeAutomaticWeights(target.input);
    const chosen = edits.bindWeights(unknown, 'automatic');
    expect(chosen.joints).toEqual(heat.joints);
    expect(chosen.weights).toEqual(heat.weights);
  });
});
