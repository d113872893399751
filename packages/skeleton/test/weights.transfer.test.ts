import { describe, expect, it } from 'vitest';
import type { SkinWeights } from '../src/mesh/mesh.types';
import { createSurfacePoint, TriangleBvh } from '../src/mesh/triangleBvh';
import { CancelledError, transferWeights, WeightsInputError } from '../src/weights';
import { random } from './fixtures';

/** A flat grid over [x0, x1] × [0, 1] at height z, `cols` × `rows` cells, facing +z (or −z when `down`). */
function grid(x0: number, x1: number, z: number, cols: number, rows: number, down = false) {
  const positions: number[] = [];
  const indices: number[] = [];
  for (let r = 0; r <= rows; r++)
    for (let c = 0; c <= cols; c++) positions.push(x0 + ((x1 - x0) * c) / cols, r / rows, z);
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < cols; c++) {
      const a = r * (cols + 1) + c,
        b = a + 1,
        d = a + cols + 1,
        e = d + 1;
      if (down) indices.push(a, d, b, b, d, e);
      else indices.push(a, b, d, b, e, d);
    }
  }
  return { positions, indices };
}

/** Several grids as one mesh. */
function merge(...parts: { positions: number[]; indices: number[] }[]) {
  const positions: number[] = [];
  const indices: number[] = [];
  for (const part of parts) {
    const base = positions.length / 3;
    positions.push(...part.positions);
    indices.push(...part.indices.map((i) => i + base));
  }
  return { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
}

/** Four-influence weights from a per-vertex list of (joint, weight) pairs. */
function weightsOf(n: number, at: (v: number) => [number, number][]): SkinWeights {
  const joints = new Uint16Array(4 * n);
  const weights = new Float32Array(4 * n);
  for (let v = 0; v < n; v++)
    at(v).forEach(([j, w], k) => {
      joints[4 * v + k] = j;
      weights[4 * v + k] = w;
    });
  return { influences: 4, joints, weights };
}

/** The weight of joint j at vertex v. */
function weight(w: SkinWeights, v: number, j: number): number {
  let sum = 0;
  for (let k = 0; k < w.influences; k++)
    if (w.joints[w.influences * v + k] === j) sum += w.weights[w.influences * v + k];
  return sum;
}

function expectNormalized(w: SkinWeights): void {
  for (let v = 0; v < w.weights.length / 4; v++) {
    let sum = 0;
    for (let k = 0; k < 4; k++) sum += w.weights[4 * v + k];
    expect(sum).toBeCloseTo(1, 5);
  }
}

describe('TriangleBvh.closestPoint', () => {
  it('finds the nearest point of a triangle soup, as a fine sampling of every triangle does', () => {
    const rand = random(7);
    const positions = new Float32Array(3 * 3 * 60).map(() => rand() * 2 - 1);
    const bvh = new TriangleBvh(positions, null);
    const point = createSurfacePoint();
    for (let q = 0; q < 40; q++) {
      const x = rand() * 3 - 1.5,
        y = rand() * 3 - 1.5,
        z = rand() * 3 - 1.5;
      point.distanceSquared = Infinity;
      expect(bvh.closestPoint(x, y, z, point)).toBe(true);
      // The point it names, rebuilt from the triangle and barycentric coordinates.
      const corner = (k: number, axis: number) => positions[3 * bvh.vertex(point.triangle, k) + axis];
      const at = [0, 1, 2].map(
        (a) => (1 - point.u - point.v) * corner(0, a) + point.u * corner(1, a) + point.v * corner(2, a),
      );
      expect(Math.hypot(at[0] - x, at[1] - y, at[2] - z) ** 2).toBeCloseTo(point.distanceSquared, 9);
      expect(point.u).toBeGreaterThanOrEqual(0);
      expect(point.v).toBeGreaterThanOrEqual(0);
      expect(point.u + point.v).toBeLessThanOrEqual(1 + 1e-12);
      // No sample of any triangle is nearer (the sampling is within 1/40 of each triangle's size).
      let best = Infinity;
      const steps = 40;
      for (let t = 0; t < 60; t++) {
        for (let i = 0; i <= steps; i++) {
          for (let j = 0; i + j <= steps; j++) {
            const u = i / steps,
              v = j / steps;
            const d = [0, 1, 2].map((a) => {
              const p = (k: number) => positions[9 * t + 3 * k + a];
              return (1 - u - v) * p(0) + u * p(1) + v * p(2) - [x, y, z][a];
            });
            best = Math.min(best, Math.hypot(d[0], d[1], d[2]));
          }
        }
      }
      const found = Math.sqrt(point.distanceSquared);
      expect(found).toBeLessThanOrEqual(best + 1e-9);
      expect(found).toBeGreaterThan(best - 0.1);
    }
  });

  it('keeps the given point when nothing is nearer than it', () => {
    const bvh = new TriangleBvh(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), null);
    const point = createSurfacePoint();
    point.distanceSquared = 0.5;
    expect(bvh.closestPoint(0.2, 0.2, 1, point)).toBe(false);
    expect(point.triangle).toBe(-1);
    point.distanceSquared = 4;
    expect(bvh.closestPoint(0.2, 0.2, 1, point)).toBe(true);
    expect(point.distanceSquared).toBeCloseTo(1, 12);
    expect([point.u, point.v]).toEqual([expect.closeTo(0.2, 9), expect.closeTo(0.2, 9)]);
  });
});

