// Refining a coarse mesh before solving: bone heat needs edges shorter than the distance to the bones.
import { closestOnSegment } from './segments';

/** Refine while the mean edge is longer than this share of the mean vertex-to-bone distance. */
const COARSE_RATIO = 0.5;
/** Never refine past this many triangles (each pass multiplies them by 4). */
const MAX_REFINED_TRIANGLES = 20000;

export interface RefinedMesh {
  /** Vertex count; the first `original` vertices are the input's, in order. */
  readonly count: number;
  readonly positions: Float64Array;
  readonly triangles: Uint32Array;
}

/**
 * Midpoint subdivision (each triangle into four) repeated while the mesh is coarse next to its bones.
 * Why: heat falls off over about the distance d to the bones, so on a low-poly limb whose edges are
 * longer than d (a cylinder of three rings) the discrete solution is a hard split at one ring, however
 * smooth the true one is. Subdividing resolves the fall-off; the input's vertices keep their indices,
 * so their weights are read straight off the refined solve.
 */
export function refineForHeat(
  positions: Float64Array,
  count: number,
  triangles: Uint32Array,
  segments: Float64Array,
): RefinedMesh {
  let mesh: RefinedMesh = { count, positions, triangles };
  const boneDistance = meanBoneDistance(positions, count, segments);
  if (!(boneDistance > 0)) return mesh;
  let edge = meanEdgeLength(positions, triangles);
  while (edge > COARSE_RATIO * boneDistance && (4 * mesh.triangles.length) / 3 <= MAX_REFINED_TRIANGLES) {
    mesh = subdivideMidpoints(mesh);
    edge /= 2;
  }
  return mesh;
}

function meanBoneDistance(positions: Float64Array, count: number, segments: Float64Array): number {
  const closest = new Float64Array(3);
  const boneCount = segments.length / 6;
  let sum = 0;
  for (let v = 0; v < count; v++) {
    let best = Infinity;
    for (let j = 0; j < boneCount; j++) {
      best = Math.min(
        best,
        closestOnSegment(segments, j, positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], closest),
      );
    }
    sum += best;
  }
  return count ? sum / count : 0;
}

function meanEdgeLength(positions: Float64Array, triangles: Uint32Array): number {
  let sum = 0;
  for (let f = 0; f < triangles.length; f += 3) {
    for (let k = 0; k < 3; k++) {
      const a = 3 * triangles[f + k],
        b = 3 * triangles[f + ((k + 1) % 3)];
      sum += Math.hypot(
        positions[a] - positions[b],
        positions[a + 1] - positions[b + 1],
        positions[a + 2] - positions[b + 2],
      );
    }
  }
  return triangles.length ? sum / triangles.length : 0;
}

/** One pass of midpoint subdivision; edge midpoints are shared between the two triangles of an edge. */
export function subdivideMidpoints(mesh: RefinedMesh): RefinedMesh {
  const { count, positions, triangles } = mesh;
  const midpoints = new Map<number, number>();
  // At most one new vertex per triangle corner (edges are shared, so about half of that in a closed mesh).
  const out = new Float64Array(3 * count + 3 * triangles.length);
  out.set(positions.subarray(0, 3 * count));
  let next = count;
  const midpoint = (a: number, b: number): number => {
    const key = a < b ? a * count + b : b * count + a;
    let m = midpoints.get(key);
    if (m === undefined) {
      m = next++;
      midpoints.set(key, m);
      out[3 * m] = 0.5 * (positions[3 * a] + positions[3 * b]);
      out[3 * m + 1] = 0.5 * (positions[3 * a + 1] + positions[3 * b + 1]);
      out[3 * m + 2] = 0.5 * (positions[3 * a + 2] + positions[3 * b + 2]);
    }
    return m;
  };
  const refined = new Uint32Array(4 * triangles.length);
  let t = 0;
  const put = (x: number, y: number, z: number) => {
    refined[t++] = x;
    refined[t++] = y;
    refined[t++] = z;
  };
  for (let f = 0; f < triangles.length; f += 3) {
    const a = triangles[f],
      b = triangles[f + 1],
      c = triangles[f + 2];
    const ab = midpoint(a, b),
      bc = midpoint(b, c),
      ca = midpoint(c, a);
    put(a, ab, ca);
    put(ab, b, bc);
    put(ca, bc, c);
    put(ab, bc, ca);
  }
  return { count: next, positions: out.slice(0, 3 * next), triangles: refined };
}
