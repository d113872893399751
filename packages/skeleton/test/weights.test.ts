import { describe, expect, it } from 'vitest';
import type { SkinWeights } from '../src/mesh/mesh.types';
import type { Vec3 } from '../src/rig/transform';
import {
  boneSegmentsFromSkeleton,
  CancelledError,
  computeAutomaticWeights,
  computeNearestBoneWeights,
  prepareBindInput,
  cotangentLaplacian,
  createPcgWorkspace,
  csrFromDense,
  emptyWeights,
  incompleteCholesky,
  inverseDiagonal,
  jacobiPreconditioner,
  solvePcg,
  weldByPosition,
  WeightsInputError,
  type BindInput,
  type BoneSegment,
} from '../src/weights';

const AROUND = 24;
const RINGS = 40;
const COLS = AROUND + 1; // the seam column is duplicated, as a UV seam would split it

/** A closed cylinder of radius 0.2 along +Y from 0 to 2, RINGS+1 rings, seam vertices split, capped by fans. */
function tube(): { positions: number[]; indices: number[] } {
  const positions: number[] = [];
  const indices: number[] = [];
  for (let r = 0; r <= RINGS; r++) {
    for (let a = 0; a <= AROUND; a++) {
      const t = (2 * Math.PI * a) / AROUND;
      positions.push(0.2 * Math.cos(t), (2 * r) / RINGS, 0.2 * Math.sin(t));
    }
  }
  for (let r = 0; r < RINGS; r++) {
    for (let a = 0; a < AROUND; a++) {
      const i = r * COLS + a;
      indices.push(i, i + COLS, i + 1, i + 1, i + COLS, i + COLS + 1);
    }
  }
  const bottom = positions.length / 3;
  positions.push(0, 0, 0);
  const top = positions.length / 3;
  positions.push(0, 2, 0);
  for (let a = 0; a < AROUND; a++) {
    indices.push(bottom, a, a + 1);
    indices.push(top, RINGS * COLS + a + 1, RINGS * COLS + a);
  }
  return { positions, indices };
}

/** A closed axis-aligned box (8 corners, 12 triangles) appended to a mesh. */
function addBox(mesh: { positions: number[]; indices: number[] }, centre: Vec3, half: number): void {
  const base = mesh.positions.length / 3;
  for (let i = 0; i < 8; i++) {
    mesh.positions.push(
      centre[0] + (i & 1 ? half : -half),
      centre[1] + (i & 2 ? half : -half),
      centre[2] + (i & 4 ? half : -half),
    );
  }
  const quads = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
  ];
  for (const [a, b, c, d] of quads) mesh.indices.push(base + a, base + b, base + c, base + a, base + c, base + d);
}

/**
 * A cylinder appended to a mesh: from `start` along +X or +Y for `length`, `rings` + 1 rings of
 * AROUND vertices, closed by fans unless `capped` is false. Parts built this way overlap without sharing vertices, as the parts of
 * many game characters do.
 */
function addCylinder(
  mesh: { positions: number[]; indices: number[] },
  start: Vec3,
  axis: 'x' | 'y',
  length: number,
  radius: number,
  rings: number,
  capped = true,
): void {
  const base = mesh.positions.length / 3;
  const point = (along: number, u: number, w: number): Vec3 =>
    axis === 'y' ? [start[0] + u, start[1] + along, start[2] + w] : [start[0] + along, start[1] + u, start[2] + w];
  for (let r = 0; r <= rings; r++) {
    for (let a = 0; a < AROUND; a++) {
      const t = (2 * Math.PI * a) / AROUND;
      mesh.positions.push(...point((length * r) / rings, radius * Math.cos(t), radius * Math.sin(t)));
    }
  }
  // Winding so that normals point outwards for axis y (for x the mirror image: the solver does not care).
  for (let r = 0; r < rings; r++) {
    for (let a = 0; a < AROUND; a++) {
      const i = base + r * AROUND + a,
        j = base + r * AROUND + ((a + 1) % AROUND);
      mesh.indices.push(i, i + AROUND, j, j, i + AROUND, j + AROUND);
    }
  }
  if (!capped) return;
  const bottom = mesh.positions.length / 3;
  mesh.positions.push(...point(0, 0, 0));
  const top = bottom + 1;
  mesh.positions.push(...point(length, 0, 0));
  for (let a = 0; a < AROUND; a++) {
    const b = (a + 1) % AROUND;
    mesh.indices.push(bottom, base + a, base + b);
    mesh.indices.push(top, base + rings * AROUND + b, base + rings * AROUND + a);
  }
}