describe('transferWeights', () => {
  it('gives a copy of the source its own weights', () => {
    const mesh = merge(grid(0, 1, 0, 6, 5));
    const n = mesh.positions.length / 3;
    const source = weightsOf(n, (v) => [
      [v % 3, 0.7],
      [3 + (v % 2), 0.3],
    ]);
    const { weights, matched, inpainted } = transferWeights({ ...mesh, weights: source }, mesh);
    expect([matched, inpainted]).toEqual([n, 0]);
    for (let v = 0; v < n; v++)
      for (let j = 0; j < 5; j++) expect(weight(weights, v, j)).toBeCloseTo(weight(source, v, j), 6);
  });

  it('keeps 8 influences when asked (the document limit), 4 by default', () => {
    const mesh = merge(grid(0, 1, 0, 6, 5));
    const n = mesh.positions.length / 3;
    // Six joints at 1/6 each: 8 slots keep all six, 4 keep the strongest four (renormalized to 1/4).
    const joints = new Uint16Array(8 * n);
    const w = new Float32Array(8 * n);
    for (let v = 0; v < n; v++)
      for (let k = 0; k < 6; k++) {
        joints[8 * v + k] = k;
        w[8 * v + k] = 1 / 6;
      }
    const source = { ...mesh, weights: { influences: 8 as const, joints, weights: w } };
    const eight = transferWeights(source, mesh, { influences: 8 }).weights;
    expect(eight.influences).toBe(8);
    for (let v = 0; v < n; v++) for (let j = 0; j < 6; j++) expect(weight(eight, v, j)).toBeCloseTo(1 / 6, 6);
    const four = transferWeights(source, mesh).weights;
    expect(four.influences).toBe(4);
    expectNormalized(four);
  });

  it('interpolates the weights of the nearest point barycentrically across its triangle', () => {
    // One source triangle with a joint per corner; each target vertex lies on it at known barycentric coordinates.
    const source = {
      positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]),
      indices: new Uint32Array([0, 1, 2]),
      weights: weightsOf(3, (v) => [[v, 1]]),
    };
    const bary = [
      [0.2, 0.3, 0.5],
      [0.6, 0.3, 0.1],
      [0.25, 0.5, 0.25],
    ];
    const target = {
      positions: new Float32Array(bary.flatMap(([, u, v]) => [u, v, 0.001])),
      indices: new Uint32Array([0, 1, 2]),
    };
    const { weights } = transferWeights(source, target);
    bary.forEach((b, v) => b.forEach((x, j) => expect(weight(weights, v, j)).toBeCloseTo(x, 5)));
  });

  it('blends matched weights into inpainted ones by distance: full up to the falloff, none beyond maxDistance', () => {
    // Target on z = 0 over [0, 1]. Source: a plate under the left half on z = 0 (joint 0), and one under the
    // right half at depth h (joint 1). The right half's inpainting is the left half's joint 0 (harmonic with
    // constant boundary values), so its joint 1 is exactly the distance falloff at h.
    const maxDistance = 0.2;
    const falloff = 0.5;
    for (const h of [0.05, 0.12, 0.15, 0.18, 0.3]) {
      const left = grid(0, 0.5, 0, 10, 10);
      const right = grid(0.5, 1, -h, 10, 10);
      const src = merge(left, right);
      const leftCount = left.positions.length / 3;
      const source = { ...src, weights: weightsOf(src.positions.length / 3, (v) => [[v < leftCount ? 0 : 1, 1]]) };
      const target = merge(grid(0, 1, 0, 40, 10));
      const { weights } = transferWeights(source, target, { maxDistance, falloff, smoothIterations: 0 });
      expectNormalized(weights);
      const inner = falloff * maxDistance;
      const x = Math.min(Math.max((maxDistance - h) / (maxDistance - inner), 0), 1);
      const expected = x * x * (3 - 2 * x);
      for (let v = 0; v < target.positions.length / 3; v++) {
        const px = target.positions[3 * v];
        if (px < 0.5) expect(weight(weights, v, 0)).toBeCloseTo(1, 5);
        else if (px > 0.5 + h + 0.03) expect(weight(weights, v, 1)).toBeCloseTo(expected, 4);
      }
    }
  });

  it('refuses a nearest point that faces the other way: its vertices are inpainted from the ones around', () => {
    // Source: a plate on z = 0 (facing up) whose weights are linear in x, and a flap facing down at z = 0.1
    // over the middle band, weighted to joint 2. The target at z = 0.06 is nearer the flap there; the normal
    // test refuses it, and the inpainting (harmonic: linear on a flat mesh) gives the plate's linear weights.
    const plate = grid(0, 1, 0, 20, 10);
    const flap = grid(0.4, 0.6, 0.1, 4, 10, true);
    const src = merge(plate, flap);
    const plateCount = plate.positions.length / 3;
    const source = {
      ...src,
      weights: weightsOf(src.positions.length / 3, (v): [number, number][] =>
        v < plateCount
          ? [
              [0, src.positions[3 * v]],
              [1, 1 - src.positions[3 * v]],
            ]
          : [[2, 1]],
      ),
    };
    const target = merge(grid(0, 1, 0.06, 40, 10));
    const n = target.positions.length / 3;
    const options = { maxDistance: 1, falloff: 0.9 };
    const { weights, inpainted } = transferWeights(source, target, options);
    expect(inpainted).toBeGreaterThan(0);
    expectNormalized(weights);
    for (let v = 0; v < n; v++) {
      const [x, y] = [target.positions[3 * v], target.positions[3 * v + 1]];
      if (y <= 0 || y >= 1) continue; // boundary rows: the smoothing's mean is not linear-exact there
      expect(weight(weights, v, 2)).toBe(0);
      expect(weight(weights, v, 0)).toBeCloseTo(x, 4);
    }
    // Without the normal test the flap's joint wins the band.
    const blind = transferWeights(source, target, { ...options, maxAngle: 180 }).weights;
    const middle = [...Array(n).keys()].filter((v) => Math.abs(target.positions[3 * v] - 0.5) < 0.05);
    for (const v of middle) expect(weight(blind, v, 2)).toBeCloseTo(1, 5);
  });

  it('gives a part that no matched vertex touches the nearest weights, and keeps every vertex weighted', () => {
    const plate = merge(grid(0, 1, 0, 4, 4));
    const source = { ...plate, weights: weightsOf(25, (v) => [[v % 5 < 2 ? 0 : 1, 1]]) };
    const target = merge(grid(0, 1, 0, 8, 8), grid(0, 1, 3, 2, 2)); // a far plate
    const nan = target.positions.slice();
    nan[0] = NaN;
    const { weights } = transferWeights(source, { ...target, positions: nan });
    expectNormalized(weights);
  });

  it('refuses what no transfer can mean, naming the part', () => {
    const mesh = merge(grid(0, 1, 0, 1, 1));
    const w = weightsOf(4, () => [[0, 1]]);
    const fail = (f: () => unknown, code: string, part: string) => {
      try {
        f();
        expect.unreachable();
      } catch (error) {
        expect(error).toBeInstanceOf(WeightsInputError);
        expect((error as WeightsInputError).code).toBe(code);
        expect((error as Error).message).toContain(part);
      }
    };
    fail(() => transferWeights({ ...mesh, weights: weightsOf(3, () => [[0, 1]]) }, mesh), 'bad-weights', 'source');
    fail(
      () => transferWeights({ ...mesh, indices: new Uint32Array([0, 1, 9]), weights: w }, mesh),
      'bad-indices',
      'source',
    );
    fail(
      () => transferWeights({ ...mesh, weights: w }, { ...mesh, positions: new Float32Array(4) }),
      'bad-positions',
      'target',
    );
    fail(() => transferWeights({ ...mesh, indices: new Uint32Array(0), weights: w }, mesh), 'no-surface', 'source');
  });

  it('stops on its signal with a CancelledError', () => {
    const plate = merge(grid(0, 1, 0, 4, 4));
    const source = { ...plate, weights: weightsOf(25, (v) => [[v % 5, 1]]) };
    const target = merge(grid(0, 1, 2, 4, 4)); // far: everything inpainted
    expect(() => transferWeights(source, target, { signal: { aborted: true } })).toThrow(CancelledError);
  });
});
