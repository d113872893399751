import { describe, expect, it } from 'vitest';
import type { SkinWeights } from '../src/mesh/mesh.types';
import {
  beginStroke,
  buildAdjacency,
  buildPaintMirror,
  buildPaintSurface,
  buildVertexGrid,
  cleanWeights,
  dab,
  endStroke,
  falloffAt,
  frontFacingMask,
  jointWeight,
  limitTotal,
  mirrorBoneName,
  mirrorJointTable,
  mirrorWeights,
  normalizeAll,
  paintableFromSkin,
  PaintError,
  queryVertexGrid,
  recordEdit,
  sampleWeight,
  sampleWeightOnTriangle,
  setVertexWeight,
  skinFromPaintable,
  smoothAll,
  vertexInfluences,
  vertexWeightSum,
  type Brush,
  type PaintableWeights,
} from '../src/paint';

// A flat grid in the z = 0 plane, (2n+1)² vertices spaced h, centred on the origin (so symmetric in x).
function gridMesh(n: number, h: number): { positions: Float32Array; indices: Uint32Array; side: number } {
  const side = 2 * n + 1;
  const positions = new Float32Array(3 * side * side);
  for (let j = 0; j < side; j++) {
    for (let i = 0; i < side; i++) {
      const v = j * side + i;
      positions[3 * v] = (i - n) * h;
      positions[3 * v + 1] = (j - n) * h;
    }
  }
  const indices: number[] = [];
  for (let j = 0; j < side - 1; j++) {
    for (let i = 0; i < side - 1; i++) {
      const a = j * side + i,
        b = a + 1,
        c = a + side,
        d = c + 1;
      indices.push(a, b, d, a, d, c);
    }
  }
  return { positions, indices: Uint32Array.from(indices), side };
}

/** Every vertex bound to `joint` alone, or to the given pairs. */
function uniformSkin(vertexCount: number, pairs: [number, number][]): SkinWeights {
  const joints = new Uint16Array(4 * vertexCount);
  const weights = new Float32Array(4 * vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    pairs.forEach(([j, w], k) => {
      joints[4 * v + k] = j;
      weights[4 * v + k] = w;
    });
  }
  return { influences: 4, joints, weights };
}

const brush = (over: Partial<Brush>): Brush => ({
  tool: 'draw',
  blend: 'add',
  weight: 1,
  radius: 0.35,
  strength: 0.5,
  falloff: 'smooth',
  ...over,
});
const dist = (positions: Float32Array, v: number, c: readonly number[]): number =>
  Math.hypot(positions[3 * v] - c[0], positions[3 * v + 1] - c[1], positions[3 * v + 2] - c[2]);

function expectNormalized(p: PaintableWeights, tolerance = 1e-6): void {
  for (let v = 0; v < p.vertexCount; v++) {
    const sum = vertexWeightSum(p, v);
    if (Math.abs(sum - 1) > tolerance) throw new Error(`vertex ${v} sums to ${sum}`);
    expect(p.counts[v]).toBeLessThanOrEqual(p.limit);
    const used = Array.from(p.joints.subarray(v * p.limit, v * p.limit + p.counts[v]));
    if (new Set(used).size !== used.length) throw new Error(`vertex ${v} lists a joint twice: ${used.join(',')}`);
    for (let s = 0; s < p.counts[v]; s++)
      if (!(p.weights[v * p.limit + s] > 0)) throw new Error(`vertex ${v} keeps a zero slot`);
  }
}

const JOINTS = ['root', 'arm.L', 'arm.R', 'spine', 'leg_L', 'leg_R', 'LeftHand', 'RightHand'];
const mesh = gridMesh(10, 0.1);
const N = mesh.positions.length / 3;
const surface = buildPaintSurface(mesh.positions, mesh.indices);

describe('falloff', () => {
  it('follows the smooth, linear and constant curves and is 0 beyond the radius', () => {
    expect(falloffAt('smooth', 0)).toBe(1);
    expect(falloffAt('smooth', 0.5)).toBeCloseTo(0.5, 12);
    expect(falloffAt('smooth', 0.25)).toBeCloseTo(1 - 3 * 0.0625 + 2 * 0.015625, 12);
    expect(falloffAt('smooth', 1)).toBe(0);
    expect(falloffAt('linear', 0.3)).toBeCloseTo(0.7, 12);
    expect(falloffAt('constant', 0.99)).toBe(1);
    for (const f of ['smooth', 'linear', 'constant'] as const) expect(falloffAt(f, 1.01)).toBe(0);
  });
});