const TWO_BONES: BoneSegment[] = [
  { name: 'lower', head: [0, 0, 0], tail: [0, 1, 0] },
  { name: 'upper', head: [0, 1, 0], tail: [0, 2, 0] },
];

function input(mesh: { positions: number[]; indices: number[] }, bones = TWO_BONES): BindInput {
  return { positions: Float32Array.from(mesh.positions), indices: Uint32Array.from(mesh.indices), bones };
}

/** Weight of joint j at vertex v. */
function weightOf(w: SkinWeights, v: number, j: number): number {
  let s = 0;
  for (let k = 0; k < w.influences; k++) if (w.joints[w.influences * v + k] === j) s += w.weights[w.influences * v + k];
  return s;
}

function expectValid(w: SkinWeights, vertexCount: number, jointCount: number): void {
  expect(w.influences).toBe(4);
  expect(w.joints.length).toBe(4 * vertexCount);
  expect(w.weights.length).toBe(4 * vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    let sum = 0;
    for (let k = 0; k < 4; k++) {
      const x = w.weights[4 * v + k];
      expect(Number.isFinite(x), `vertex ${v} weight ${k} is ${x}`).toBe(true);
      expect(x).toBeGreaterThanOrEqual(0);
      if (x > 0) expect(w.joints[4 * v + k]).toBeLessThan(jointCount);
      sum += x;
    }
    expect(Math.abs(sum - 1), `vertex ${v} sums to ${sum}`).toBeLessThan(1e-5);
  }
}

/** Mean weight of joint j over the ring r of the tube (its AROUND distinct vertices). */
function ringWeight(w: SkinWeights, r: number, j: number): number {
  let s = 0;
  for (let a = 0; a < AROUND; a++) s += weightOf(w, r * COLS + a, j);
  return s / AROUND;
}

describe('a mesh with vertices whose positions are not numbers (a broken exporter)', () => {
  const mesh = tube();
  const clean = input(mesh);
  const broken = input(mesh);
  const bad = [0, 7, 40];
  for (const v of bad) broken.positions.set([NaN, Infinity, NaN], 3 * v);
  const vertexCount = mesh.positions.length / 3;

  it('prepares a bind input with those vertices at the centre and their triangles left out', () => {
    const prepared = prepareBindInput(broken);
    expect(prepared.invalidVertices).toBe(bad.length);
    expect(prepared.input.positions.every(Number.isFinite)).toBe(true);
    for (const i of prepared.input.indices!) expect(bad).not.toContain(i);
    expect(prepareBindInput(clean).input).toBe(clean); // clean input passes through untouched
  });

  for (const [name, bind] of [
    ['automatic', computeAutomaticWeights],
    ['nearest bone', computeNearestBoneWeights],
  ] as const) {
    it(`binds by ${name} without failing, and the other vertices weigh almost as on the clean mesh`, () => {
      const weights = bind(broken);
      expectValid(weights, vertexCount, 2);
      const reference = bind(clean);
      let worst = 0;
      for (let v = 0; v < vertexCount; v++) {
        if (bad.includes(v)) continue;
        worst = Math.max(worst, Math.abs(weightOf(weights, v, 0) - weightOf(reference, v, 0)));
      }
      expect(worst).toBeLessThan(0.1);
    });
  }
});

