import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { TriangleBvh, createHit } from '../src/picking/bvh';
import { createRay, distanceToSegment2d, projectToCanvas, rayFromCanvas } from '../src/picking/ray';

/** Deterministic pseudo-random numbers (mulberry32). */
function random(seed: number): () => number {
  return () => {
    seed |= 0;
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The nearest hit by testing every triangle (reference for the BVH). */
function bruteForce(
  positions: Float32Array,
  o: number[],
  d: number[],
  facing: 'any' | 'front' | 'back',
): { t: number; triangle: number } {
  let best = { t: Infinity, triangle: -1 };
  for (let t = 0; t < positions.length / 9; t++) {
    const a = positions.subarray(9 * t, 9 * t + 3),
      b = positions.subarray(9 * t + 3, 9 * t + 6),
      c = positions.subarray(9 * t + 6, 9 * t + 9);
    const e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
      e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    const nd = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    if (nd === 0 || (facing === 'front' && nd > 0) || (facing === 'back' && nd < 0)) continue;
    const tt = (n[0] * (a[0] - o[0]) + n[1] * (a[1] - o[1]) + n[2] * (a[2] - o[2])) / nd;
    if (tt <= 0 || tt >= best.t) continue;
    const p = [o[0] + tt * d[0], o[1] + tt * d[1], o[2] + tt * d[2]];
    // Inside test: p on the inner side of all three edges.
    const inside = [
      [a, b],
      [b, c],
      [c, a],
    ].every(([u, v]) => {
      const edge = [v[0] - u[0], v[1] - u[1], v[2] - u[2]],
        rel = [p[0] - u[0], p[1] - u[1], p[2] - u[2]];
      const cr = [
        edge[1] * rel[2] - edge[2] * rel[1],
        edge[2] * rel[0] - edge[0] * rel[2],
        edge[0] * rel[1] - edge[1] * rel[0],
      ];
      return cr[0] * n[0] + cr[1] * n[1] + cr[2] * n[2] >= -1e-9;
    });
    if (inside) best = { t: tt, triangle: t };
  }
  return best;
}

describe('TriangleBvh', () => {
  it('finds the same nearest triangle as testing every triangle, for any facing', () => {
    const rand = random(7);
    const triangles = 2000;
    const positions = new Float32Array(9 * triangles);
    for (let t = 0; t < triangles; t++) {
      const cx = rand() * 10 - 5,
        cy = rand() * 10 - 5,
        cz = rand() * 10 - 5;
      for (let k = 0; k < 9; k++) positions[9 * t + k] = [cx, cy, cz][k % 3] + (rand() - 0.5);
    }
    const bvh = new TriangleBvh(positions, null);
    expect(bvh.triangleCount).toBe(triangles);
    let hits = 0;
    for (let r = 0; r < 300; r++) {
      const o = [rand() * 20 - 10, rand() * 20 - 10, 12];
      const target = [rand() * 8 - 4, rand() * 8 - 4, rand() * 8 - 4];
      const d = [target[0] - o[0], target[1] - o[1], target[2] - o[2]];
      const len = Math.hypot(d[0], d[1], d[2]);
      d.forEach((_, k) => (d[k] /= len));
      for (const facing of ['any', 'front', 'back'] as const) {
        const hit = createHit();
        const found = bvh.raycast(o[0], o[1], o[2], d[0], d[1], d[2], 0, facing, hit);
        const expected = bruteForce(positions, o, d, facing);
        expect(found).toBe(expected.triangle >= 0);
        if (found) {
          hits++;
          expect(hit.t).toBeCloseTo(expected.t, 4);
          expect(hit.triangle).toBe(expected.triangle);
        }
      }
    }
    expect(hits).toBeGreaterThan(300);
  });

  it('gives barycentrics that reconstruct the hit point, and honours tMin for the exit', () => {
    // Two parallel quads facing +Z (z = 1) and -Z (z = -1): a slab the ray enters and leaves.
    const positions = new Float32Array([
      -1,
      -1,
      1,
      1,
      -1,
      1,
      1,
      1,
      1, // front, counter-clockwise seen from +Z
      -1,
      -1,
      -1,
      1,
      1,
      -1,
      1,
      -1,
      -1, // back, counter-clockwise seen from -Z
    ]);
    const bvh = new TriangleBvh(positions, null);
    const hit = createHit();
    expect(bvh.raycast(0.5, -0.2, 5, 0, 0, -1, 0, 'any', hit)).toBe(true);
    expect(hit.triangle).toBe(0);
    expect(hit.t).toBeCloseTo(4, 6);
    const w = [1 - hit.u - hit.v, hit.u, hit.v];
    const x = w[0] * -1 + w[1] * 1 + w[2] * 1,
      y = w[0] * -1 + w[1] * -1 + w[2] * 1;
    expect(x).toBeCloseTo(0.5, 6);
    expect(y).toBeCloseTo(-0.2, 6);
    const exit = createHit();
    expect(bvh.raycast(0.5, -0.2, 5, 0, 0, -1, hit.t, 'back', exit)).toBe(true);
    expect(exit.triangle).toBe(1);
    expect(exit.t).toBeCloseTo(6, 6);
    // The front face is not back-facing for this ray.
    const none = createHit();
    expect(bvh.raycast(0.5, -0.2, 5, 0, 0, -1, 0, 'front', none)).toBe(true);
    expect(none.triangle).toBe(0);
    expect(bvh.raycast(0.5, -0.2, 5, 0, 0, -1, 4.5, 'front', createHit())).toBe(false);
  });

  it('handles indexed meshes and axis-parallel rays through shared edges', () => {
    // A unit quad in the XY plane as two indexed triangles; a ray exactly through the diagonal still hits.
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
    const bvh = new TriangleBvh(positions, new Uint32Array([0, 1, 2, 0, 2, 3]));
    const hit = createHit();
    expect(bvh.raycast(0.5, 0.5, 1, 0, 0, -1, 0, 'any', hit)).toBe(true);
    expect(hit.t).toBeCloseTo(1, 6);
    expect(bvh.vertex(hit.triangle, 0)).toBe(0);
    expect(bvh.raycast(2, 2, 1, 0, 0, -1, 0, 'any', createHit())).toBe(false);
  });
});

describe('rays and projection', () => {
  it('casts the ray through a canvas point that projects back onto it', () => {
    const view = mat4.lookAt(mat4.create(), [3, 2, 5], [0, 0.5, 0], [0, 1, 0]);
    const projection = mat4.perspective(mat4.create(), 0.8, 4 / 3, 0.1, 100);
    const vp = mat4.multiply(mat4.create(), projection, view);
    const inverse = mat4.invert(mat4.create(), vp)!;
    const ray = rayFromCanvas(inverse, 100, 50, 400, 300, createRay());
    expect(Math.hypot(...ray.direction)).toBeCloseTo(1, 9);
    const point = [0, 1, 2].map((k) => ray.origin[k] + 7 * ray.direction[k]);
    const out = new Float64Array(2);
    expect(projectToCanvas(vp, point[0], point[1], point[2], 400, 300, out)).toBe(true);
    expect(out[0]).toBeCloseTo(100, 2);
    expect(out[1]).toBeCloseTo(50, 2);
    // The target projects to the canvas centre.
    projectToCanvas(vp, 0, 0.5, 0, 400, 300, out);
    expect(out[0]).toBeCloseTo(200, 6);
    expect(out[1]).toBeCloseTo(150, 6);
    // Behind the camera: no projection.
    expect(projectToCanvas(vp, 6, 4, 10, 400, 300, out)).toBe(false);
  });

  it('measures point-to-segment distance in 2D', () => {
    expect(distanceToSegment2d(0, 1, -1, 0, 1, 0)).toBeCloseTo(1);
    expect(distanceToSegment2d(3, 0, -1, 0, 1, 0)).toBeCloseTo(2);
    expect(distanceToSegment2d(1, 1, 0, 0, 0, 0)).toBeCloseTo(Math.SQRT2);
  });
});
