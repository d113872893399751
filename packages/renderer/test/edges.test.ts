import { describe, expect, it } from 'vitest';
import { uniqueEdges } from '../src/gpu/primitiveGpu';

/** The edges as a set of "lo-hi" strings: the plain definition the fast version must agree with. */
function edgeSet(pairs: Uint32Array): string[] {
  const out: string[] = [];
  for (let i = 0; i < pairs.length; i += 2) out.push(`${pairs[i]}-${pairs[i + 1]}`);
  return out;
}

function oracle(indices: Uint32Array): Set<string> {
  const set = new Set<string>();
  for (let t = 0; t + 2 < indices.length; t += 3)
    for (let e = 0; e < 3; e++) {
      const a = indices[t + e],
        b = indices[t + ((e + 1) % 3)];
      set.add(`${Math.min(a, b)}-${Math.max(a, b)}`);
    }
  return set;
}

describe('wireframe edges', () => {
  it('lists each triangle edge once, lower vertex first, as the plain set of edges does', () => {
    // Two triangles sharing an edge, a degenerate one, and a trailing index that is no triangle.
    const indices = Uint32Array.from([0, 1, 2, 2, 1, 3, 4, 4, 5, 7]);
    const edges = edgeSet(uniqueEdges(indices));
    expect(edges.sort()).toEqual([...oracle(indices)].sort());
    expect(edges).toHaveLength(new Set(edges).size);
  });

  it('agrees with the plain set on a random mesh and a grid', () => {
    let seed = 7;
    const random = () => ((seed = (seed * 1103515245 + 12345) >>> 0) >>> 8) % 500;
    const soup = Uint32Array.from({ length: 3 * 4000 }, random);
    expect(edgeSet(uniqueEdges(soup)).sort()).toEqual([...oracle(soup)].sort());
    const side = 60;
    const grid: number[] = [];
    for (let y = 0; y + 1 < side; y++)
      for (let x = 0; x + 1 < side; x++) {
        const v = y * side + x;
        grid.push(v, v + 1, v + side, v + 1, v + side + 1, v + side);
      }
    const edges = edgeSet(uniqueEdges(Uint32Array.from(grid)));
    expect(edges.length).toBe(3 * (side - 1) * (side - 1) + 2 * (side - 1));
    expect(edges.sort()).toEqual([...oracle(Uint32Array.from(grid))].sort());
  });
});
