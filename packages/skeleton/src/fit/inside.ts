// Every fitted joint inside the body. In the fit's grid, a joint whose cell is near the skin or outside moves
// to the nearest cell well inside (the mirror image follows, as only one side is placed); on the mesh itself,
// a ray-parity test tells which joints are outside (after a user's edit, before a bind).
import { createHit, TriangleBvh } from '../mesh/triangleBvh';
import type { Vec3 } from './frame';
import type { PlacedJoints } from './humanoid';
import { cellAt, cellCentre, voxelIndex, type FitSurface, type Voxels } from './voxels';

/** Moves each placed joint that is not at least a cell inside to the nearest cell that is (in the frame). */
export function pullInside(placed: PlacedJoints, v: Voxels, distance: Float32Array): void {
  for (const [name, p] of placed.at) {
    const c = cellAt(v, p[0], p[1], p[2]);
    if (c >= 0 && distance[c] > 0) continue;
    const i = Math.floor((p[0] - v.min[0]) / v.cell),
      j = Math.floor((p[1] - v.min[1]) / v.cell),
      k = Math.floor((p[2] - v.min[2]) / v.cell);
    let best = -1,
      bestD = Infinity;
    // Centre joints stay on the mirror plane: search only the column of cells holding x = 0.
    const centreLine = p[0] === 0;
    for (let r = 1; r < Math.max(v.nx, v.ny, v.nz) && best < 0; r++)
      for (let dk = -r; dk <= r; dk++)
        for (let dj = -r; dj <= r; dj++)
          for (let di = centreLine ? 0 : -r; di <= (centreLine ? 0 : r); di++) {
            const a = i + di,
              b = j + dj,
              cc = k + dk;
            if (a < 0 || b < 0 || cc < 0 || a >= v.nx || b >= v.ny || cc >= v.nz) continue;
            const q = voxelIndex(v, a, b, cc);
            if (distance[q] < 1) continue; // well inside, not on the skin
            const d = di * di + dj * dj + dk * dk;
            if (d < bestD) {
              bestD = d;
              best = q;
            }
          }
    if (best < 0) continue;
    const moved = cellCentre(v, best);
    if (centreLine) moved[0] = 0;
    placed.at.set(name, moved);
    placed.confidence.set(name, Math.min(placed.confidence.get(name) ?? 0.5, 0.5));
  }
}

/** Ray parity on each surface along three skew directions; inside when two of three say so, in any part. */
export function insideTest(surfaces: readonly FitSurface[]): (p: readonly number[]) => boolean {
  const bvhs = surfaces.map((s) => new TriangleBvh(s.positions, s.indices));
  const directions: Vec3[] = [
    [0.5773, 0.5774, 0.5775],
    [-0.6124, 0.3536, 0.7071],
    [0.2673, -0.8018, 0.5345],
  ];
  const hit = createHit();
  const crossings = (bvh: TriangleBvh, p: readonly number[], d: Vec3) => {
    let n = 0,
      t = 0;
    while (bvh.raycast(p[0], p[1], p[2], d[0], d[1], d[2], t, 'any', hit)) {
      n++;
      t = hit.t + 1e-7;
      hit.t = Infinity;
    }
    return n;
  };
  return (p) => bvhs.some((bvh) => directions.filter((d) => crossings(bvh, p, d) % 2 === 1).length >= 2);
}

/** The names of the joints outside the surfaces (a warning before binding). */
export function jointsOutside(
  surfaces: readonly FitSurface[],
  joints: readonly { readonly name: string; readonly at: readonly number[] }[],
): string[] {
  const inside = insideTest(surfaces);
  return joints.filter((j) => !inside(j.at)).map((j) => j.name);
}