describe('paintable weights', () => {
  it('round-trips SkinWeights, keeping the largest influences of an 8-influence skin under limit 4', () => {
    const skin: SkinWeights = {
      influences: 8,
      joints: Uint16Array.from([1, 2, 3, 4, 5, 6, 7, 0, 3, 0, 0, 0, 0, 0, 0, 0]),
      weights: Float32Array.from([0.3, 0.05, 0.2, 0.1, 0.15, 0.02, 0.08, 0.1, 1, 0, 0, 0, 0, 0, 0, 0]),
    };
    const p = paintableFromSkin(skin);
    expect(p.counts[0]).toBe(4);
    const kept = vertexInfluences(p, 0);
    expect(kept.map((i) => i.joint)).toEqual([1, 3, 5, 4]); // 0.3, 0.2, 0.15, then 0.1 (joint 4 before joint 0, first come)
    const total = 0.3 + 0.2 + 0.15 + 0.1;
    expect(kept[0].weight).toBeCloseTo(0.3 / total, 6);
    expect(p.counts[1]).toBe(1);
    const back = skinFromPaintable(p);
    expect(back.influences).toBe(4);
    expect(Array.from(back.joints.subarray(0, 4))).toEqual([1, 3, 5, 4]);
    expect(Array.from(back.joints.subarray(4, 8))).toEqual([3, 0, 0, 0]);
    expect(Array.from(back.weights.subarray(4, 8))).toEqual([1, 0, 0, 0]);
  });

  it('merges a joint listed twice and drops zero weights', () => {
    const p = paintableFromSkin({
      influences: 4,
      joints: Uint16Array.from([2, 5, 2, 1]),
      weights: Float32Array.from([0.25, 0.5, 0.25, 0]),
    });
    expect(p.counts[0]).toBe(2);
    expect(jointWeight(p, 0, 2)).toBeCloseTo(0.5, 7);
    expect(jointWeight(p, 0, 1)).toBe(0);
  });
});