describe('computeAutomaticWeights on a two-bone tube', () => {
  const mesh = tube();
  const bind = input(mesh);
  const vertexCount = mesh.positions.length / 3;
  const weights = computeAutomaticWeights(bind);

  it('gives every vertex at most 4 influences summing to 1, no NaN', () => {
    expectValid(weights, vertexCount, 2);
  });

  it('bends smoothly at the joint: the lower bone fades monotonically along the axis', () => {
    const profile = Array.from({ length: RINGS + 1 }, (_, r) => ringWeight(weights, r, 0));
    for (let r = 1; r <= RINGS; r++) expect(profile[r]).toBeLessThanOrEqual(profile[r - 1] + 1e-4);
    expect(profile[1]).toBeGreaterThan(0.95); // near the lower bone's far end
    expect(profile[RINGS - 1]).toBeLessThan(0.05); // near the upper bone's far end
    expect(Math.abs(profile[RINGS / 2] - 0.5)).toBeLessThan(0.05); // at the joint
    // Smooth, not a step: one tube radius (4 rings) from the joint both bones still share the ring,
    // and 2½ radii away the blend has ended (as an artist blends over about a limb's width).
    expect(profile[RINGS / 2 - 4]).toBeGreaterThan(0.8);
    expect(profile[RINGS / 2 - 4]).toBeLessThan(0.97);
    expect(profile[RINGS / 2 + 4]).toBeGreaterThan(0.03);
    expect(profile[RINGS / 2 + 4]).toBeLessThan(0.2);
    expect(profile[RINGS / 2 - 10]).toBeGreaterThan(0.99);
    expect(profile[RINGS / 2 + 10]).toBeLessThan(0.01);
    // Symmetric about the joint, as the tube is.
    for (let r = 0; r <= RINGS; r++) expect(Math.abs(profile[r] + profile[RINGS - r] - 1)).toBeLessThan(0.02);
  });

  it('gives both copies of a seam vertex the same weights', () => {
    for (let r = 0; r <= RINGS; r++) {
      const a = r * COLS,
        b = r * COLS + AROUND;
      for (let k = 0; k < 4; k++) {
        expect(weights.joints[4 * b + k]).toBe(weights.joints[4 * a + k]);
        expect(weights.weights[4 * b + k]).toBe(weights.weights[4 * a + k]);
      }
    }
  });

  it('solving each bone on its local region matches solving the whole mesh', () => {
    const full = computeAutomaticWeights(bind, { regionRadius: Infinity });
    for (let v = 0; v < vertexCount; v++) {
      for (const j of [0, 1]) expect(Math.abs(weightOf(full, v, j) - weightOf(weights, v, j))).toBeLessThan(1e-3);
    }
  });

  it('reports progress per bone', () => {
    const calls: [number, number][] = [];
    computeAutomaticWeights(bind, { onProgress: (j, n) => calls.push([j, n]) });
    expect(calls).toEqual([
      [0, 2],
      [1, 2],
    ]);
  });

  it('stops with a CancelledError when the signal is set', () => {
    const signal = { aborted: false };
    let error: unknown = null;
    try {
      computeAutomaticWeights(bind, { signal, onProgress: () => (signal.aborted = true) });
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(CancelledError);
    expect((error as CancelledError).bonesDone).toBe(1);
    expect(() => computeAutomaticWeights(bind, { signal: { aborted: true } })).toThrow(CancelledError);
  });
});

describe('computeAutomaticWeights on awkward meshes', () => {
  it('weights a closed part that no bone can see (outside the tube) by distance, from its nearest bone', () => {
    const mesh = tube();
    const boxStart = mesh.positions.length / 3;
    addBox(mesh, [1, 0.3, 0], 0.1);
    const w = computeAutomaticWeights(input(mesh));
    expectValid(w, mesh.positions.length / 3, 2);
    for (let v = boxStart; v < boxStart + 8; v++) expect(weightOf(w, v, 0)).toBeGreaterThan(0.9);
  });

  it('weights a small closed part inside the mesh (an eye in a head) with the bone around it', () => {
    const mesh = tube();
    const boxStart = mesh.positions.length / 3;
    addBox(mesh, [0.12, 1.8, 0], 0.03); // between the upper bone and the wall, facing away from it
    const w = computeAutomaticWeights(input(mesh));
    expectValid(w, mesh.positions.length / 3, 2);
    for (let v = boxStart; v < boxStart + 8; v++) expect(weightOf(w, v, 1)).toBeGreaterThan(0.9);
  });

  it('gives the same weights to a copy of the mesh and bones scaled by 10 (heat and Laplacian scale alike)', () => {
    const mesh = tube();
    const big = { positions: mesh.positions.map((x) => 10 * x), indices: mesh.indices };
    const bones = TWO_BONES.map((b) => ({
      ...b,
      head: b.head.map((x) => 10 * x) as Vec3,
      tail: b.tail.map((x) => 10 * x) as Vec3,
    }));
    const small = computeAutomaticWeights(input(mesh));
    const large = computeAutomaticWeights(input(big, bones));
    for (let v = 0; v < mesh.positions.length / 3; v++) {
      expect(Math.abs(weightOf(large, v, 0) - weightOf(small, v, 0))).toBeLessThan(1e-3);
    }
  });

  it('gives the legs of a figure whose only bones are the chest and one arm no weight of the forearm or hand', () => {
    // Torso, two legs and a T-posed left arm as separate overlapping parts (like public's unrigged sample).
    // A leg vertex on the outer side sees the forearm across the air, but its nearest bone, the chest, is
    // hidden behind the torso: it must take no heat then (its weight comes from the rest of the leg), not
    // heat from the forearm.
    const mesh = { positions: [] as number[], indices: [] as number[] };
    addCylinder(mesh, [0, 0.8, 0], 'y', 0.75, 0.17, 15); // torso
    const legs: [number, number] = [mesh.positions.length / 3, 0];
    addCylinder(mesh, [0.1, 0.05, 0], 'y', 0.85, 0.075, 17);
    addCylinder(mesh, [-0.1, 0.05, 0], 'y', 0.85, 0.075, 17);
    legs[1] = mesh.positions.length / 3;
    addCylinder(mesh, [0.15, 1.42, 0], 'x', 0.7, 0.055, 28); // left arm
    const bones: BoneSegment[] = [
      { name: 'chest', head: [0, 1.2, 0], tail: [0.27, 1.42, 0] },
      { name: 'upper', head: [0.27, 1.42, 0], tail: [0.5, 1.42, 0] },
      { name: 'fore', head: [0.5, 1.42, 0], tail: [0.72, 1.42, 0] },
      { name: 'hand', head: [0.72, 1.42, 0], tail: [0.9, 1.42, 0] },
    ];
    const w = computeAutomaticWeights(input(mesh, bones));
    expectValid(w, mesh.positions.length / 3, 4);
    for (let v = legs[0]; v < legs[1]; v++) {
      expect(weightOf(w, v, 2), `leg vertex ${v}`).toBe(0);
      expect(weightOf(w, v, 3), `leg vertex ${v}`).toBe(0);
    }
    // The arm itself still follows its bones: its far end is the hand's.
    const tip = mesh.positions.length / 3 - 1;
    expect(weightOf(w, tip, 3)).toBeGreaterThan(0.9);
  });

  it('gives a part that no bone sees the weights of the nearest point of the body, not of the nearest bone', () => {
    // A head floating just above the torso of the same figure: every ray from it to a bone crosses the torso
    // or the arm. By distance alone its side towards the arm would go to the upper arm (the shoulder joint is
    // about as near as the chest bone); the torso top under it is the chest's.
    const mesh = { positions: [] as number[], indices: [] as number[] };
    addCylinder(mesh, [0, 0.8, 0], 'y', 0.75, 0.17, 15);
    addCylinder(mesh, [0.15, 1.42, 0], 'x', 0.7, 0.055, 28);
    const head = mesh.positions.length / 3;
    addCylinder(mesh, [0, 1.6, 0], 'y', 0.2, 0.11, 4);
    const bones: BoneSegment[] = [
      { name: 'chest', head: [0, 1.2, 0], tail: [0.27, 1.42, 0] },
      { name: 'upper', head: [0.27, 1.42, 0], tail: [0.5, 1.42, 0] },
      { name: 'fore', head: [0.5, 1.42, 0], tail: [0.8, 1.42, 0] },
    ];
    const w = computeAutomaticWeights(input(mesh, bones));
    expectValid(w, mesh.positions.length / 3, 3);
    for (let v = head; v < mesh.positions.length / 3; v++)
      expect(weightOf(w, v, 0), `head vertex ${v}`).toBeGreaterThan(0.98);
  });

  it('bends a sleeve that no bone sees (a separate part around the tube) with the tube, not as one rigid piece', () => {
    // Clothing modelled as its own part over the body: every ray from it to a bone crosses the body, so it
    // takes the body's weights point by point, and so it blends at the elbow as the tube under it does.
    const mesh = tube();
    const sleeve = mesh.positions.length / 3;
    addCylinder(mesh, [0, 0.2, 0], 'y', 1.6, 0.25, 32, false);
    const w = computeAutomaticWeights(input(mesh));
    expectValid(w, mesh.positions.length / 3, 2);
    const ring = (r: number) => {
      let s = 0;
      for (let a = 0; a < AROUND; a++) s += weightOf(w, sleeve + r * AROUND + a, 0);
      return s / AROUND;
    };
    expect(ring(0)).toBeGreaterThan(0.95); // y = 0.2: the lower bone's
    expect(ring(32)).toBeLessThan(0.05); // y = 1.8: the upper bone's
    expect(Math.abs(ring(16) - 0.5)).toBeLessThan(0.1); // y = 1, at the joint: shared
    expect(Math.abs(ring(16) - ringWeight(w, RINGS / 2, 0))).toBeLessThan(0.1); // as the tube under it
  });

  it('is not broken by degenerate triangles and unused vertices', () => {
    const clean = tube();
    const mesh = tube();
    const n = mesh.positions.length / 3;
    mesh.indices.push(0, 0, 1); // repeated corner
    mesh.indices.push(COLS, 2 * COLS, 3 * COLS); // collinear: three rings along one line
    mesh.positions.push(0.2, 1, 0, 0.2, 1, 0, 0.2, 1, 0); // three new vertices at one point
    mesh.indices.push(n, n + 1, n + 2);
    mesh.positions.push(5, 5, 5); // referenced by nothing
    const w = computeAutomaticWeights(input(mesh));
    expectValid(w, mesh.positions.length / 3, 2);
    const reference = computeAutomaticWeights(input(clean));
    for (let v = 0; v < n; v++) expect(Math.abs(weightOf(w, v, 0) - weightOf(reference, v, 0))).toBeLessThan(0.02);
    expect(weightOf(w, n + 3, 1)).toBe(1); // the loose vertex goes to its nearest bone
  });

  it('handles a triangle soup (non-indexed) and bones touching the surface', () => {
    const mesh = tube();
    const soup: number[] = [];
    for (const i of mesh.indices)
      soup.push(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
    const bones: BoneSegment[] = [
      { name: 'a', head: [0, -0.5, 0], tail: [0.2, 1, 0] }, // crosses the wall and the cap
      { name: 'b', head: [0.2, 1, 0], tail: [0, 2.5, 0] },
    ];
    const w = computeAutomaticWeights({ positions: Float32Array.from(soup), indices: null, bones });
    expectValid(w, soup.length / 3, 2);
  });

  it('never fails on random triangle soups, collapsed meshes or bones far away', () => {
    let seed = 3;
    const rand = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    for (let trial = 0; trial < 6; trial++) {
      const n = 30 + Math.floor(rand() * 60);
      const positions = Float32Array.from({ length: 3 * n }, () => (trial === 5 ? 0.5 : rand()));
      const indices = Uint32Array.from({ length: 3 * (2 * n) }, () => Math.floor(rand() * n));
      const bones: BoneSegment[] = Array.from({ length: 1 + (trial % 4) }, (_, j) => ({
        name: `b${j}`,
        head: [rand() * 3 - 1, rand() * 3 - 1, rand() * 3 - 1] as Vec3,
        tail: j === 0 ? [0.5, 0.5, 0.5] : [rand() * 3, rand() * 3, rand() * 3], // one zero-length
      }));
      if (trial === 4) bones[0] = { name: 'far', head: [100, 100, 100], tail: [100, 100, 100] };
      const w = computeAutomaticWeights({ positions, indices, bones });
      expectValid(w, n, bones.length);
      expectValid(computeNearestBoneWeights({ positions, indices, bones }, { falloff: 0.1 }), n, bones.length);
    }
  });

  it('subdivides a coarse mesh so that a low-poly limb still blends at its joint', () => {
    // Three rings (y = 0, 1, 2), joint just above the middle one: edges are 5× the distance to the bones.
    const positions: number[] = [];
    const indices: number[] = [];
    const around = 8;
    for (let r = 0; r <= 2; r++) {
      for (let a = 0; a < around; a++)
        positions.push(0.2 * Math.cos((2 * Math.PI * a) / around), r, 0.2 * Math.sin((2 * Math.PI * a) / around));
    }
    for (let r = 0; r < 2; r++) {
      for (let a = 0; a < around; a++) {
        const i = r * around + a,
          j = r * around + ((a + 1) % around);
        indices.push(i, i + around, j, j, i + around, j + around);
      }
    }
    const bones: BoneSegment[] = [
      { name: 'lower', head: [0, 0, 0], tail: [0, 1.05, 0] },
      { name: 'upper', head: [0, 1.05, 0], tail: [0, 2, 0] },
    ];
    const bind = { positions: Float32Array.from(positions), indices: Uint32Array.from(indices), bones };
    const refined = computeAutomaticWeights(bind);
    const coarse = computeAutomaticWeights(bind, { refine: false });
    expectValid(refined, 3 * around, 2);
    for (let a = 0; a < around; a++) {
      expect(weightOf(coarse, around + a, 0)).toBeGreaterThan(0.95); // nearly a hard split at the middle ring
      expect(weightOf(refined, around + a, 0)).toBeGreaterThan(0.5);
      expect(weightOf(refined, around + a, 0)).toBeLessThan(0.8);
      expect(weightOf(refined, a, 0)).toBeGreaterThan(0.9);
      expect(weightOf(refined, 2 * around + a, 1)).toBeGreaterThan(0.9);
    }
  });

  it('rejects malformed input with a typed error', () => {
    const mesh = input(tube());
    expect(() => computeAutomaticWeights({ ...mesh, bones: [] })).toThrow(WeightsInputError);
    const bad = { ...mesh, indices: Uint32Array.from([0, 1, 1e6]) };
    try {
      computeAutomaticWeights(bad);
      expect.unreachable();
    } catch (e) {
      expect((e as WeightsInputError).code).toBe('bad-indices');
    }
  });
});

describe('weldByPosition', () => {
  it('merges seam-split vertices and keeps distinct ones apart', () => {
    const mesh = tube();
    const welded = weldByPosition(Float32Array.from(mesh.positions), Uint32Array.from(mesh.indices), 1e-6);
    expect(welded.count).toBe(mesh.positions.length / 3 - (RINGS + 1));
    for (let r = 0; r <= RINGS; r++) expect(welded.remap[r * COLS + AROUND]).toBe(welded.remap[r * COLS]);
    expect(welded.remap[1]).not.toBe(welded.remap[0]);
    expect(welded.triangles.length).toBe(mesh.indices.length);
  });

  it('welds within epsilon only, and drops triangles that collapse', () => {
    const positions = Float32Array.from([0, 0, 0, 0.001, 0, 0, 0.01, 0, 0, 1, 0, 0]);
    const welded = weldByPosition(positions, Uint32Array.from([0, 1, 3, 0, 2, 3]), 0.002);
    expect(Array.from(welded.remap)).toEqual([0, 0, 1, 2]);
    expect(Array.from(welded.triangles)).toEqual([0, 1, 2]);
  });
});

describe('cotangentLaplacian', () => {
  it('is symmetric with zero row sums, and the areas add up to the surface area', () => {
    const mesh = tube();
    const welded = weldByPosition(Float32Array.from(mesh.positions), Uint32Array.from(mesh.indices), 1e-6);
    const { stiffness: k, areas } = cotangentLaplacian(welded.positions, welded.count, welded.triangles);
    const entry = (r: number, c: number) => {
      for (let i = k.rowPtr[r]; i < k.rowPtr[r + 1]; i++) if (k.col[i] === c) return k.val[i];
      return 0;
    };
    for (let r = 0; r < k.n; r++) {
      let sum = 0;
      for (let i = k.rowPtr[r]; i < k.rowPtr[r + 1]; i++) {
        sum += k.val[i];
        expect(entry(k.col[i], r)).toBeCloseTo(k.val[i], 12);
        if (k.col[i] !== r) expect(k.val[i]).toBeLessThanOrEqual(0);
      }
      expect(Math.abs(sum)).toBeLessThan(1e-9);
    }
    // Lateral surface of the inscribed prism plus two polygon caps.
    const side = AROUND * 2 * 0.2 * Math.sin(Math.PI / AROUND) * 2;
    const cap = 0.5 * AROUND * 0.04 * Math.sin((2 * Math.PI) / AROUND);
    expect(areas.reduce((a, b) => a + b, 0)).toBeCloseTo(side + 2 * cap, 5);
  });
});

describe('solvePcg', () => {
  /** A random sparse SPD matrix: a weighted graph Laplacian of a ring with chords, plus a positive diagonal. */
  function system(n: number, seed: number): number[] {
    let s = seed;
    const rand = () => (s = (s * 1103515245 + 12345) % 2147483648) / 2147483648;
    const a = new Array(n * n).fill(0);
    const link = (i: number, j: number, w: number) => {
      a[i * n + j] -= w;
      a[j * n + i] -= w;
      a[i * n + i] += w;
      a[j * n + j] += w;
    };
    for (let i = 0; i < n; i++) link(i, (i + 1) % n, 0.5 + rand());
    for (let k = 0; k < n; k++) link(Math.floor(rand() * n), Math.floor(rand() * n), rand());
    for (let i = 0; i < n; i++) a[i * n + i] += 0.01 + 0.1 * rand();
    return a;
  }

  function denseSolve(a: number[], b: number[], n: number): number[] {
    const m = a.map((x) => x);
    const x = b.slice();
    for (let c = 0; c < n; c++) {
      let p = c;
      for (let r = c + 1; r < n; r++) if (Math.abs(m[r * n + c]) > Math.abs(m[p * n + c])) p = r;
      for (let k = 0; k < n; k++) [m[c * n + k], m[p * n + k]] = [m[p * n + k], m[c * n + k]];
      [x[c], x[p]] = [x[p], x[c]];
      for (let r = c + 1; r < n; r++) {
        const f = m[r * n + c] / m[c * n + c];
        for (let k = c; k < n; k++) m[r * n + k] -= f * m[c * n + k];
        x[r] -= f * x[c];
      }
    }
    for (let c = n - 1; c >= 0; c--) {
      for (let k = c + 1; k < n; k++) x[c] -= m[c * n + k] * x[k];
      x[c] /= m[c * n + c];
    }
    return x;
  }

  for (const [name, make] of [
    ['incomplete Cholesky', incompleteCholesky],
    ['Jacobi', jacobiPreconditioner],
  ] as const) {
    it(`solves a small SPD system to tolerance against a dense solve (${name})`, () => {
      const n = 60;
      const dense = system(n, 7);
      const a = csrFromDense(dense, n);
      const b = Array.from({ length: n }, (_, i) => Math.sin(i));
      const expected = denseSolve(dense, b, n);
      const x = new Float64Array(n);
      const preconditioner = make(a);
      expect(preconditioner).not.toBeNull();
      const result = solvePcg(a, Float64Array.from(b), x, preconditioner!, inverseDiagonal(a), createPcgWorkspace(n), {
        tolerance: 1e-10,
        maxIterations: 500,
      });
      expect(result.converged).toBe(true);
      const scale = Math.max(...expected.map(Math.abs));
      for (let i = 0; i < n; i++) expect(Math.abs(x[i] - expected[i]) / scale).toBeLessThan(1e-6);
    });
  }
});

describe('computeNearestBoneWeights', () => {
  const bind = input(tube());
  it('gives each vertex its nearest bone', () => {
    const w = computeNearestBoneWeights(bind);
    const n = bind.positions.length / 3;
    expectValid(w, n, 2);
    for (let v = 0; v < n; v++) {
      const y = bind.positions[3 * v + 1];
      if (Math.abs(y - 1) > 1e-6) expect(w.joints[4 * v]).toBe(y < 1 ? 0 : 1);
      if (Math.abs(y - 1) > 1e-6) expect(w.weights[4 * v]).toBe(1);
    }
  });
  it('blends the two nearest over the falloff, evenly where they are equally near', () => {
    const w = computeNearestBoneWeights(bind, { falloff: 0.2 });
    expectValid(w, bind.positions.length / 3, 2);
    const joint = (RINGS / 2) * COLS; // y = 1: equally near both
    expect(weightOf(w, joint, 0)).toBeCloseTo(0.5, 5);
    const below = (RINGS / 2 - 1) * COLS; // y = 0.95: d1 = 0.2, d2 = √(0.2² + 0.05²)
    const gap = Math.hypot(0.2, 0.05) - 0.2;
    expect(weightOf(w, below, 1)).toBeCloseTo(0.5 * (1 - gap / 0.2), 4);
    expect(weightOf(w, 0, 0)).toBe(1);
  });
});

describe('emptyWeights', () => {
  it('gives every vertex weight 1 on the root joint', () => {
    const w = emptyWeights(5);
    expectValid(w, 5, 1);
    for (let v = 0; v < 5; v++) expect(weightOf(w, v, 0)).toBe(1);
    expect(weightOf(emptyWeights(2, 3), 1, 3)).toBe(1);
  });
});

describe('boneSegmentsFromSkeleton', () => {
  const translation = (x: number, y: number, z: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];
  // A root at the origin, a child above, a leaf above it; and a side bone rotated so its +Y points along +X.
  // `head` is the spine's first child, so it ends the spine even though `arm` is a child too.
  const matrices = [
    ...translation(0, 0, 0),
    ...translation(0, 1, 0),
    ...translation(0, 1.5, 0),
    ...[0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0.5, 1, 0, 1],
  ];
  const parents = [-1, 0, 1, 1];
  const names = ['root', 'spine', 'head', 'arm'];

  it('runs from each joint to its first child, and extends leaves along +Y by half their parent', () => {
    const s = boneSegmentsFromSkeleton(matrices, parents, names);
    expect(s.map((b) => b.name)).toEqual(names);
    expect(s[0].tail).toEqual([0, 1, 0]);
    expect(s[1].tail).toEqual([0, 1.5, 0]);
    expect(s[2].tail[1]).toBeCloseTo(1.75, 12);
    expect(s[3].tail[0]).toBeCloseTo(0.75, 12); // +Y of the rotated bone is world +X; 0.5 from its parent
    expect(s[3].tail[1]).toBeCloseTo(1, 12);
  });

  it('points a leaf into the mesh part around its joint when given the mesh', () => {
    // A "head" of points centred 0.2 above the head joint (0, 1.5, 0): the leaf should end near its top.
    const points: number[] = [];
    for (let i = 0; i < 50; i++) {
      const t = (2 * Math.PI * i) / 50;
      points.push(0.1 * Math.cos(t), 1.5 + 0.2 + 0.15 * Math.sin(t), 0.1 * Math.sin(3 * t));
    }
    const rotated = [
      ...matrices.slice(0, 32),
      ...[1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1.5, 0, 1],
      ...matrices.slice(48),
    ];
    const plain = boneSegmentsFromSkeleton(rotated, parents, names);
    expect(plain[2].tail[2]).toBeCloseTo(0.25, 12); // +Y of this head bone points along world +Z
    const fitted = boneSegmentsFromSkeleton(rotated, parents, names, { fitLeavesTo: Float32Array.from(points) });
    expect(fitted[2].tail[0]).toBeCloseTo(0, 5);
    expect(fitted[2].tail[1]).toBeCloseTo(1.9, 5);
    expect(fitted[1].tail).toEqual(plain[1].tail); // bones with children are not changed
  });

  it('gives a lone joint at the centre of its mesh a segment of a tenth of the mesh, not a point', () => {
    // A ring of points 10 units across centred on the only joint: the centroid is the joint itself.
    const points: number[] = [];
    for (let i = 0; i < 40; i++) {
      const t = (2 * Math.PI * i) / 40;
      points.push(5 * Math.cos(t), 5 * Math.sin(t), 0);
    }
    const [only] = boneSegmentsFromSkeleton(translation(0, 0, 0), [-1], ['root'], {
      fitLeavesTo: Float32Array.from(points),
    });
    const length = Math.hypot(only.tail[0] - only.head[0], only.tail[1] - only.head[1], only.tail[2] - only.head[2]);
    expect(length).toBeCloseTo(0.1 * Math.hypot(10, 10), 5);
  });

  it('leaves out non-deforming bones and honours a given leaf length', () => {
    const s = boneSegmentsFromSkeleton(matrices, parents, names, {
      deforming: [false, true, true, true],
      leafLength: 0.1,
    });
    expect(s.map((b) => b.name)).toEqual(['spine', 'head', 'arm']);
    expect(s[1].tail[1]).toBeCloseTo(1.6, 12);
  });
});
