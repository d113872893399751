import { describe, expect, it } from 'vitest';
import { boundingBox, boundingDiagonal } from '../src/mesh/bounds';
import { buildVertexGrid, nearestVertex } from '../src/mesh/vertexGrid';

describe('vertex grid over a subset of points', () => {
  it('finds the nearest of its points, as a brute-force search does, also for queries outside the grid', () => {
    let seed = 11;
    const rand = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const n = 500;
    // Points on a sphere (a surface, as the grid expects) plus some inside; only every other one is in the grid.
    const positions = new Float64Array(3 * n);
    for (let v = 0; v < n; v++) {
      const z = 2 * rand() - 1,
        t = 2 * Math.PI * rand(),
        r = v % 7 === 0 ? 0.5 : 1;
      positions.set([r * Math.sqrt(1 - z * z) * Math.cos(t), r * Math.sqrt(1 - z * z) * Math.sin(t), r * z], 3 * v);
    }
    const points = Int32Array.from({ length: n / 2 }, (_, i) => 2 * i);
    // The default cells, and cells so small that the search sphere doubles many times before it finds a point.
    const grids = [
      buildVertexGrid(positions, { points, count: points.length }),
      buildVertexGrid(positions, { points, cellSize: 0.01 }),
    ];
    for (let q = 0; q < 200; q++) {
      const x = 6 * rand() - 3,
        y = 6 * rand() - 3,
        z = 6 * rand() - 3;
      let best = -1,
        bestDistance = Infinity;
      for (const p of points) {
        const d = Math.hypot(positions[3 * p] - x, positions[3 * p + 1] - y, positions[3 * p + 2] - z);
        if (d < bestDistance) [best, bestDistance] = [p, d];
      }
      for (const grid of grids) expect(nearestVertex(grid, x, y, z)).toBe(best);
      // Within a radius: the same point when it is that near, else none.
      const radius = 1.5;
      expect(nearestVertex(grids[0], x, y, z, radius)).toBe(bestDistance <= radius ? best : -1);
    }
    expect(nearestVertex(buildVertexGrid(positions, { points, count: 0 }), 0, 0, 0)).toBe(-1);
  });
});

describe('bounds', () => {
  it('boxes every vertex or only the given ones', () => {
    const positions = [0, 0, 0, 1, 2, 3, -1, 5, 0];
    expect(boundingBox(positions)).toEqual({ min: [-1, 0, 0], max: [1, 5, 3] });
    expect(boundingBox(positions, [1, 0], 1)).toEqual({ min: [1, 2, 3], max: [1, 2, 3] });
    expect(boundingDiagonal([0, 0, 0, 3, 4, 0])).toBe(5);
    expect(boundingDiagonal([1, 2, 3])).toBe(0);
    expect(boundingDiagonal([])).toBe(0);
  });
});