describe('grid and adjacency', () => {
  it('finds exactly the vertices a brute-force scan finds, for small, large and huge radii', () => {
    let seed = 7;
    const rnd = (): number => (seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32;
    const positions = Float32Array.from({ length: 3 * 3000 }, () => rnd() * 4 - 2);
    const grid = buildVertexGrid(positions, 0.05);
    const out = new Int32Array(3000);
    const d2 = new Float32Array(3000);
    for (const r of [0.02, 0.3, 1.1, 50]) {
      for (let q = 0; q < 10; q++) {
        const c = [rnd() * 4 - 2, rnd() * 4 - 2, rnd() * 4 - 2];
        const count = queryVertexGrid(grid, c[0], c[1], c[2], r, out, d2);
        const found = Array.from(out.subarray(0, count)).sort((a, b) => a - b);
        const expected: number[] = [];
        for (let v = 0; v < 3000; v++) if (dist(positions, v, c) ** 2 <= r * r) expected.push(v);
        expect(found).toEqual(expected);
      }
    }
  });

  it('welds a seam: split copies of a vertex share one neighbour row spanning both sides', () => {
    // Two triangles sharing the edge (1,2), with that edge duplicated as vertices 3 and 4 in the second.
    const positions = Float32Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
    const adjacency = buildAdjacency(positions, Uint32Array.from([0, 1, 2, 3, 5, 4]));
    expect(adjacency.representative[3]).toBe(1);
    expect(adjacency.representative[4]).toBe(2);
    const row = (v: number): number[] => {
      const r = adjacency.representative[v];
      return Array.from(adjacency.neighbours.subarray(adjacency.offsets[r], adjacency.offsets[r + 1])).sort();
    };
    expect(row(1)).toEqual([0, 2, 5]);
    expect(row(3)).toEqual([0, 2, 5]);
    expect(row(5)).toEqual([1, 2]);
  });
});

describe('mirror tables', () => {
  it('swaps .L/.R, _L/_R, L_ prefixes and Left/Right, and leaves unsided names alone', () => {
    expect(mirrorBoneName('arm.L')).toBe('arm.R');
    expect(mirrorBoneName('arm.r')).toBe('arm.l');
    expect(mirrorBoneName('leg_L')).toBe('leg_R');
    expect(mirrorBoneName('L_thigh')).toBe('R_thigh');
    expect(mirrorBoneName('mixamorig:LeftHand')).toBe('mixamorig:RightHand');
    expect(mirrorBoneName('RightFoot')).toBe('LeftFoot');
    expect(mirrorBoneName('spine')).toBeNull();
    expect(Array.from(mirrorJointTable(JOINTS))).toEqual([0, 2, 1, 3, 5, 4, 7, 6]);
  });

  it('pairs each grid vertex with the one at −x, centre-line vertices with themselves', () => {
    const { vertices } = buildPaintMirror(mesh.positions, JOINTS);
    for (let v = 0; v < N; v++) {
      const t = vertices[v];
      expect(mesh.positions[3 * t]).toBeCloseTo(-mesh.positions[3 * v], 6);
      expect(mesh.positions[3 * t + 1]).toBe(mesh.positions[3 * v + 1]);
      if (mesh.positions[3 * v] === 0) expect(t).toBe(v);
    }
  });
});

describe('brush dabs', () => {
  it('Add raises the weight by strength × falloff(distance / radius), and the rest falls to keep the sum 1', () => {
    for (const falloff of ['smooth', 'linear', 'constant'] as const) {
      const p = paintableFromSkin(uniformSkin(N, [[0, 1]]));
      const stroke = beginStroke(p, { joint: 1 });
      const centre = [0.013, -0.021, 0];
      const b = brush({ falloff });
      const result = dab(stroke, surface, b, centre);
      const inside: number[] = [];
      let checkedMid = 0;
      for (let v = 0; v < N; v++) {
        const d = dist(mesh.positions, v, centre);
        const expected = d <= b.radius ? b.strength * falloffAt(falloff, d / b.radius) : 0;
        if (expected > 0) inside.push(v);
        if (expected > 0.05 && expected < 0.45) checkedMid++;
        expect(jointWeight(p, v, 1)).toBeCloseTo(expected, 6);
        expect(jointWeight(p, v, 0)).toBeCloseTo(1 - expected, 6);
      }
      if (falloff !== 'constant') expect(checkedMid).toBeGreaterThan(5); // the profile, not just its ends
      expect(Array.from(result.vertices).sort((a, x) => a - x)).toEqual(inside);
      expect(result.first).toBe(Math.min(...inside));
      expect(result.end).toBe(Math.max(...inside) + 1);
    }
  });

  it('Add clamps at 1 and Subtract lowers, removing an influence that reaches 0', () => {
    const p = paintableFromSkin(
      uniformSkin(N, [
        [0, 0.4],
        [1, 0.6],
      ]),
    );
    const stroke = beginStroke(p, { joint: 1 });
    const centre = [0, 0, 0];
    dab(
      stroke,
      surface,
      brush({ blend: 'subtract', weight: 0.5, strength: 1, falloff: 'constant', radius: 0.15 }),
      centre,
    );
    expect(jointWeight(p, 220, 1)).toBeCloseTo(0.1, 6); // vertex 220 is the centre of the 21 × 21 grid
    expect(jointWeight(p, 220, 0)).toBeCloseTo(0.9, 6);
    dab(
      stroke,
      surface,
      brush({ blend: 'subtract', weight: 0.5, strength: 1, falloff: 'constant', radius: 0.15 }),
      centre,
    );
    expect(p.counts[220]).toBe(1);
    expect(jointWeight(p, 220, 0)).toBe(1);
    for (let k = 0; k < 5; k++)
      dab(stroke, surface, brush({ blend: 'add', strength: 1, falloff: 'constant', radius: 0.15 }), centre);
    expect(jointWeight(p, 220, 1)).toBe(1);
    expect(p.counts[220]).toBe(1);
    expect(jointWeight(p, 0, 1)).toBeCloseTo(0.6, 6); // far away: untouched
  });

  it('Mix converges to the target geometrically', () => {
    const p = paintableFromSkin(uniformSkin(N, [[0, 1]]));
    const stroke = beginStroke(p, { joint: 1 });
    const b = brush({ blend: 'mix', weight: 0.3, strength: 0.5, falloff: 'constant', radius: 0.25 });
    for (let k = 1; k <= 20; k++) {
      dab(stroke, surface, b, [0, 0, 0]);
      if (k === 1 || k === 3) expect(jointWeight(p, 220, 1)).toBeCloseTo(0.3 * (1 - 0.5 ** k), 6);
    }
    expect(Math.abs(jointWeight(p, 220, 1) - 0.3)).toBeLessThan(1e-5);
    // From above, too.
    const down = beginStroke(p, { joint: 1 });
    for (let k = 0; k < 20; k++)
      dab(
        down,
        surface,
        brush({ blend: 'mix', weight: 0.1, strength: 0.5, falloff: 'constant', radius: 0.25 }),
        [0, 0, 0],
      );
    expect(Math.abs(jointWeight(p, 220, 1) - 0.1)).toBeLessThan(1e-5);
    expectNormalized(p);
  });

  it('Smooth pulls a spike towards its neighbours’ average in one Jacobi step', () => {
    const skin = uniformSkin(N, [[0, 1]]);
    const p = paintableFromSkin(skin);
    setVertexWeight(p, 220, 1, 1);
    const r = 220;
    const row = Array.from(
      surface.adjacency!.neighbours.subarray(surface.adjacency!.offsets[r], surface.adjacency!.offsets[r + 1]),
    );
    expect(row.length).toBe(6);
    const stroke = beginStroke(p, { joint: 1 });
    dab(stroke, surface, brush({ tool: 'smooth', strength: 0.5, falloff: 'constant', radius: 0.25 }), [0, 0, 0]);
    expect(jointWeight(p, 220, 1)).toBeCloseTo(0.5, 6); // 1 + (0 − 1) × 0.5
    for (const u of row) {
      const degree = surface.adjacency!.offsets[u + 1] - surface.adjacency!.offsets[u];
      expect(jointWeight(p, u, 1)).toBeCloseTo((0.5 * 1) / degree, 6); // read the spike before it moved
    }
    expect(jointWeight(p, 220, 0)).toBeCloseTo(0.5, 6); // the whole vector moves: the lone influence could fall
    expectNormalized(p);
  });

  it('Smooth keeps locked weights, never adds a locked bone, and smooths the mirror twin', () => {
    const p = paintableFromSkin(
      uniformSkin(N, [
        [0, 0.7],
        [3, 0.3],
      ]),
    );
    const locks = new Uint8Array(JOINTS.length);
    locks[3] = 1;
    locks[4] = 1;
    const v = 220 + 3; // x = 0.3, twin at x = −0.3
    setVertexWeight(p, v, 1, 0.7, locks);
    const w = v + 1; // inside the brush, bound to a locked bone alone
    setVertexWeight(p, w, 4, 1);
    const mirror = buildPaintMirror(mesh.positions, JOINTS);
    const t = mirror.vertices[v];
    setVertexWeight(p, t, 2, 0.7, locks);
    const stroke = beginStroke(p, { joint: 1, locks, mirror });
    for (let k = 0; k < 5; k++)
      dab(stroke, surface, brush({ tool: 'smooth', strength: 1, falloff: 'constant', radius: 0.12 }), [0.3, 0, 0]);
    expect(jointWeight(p, v, 1)).toBeLessThan(0.3);
    // The twin was smoothed too (the grid's diagonals are not mirror-symmetric, so not to the same value).
    expect(jointWeight(p, t, 2)).toBeLessThan(0.3);
    expect(vertexInfluences(p, w)).toEqual([{ joint: 4, weight: 1 }]);
    for (let u = 0; u < N; u++) {
      if (u === w) continue;
      expect(jointWeight(p, u, 3)).toBeCloseTo(0.3, 7);
      expect(jointWeight(p, u, 4)).toBe(0);
    }
    expectNormalized(p);
  });

  it('Sample returns the weight of the vertex under the cursor, or interpolated on a triangle', () => {
    const p = paintableFromSkin(uniformSkin(N, [[0, 1]]));
    setVertexWeight(p, 221, 1, 0.75);
    expect(sampleWeight(p, surface, [0.1 + 0.01, 0.004, 0], 1, 0.05)).toEqual({ vertex: 221, weight: 0.75 });
    expect(sampleWeight(p, surface, [5, 5, 5], 1, 0.05).vertex).toBe(-1);
    expect(sampleWeightOnTriangle(p, 220, 221, 241, [0.2, 0.5, 0.3], 1)).toBeCloseTo(0.375, 6);
  });

  it('leaves vertices outside the front-facing mask alone', () => {
    const p = paintableFromSkin(uniformSkin(N, [[0, 1]]));
    const normals = new Float32Array(3 * N);
    for (let v = 0; v < N; v++) normals[3 * v + 2] = mesh.positions[3 * v] < 0 ? 1 : -1; // left half faces the eye
    const mask = frontFacingMask(mesh.positions, normals, [0, 0, 5]);
    const stroke = beginStroke(p, { joint: 1, filter: mask });
    dab(stroke, surface, brush({ radius: 0.5, falloff: 'constant' }), [0, 0, 0]);
    let painted = 0;
    for (let v = 0; v < N; v++) {
      if (mesh.positions[3 * v] >= 0) expect(jointWeight(p, v, 1)).toBe(0);
      else if (jointWeight(p, v, 1) > 0) painted++;
    }
    expect(painted).toBeGreaterThan(10);
  });
});

describe('auto-normalize, locks, limit, mirror', () => {
  function randomStrokes(
    p: PaintableWeights,
    locks: Uint8Array | null,
    dabs: number,
    seed: number,
    autoNormalize = true,
  ): void {
    const rnd = (): number => (seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32;
    const blends = ['mix', 'add', 'subtract'] as const;
    const falloffs = ['smooth', 'linear', 'constant'] as const;
    for (let k = 0; k < dabs; k++) {
      const stroke = beginStroke(p, { joint: Math.floor(rnd() * JOINTS.length), locks, autoNormalize });
      const b = brush({
        tool: rnd() < 0.2 ? 'smooth' : 'draw',
        blend: blends[Math.floor(rnd() * 3)],
        weight: rnd(),
        strength: rnd(),
        falloff: falloffs[Math.floor(rnd() * 3)],
        radius: 0.1 + rnd() * 0.5,
      });
      for (let d = 0; d < 3; d++) dab(stroke, surface, b, [rnd() * 2 - 1, rnd() * 2 - 1, 0]);
      // The GPU copy, updated only for the changed vertices, matches the weights everywhere.
      if (k % 25 === 0) {
        const now = skinFromPaintable(p);
        expect(stroke.live.weights).toEqual(now.weights);
        expect(stroke.live.joints).toEqual(now.joints);
      }
    }
  }

  it('keeps every vertex summing to 1 (1e-6) and within 4 influences after many dabs of 8 bones', () => {
    const p = paintableFromSkin(uniformSkin(N, [[0, 1]]));
    randomStrokes(p, null, 300, 1);
    expectNormalized(p);
    let full = 0;
    for (let v = 0; v < N; v++) if (p.counts[v] === 4) full++;
    expect(full).toBeGreaterThan(N / 4); // the limit was actually reached, and held
  });

  it('never changes a locked bone’s weight, and clamps the painted bone when all others are locked', () => {
    const p = paintableFromSkin(
      uniformSkin(N, [
        [0, 0.5],
        [3, 0.3],
        [2, 0.2],
      ]),
    );
    const locks = new Uint8Array(JOINTS.length);
    locks[3] = 1;
    const before = p.weights.slice();
    const lockedBefore = Array.from({ length: N }, (_, v) => jointWeight(p, v, 3));
    randomStrokes(p, locks, 200, 9);
    for (let v = 0; v < N; v++) expect(jointWeight(p, v, 3)).toBe(lockedBefore[v]);
    expectNormalized(p);
    expect(p.weights).not.toEqual(before);

    // Only root (0) and the painted bone (1) are unlocked: root absorbs; with root locked too, arm.L is clamped.
    const q = paintableFromSkin(
      uniformSkin(N, [
        [0, 0.5],
        [3, 0.3],
        [2, 0.2],
      ]),
    );
    const all = new Uint8Array(JOINTS.length).fill(1);
    all[1] = 0;
    const stroke = beginStroke(q, { joint: 1, locks: all });
    dab(stroke, surface, brush({ blend: 'add', strength: 1, falloff: 'constant', radius: 0.05 }), [0, 0, 0]);
    expect(q.weights.subarray(220 * 4, 220 * 4 + 4)).toEqual(Float32Array.from([0.5, 0.3, 0.2, 0])); // full of locked: no room
    const r = paintableFromSkin(
      uniformSkin(N, [
        [0, 0.5],
        [3, 0.3],
      ]),
    ); // sums to 0.8: 0.2 free
    const s2 = beginStroke(r, { joint: 1, locks: all });
    dab(s2, surface, brush({ blend: 'add', strength: 1, falloff: 'constant', radius: 0.05 }), [0, 0, 0]);
    expect(jointWeight(r, 220, 1)).toBeCloseTo(0.2, 6);
    expect(jointWeight(r, 220, 0)).toBe(0.5);
    expect(jointWeight(r, 220, 3)).toBeCloseTo(0.3, 7);
    // A locked active bone is never painted.
    const s3 = beginStroke(r, { joint: 0, locks: all });
    expect(dab(s3, surface, brush({ strength: 1 }), [0, 0, 0]).vertices.length).toBe(0);
  });

  it('keeps a lone influence at 1 under Subtract with auto-normalize (nothing else can take the rest)', () => {
    const p = paintableFromSkin(uniformSkin(N, [[1, 1]]));
    const stroke = beginStroke(p, { joint: 1 });
    const result = dab(stroke, surface, brush({ blend: 'subtract', strength: 1, falloff: 'constant' }), [0, 0, 0]);
    expect(jointWeight(p, 220, 1)).toBe(1);
    expect(result.vertices.length).toBe(0);
  });

  it('paints split seam copies of a vertex alike', () => {
    // The grid with its middle column duplicated (vertices N.. are copies at the same positions).
    const column = Array.from({ length: mesh.side }, (_, j) => j * mesh.side + 10);
    const positions = new Float32Array(mesh.positions.length + 3 * column.length);
    positions.set(mesh.positions);
    column.forEach((v, k) => positions.set(mesh.positions.subarray(3 * v, 3 * v + 3), mesh.positions.length + 3 * k));
    const indices = mesh.indices.slice();
    for (let k = 0; k < indices.length; k += 3) {
      // Triangles right of the middle column use the copies.
      const right = [0, 1, 2].some((c) => mesh.positions[3 * indices[k + c]] > 1e-6);
      if (right)
        for (let c = 0; c < 3; c++)
          if (column.includes(indices[k + c])) indices[k + c] = N + column.indexOf(indices[k + c]);
    }
    const seamSurface = buildPaintSurface(positions, indices);
    const p = paintableFromSkin(uniformSkin(N + column.length, [[0, 1]]));
    setVertexWeight(p, 220, 1, 1);
    setVertexWeight(p, N + 10, 1, 1);
    const stroke = beginStroke(p, { joint: 1 });
    dab(stroke, seamSurface, brush({ tool: 'smooth', strength: 0.5, falloff: 'constant', radius: 0.15 }), [0, 0, 0]);
    dab(stroke, seamSurface, brush({ blend: 'add', strength: 0.3, radius: 0.3 }), [0.05, 0.1, 0]);
    column.forEach((v, k) => expect(jointWeight(p, N + k, 1)).toBe(jointWeight(p, v, 1)));
    // Smoothing saw both sides of the seam: the centre's 6 neighbours span the seam.
    expect(jointWeight(p, 221, 1)).toBeGreaterThan(0);
    expect(jointWeight(p, 219, 1)).toBeGreaterThan(0);
  });

  it('without auto-normalize only the painted weight changes', () => {
    const p = paintableFromSkin(uniformSkin(N, [[0, 1]]));
    const stroke = beginStroke(p, { joint: 1, autoNormalize: false });
    dab(stroke, surface, brush({ blend: 'add', strength: 0.5, falloff: 'constant', radius: 0.05 }), [0, 0, 0]);
    expect(jointWeight(p, 220, 0)).toBe(1);
    expect(jointWeight(p, 220, 1)).toBe(0.5);
  });

  it('X-mirror paints the twin vertex for the twin bone, with the same values', () => {
    const p = paintableFromSkin(uniformSkin(N, [[0, 1]]));
    const mirror = buildPaintMirror(mesh.positions, JOINTS);
    const stroke = beginStroke(p, { joint: 1, mirror });
    const result = dab(stroke, surface, brush({ radius: 0.3 }), [0.5, 0.2, 0]);
    let twins = 0;
    for (let v = 0; v < N; v++) {
      const t = mirror.vertices[v];
      expect(jointWeight(p, t, 2)).toBeCloseTo(jointWeight(p, v, 1), 7);
      if (jointWeight(p, v, 1) > 0) twins++;
      if (mesh.positions[3 * v] < 0) expect(jointWeight(p, v, 1)).toBe(0);
    }
    expect(twins).toBeGreaterThan(10);
    expect(result.vertices.length).toBe(2 * twins);
    expectNormalized(p);
  });
});

describe('tools', () => {
  it('Normalize all rescales unlocked weights to sum 1, keeping locked ones', () => {
    const p = paintableFromSkin(
      uniformSkin(4, [
        [0, 0.2],
        [1, 0.2],
        [2, 0.4],
      ]),
    );
    const locks = new Uint8Array(8);
    locks[2] = 1;
    expect(normalizeAll(p, locks)).toBe(4);
    expect(jointWeight(p, 0, 2)).toBeCloseTo(0.4, 7);
    expect(jointWeight(p, 0, 0)).toBeCloseTo(0.3, 6);
    expectNormalized(p);
  });

  it('Limit total keeps the N largest and renormalizes', () => {
    const p = paintableFromSkin(
      uniformSkin(3, [
        [0, 0.1],
        [1, 0.4],
        [2, 0.3],
        [3, 0.2],
      ]),
    );
    expect(limitTotal(p, 2)).toBe(3);
    expect(vertexInfluences(p, 1).map((i) => i.joint)).toEqual([1, 2]);
    expect(jointWeight(p, 1, 1)).toBeCloseTo(4 / 7, 6);
    expectNormalized(p);
  });

  it('Clean removes weights below the threshold but never a vertex’s last one', () => {
    const skin = uniformSkin(2, [
      [0, 0.95],
      [1, 0.05],
    ]);
    skin.joints.set([1, 2, 0, 0], 4);
    skin.weights.set([0.04, 0.03, 0, 0], 4); // second vertex: all below, unnormalized
    const p = paintableFromSkin(skin);
    expect(cleanWeights(p, 0.1)).toBe(2);
    expect(vertexInfluences(p, 0)).toEqual([{ joint: 0, weight: 1 }]);
    expect(vertexInfluences(p, 1)).toEqual([{ joint: 1, weight: 1 }]);
  });

  it('Smooth all lowers a spike, spreads it, keeps sums at 1 and locked weights', () => {
    const p = paintableFromSkin(
      uniformSkin(N, [
        [0, 0.8],
        [3, 0.2],
      ]),
    );
    const locks = new Uint8Array(8);
    locks[3] = 1;
    setVertexWeight(p, 220, 1, 0.8, locks);
    smoothAll(p, surface.adjacency!, 3, 0.5, locks);
    expect(jointWeight(p, 220, 1)).toBeLessThan(0.3);
    expect(jointWeight(p, 221, 1)).toBeGreaterThan(0);
    for (let v = 0; v < N; v++) expect(jointWeight(p, v, 3)).toBeCloseTo(0.2, 7);
    expectNormalized(p);
  });

  it('Mirror weights copies the left (+x) side onto the right with twin bones', () => {
    const p = paintableFromSkin(uniformSkin(N, [[0, 1]]));
    const stroke = beginStroke(p, { joint: 1 });
    dab(stroke, surface, brush({ radius: 0.4 }), [0.4, 0.1, 0]);
    dab(stroke, surface, brush({ radius: 0.4 }), [-0.5, -0.5, 0]); // right-side paint, to be replaced
    const mirror = buildPaintMirror(mesh.positions, JOINTS);
    mirrorWeights(p, mesh.positions, mirror);
    for (let v = 0; v < N; v++) {
      const x = mesh.positions[3 * v];
      const t = mirror.vertices[v];
      if (x < 0) {
        expect(jointWeight(p, v, 2)).toBe(jointWeight(p, t, 1));
        expect(jointWeight(p, v, 1)).toBe(0);
      }
    }
    expectNormalized(p);
  });

  it('the vertex inspector sets one weight, renormalizing the unlocked others', () => {
    const p = paintableFromSkin(
      uniformSkin(1, [
        [0, 0.5],
        [1, 0.3],
        [2, 0.2],
      ]),
    );
    const locks = new Uint8Array(8);
    locks[2] = 1;
    const { before, after } = recordEdit(p, (w) => setVertexWeight(w, 0, 3, 0.4, locks));
    expect(vertexInfluences(p, 0).map((i) => [i.joint, Number(i.weight.toFixed(6))])).toEqual([
      [3, 0.4],
      [0, 0.25],
      [2, 0.2],
      [1, 0.15],
    ]);
    expect(Array.from(before.weights)).toEqual(Array.from(Float32Array.from([0.5, 0.3, 0.2, 0])));
    expect(after.weights[0]).toBeCloseTo(0.4, 6);
    expect(() => setVertexWeight(p, 1, 0, 1)).toThrow(PaintError);
  });
});

describe('strokes', () => {
  it('with the document’s skin, leave every vertex the stroke did not change byte-identical to it', () => {
    // An 8-influence skin with odd slot orders and junk joints in zero slots.
    const skin: SkinWeights = { influences: 8, joints: new Uint16Array(8 * N), weights: new Float32Array(8 * N) };
    for (let v = 0; v < N; v++) {
      skin.joints.set([7, 3, 5, 0, 6, 2, 1, 4], 8 * v);
      skin.weights.set([0, 0.25, 0, 0.75, 0, 0, 0, 0], 8 * v);
    }
    const p = paintableFromSkin(skin);
    const stroke = beginStroke(p, { joint: 1 }, skin);
    const result = dab(stroke, surface, brush({ radius: 0.25 }), [0.3, 0.3, 0]);
    const { before, after } = endStroke(stroke);
    expect(before.weights).toEqual(skin.weights);
    expect(before.joints).toEqual(skin.joints);
    const changed = new Set(result.vertices);
    expect(changed.size).toBeGreaterThan(5);
    const now = skinFromPaintable(p);
    for (let v = 0; v < N; v++) {
      const got = [after.joints.subarray(8 * v, 8 * v + 8), after.weights.subarray(8 * v, 8 * v + 8)];
      if (changed.has(v)) {
        expect(Array.from(got[0].subarray(0, 4))).toEqual(Array.from(now.joints.subarray(4 * v, 4 * v + 4)));
        expect(Array.from(got[1])).toEqual([...now.weights.subarray(4 * v, 4 * v + 4), 0, 0, 0, 0]);
      } else {
        expect(got[0]).toEqual(skin.joints.subarray(8 * v, 8 * v + 8));
        expect(got[1]).toEqual(skin.weights.subarray(8 * v, 8 * v + 8));
      }
    }
    // recordEdit likewise rewrites only what a tool changed.
    const edit = recordEdit(p, (w) => setVertexWeight(w, 5, 6, 0.5), after);
    for (let v = 0; v < N; v++) {
      if (v === 5) continue;
      expect(edit.after.weights.subarray(8 * v, 8 * v + 8)).toEqual(after.weights.subarray(8 * v, 8 * v + 8));
    }
    expect(edit.after.weights[8 * 5]).toBe(0.5);
    expect(edit.after.joints[8 * 5]).toBe(6);
    expect(() =>
      beginStroke(p, { joint: 1 }, { influences: 4, joints: new Uint16Array(4), weights: new Float32Array(4) }),
    ).toThrow(PaintError);
  });

  it('produce independent before/after arrays, live GPU arrays equal to the result, and leave the input alone', () => {
    const skin = uniformSkin(N, [[0, 1]]);
    const original = skin.weights.slice();
    const p = paintableFromSkin(skin);
    const stroke = beginStroke(p, { joint: 1 });
    for (let k = 0; k < 10; k++) dab(stroke, surface, brush({}), [-0.5 + 0.1 * k, 0, 0]);
    const { before, after, first, end } = endStroke(stroke);
    expect(skin.weights).toEqual(original);
    expect(before.weights).toEqual(original);
    expect(before.weights).not.toBe(skin.weights);
    for (const a of [after.weights, after.joints]) {
      expect(a).not.toBe(before.weights);
      expect(a).not.toBe(before.joints);
      expect(a).not.toBe(stroke.live.weights);
      expect(a).not.toBe(stroke.live.joints);
    }
    expect(after.weights).toEqual(stroke.live.weights);
    expect(after.joints).toEqual(stroke.live.joints);
    after.weights[4 * 220] = 0.123;
    expect(before.weights[4 * 220]).toBe(1);
    // Changed only inside first..end.
    for (let v = 0; v < N; v++) {
      if (v < first || v >= end)
        expect(stroke.live.weights.subarray(4 * v, 4 * v + 4)).toEqual(before.weights.subarray(4 * v, 4 * v + 4));
    }
    expect(end - first).toBeGreaterThan(0);
    expect(() => dab(stroke, { ...surface, adjacency: null }, brush({ tool: 'smooth' }), [0, 0, 0])).toThrow(
      PaintError,
    );
  });
});
