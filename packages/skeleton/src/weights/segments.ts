// Bone segments: where each deforming bone lies in the mesh, and distances to it.
import type { Vec3 } from '../rig/transform';
import { boundingDiagonal } from '../mesh/bounds';
import type { BoneSegment } from './weights.types';

export interface BoneSegmentOptions {
  /**
   * Length of a leaf bone's segment, which has no child to end at. Default: half the distance from
   * its parent's joint (a finger tip as long as half its parent), or 10% of the skeleton's extent for a lone root.
   */
  leafLength?: number;
  /** `deforming[i] === false` leaves bone i out of the result (it still ends its parent's segment). */
  deforming?: readonly boolean[];
  /**
   * The mesh (xyz per vertex, mesh space). When given, a leaf points into the part of the mesh around it
   * instead of along +Y, which only Blender-made rigs honour: its tail goes to twice the centroid of the
   * vertices nearer to its joint than to any other joint (a head bone then ends near the crown, a hand
   * near the finger tips). A leaf with no such vertices keeps the +Y rule.
   */
  fitLeavesTo?: Float32Array;
}

/**
 * Segments of a skeleton at rest. `restWorldMatrices` holds 16 floats (column-major) per bone, in the
 * mesh's space (for a skinned glTF mesh: the inverse bind matrices, inverted); `parents[i]` is the index
 * of bone i's parent or -1 (any order: glTF skins need not list parents first).
 * Head = the bone's origin; tail = the origin of its first child that does not sit on the head, or for a
 * leaf an extension along the bone's +Y axis (glTF bones from Blender point along +Y).
 * The result keeps bone order, so a joint index is an index into it (minus excluded non-deforming bones).
 */
export function boneSegmentsFromSkeleton(
  restWorldMatrices: ArrayLike<number>,
  parents: ArrayLike<number>,
  names: readonly string[],
  options: BoneSegmentOptions = {},
): BoneSegment[] {
  const count = names.length;
  const heads: Vec3[] = [];
  for (let i = 0; i < count; i++) {
    const o = 16 * i;
    heads.push([restWorldMatrices[o + 12], restWorldMatrices[o + 13], restWorldMatrices[o + 14]]);
  }
  let extent = 0;
  for (const a of heads) for (const b of heads) extent = Math.max(extent, distance(a, b));
  const coincident = 1e-6 * (extent || 1);
  // A lone joint has no extent of its own; the mesh then says how long "short" is.
  const size = extent || (options.fitLeavesTo ? boundingDiagonal(options.fitLeavesTo) : 0) || 1;

  const segments: BoneSegment[] = [];
  for (let i = 0; i < count; i++) {
    if (options.deforming && options.deforming[i] === false) continue;
    const head = heads[i];
    let tail: Vec3 | null = null;
    for (let c = 0; c < count && !tail; c++) {
      if (parents[c] === i && distance(heads[c], head) > coincident) tail = heads[c];
    }
    if (!tail && options.fitLeavesTo) tail = fitLeaf(i, heads, options.fitLeavesTo, 1e-3 * size);
    if (!tail) {
      const o = 16 * i;
      let dir: Vec3 = [restWorldMatrices[o + 4], restWorldMatrices[o + 5], restWorldMatrices[o + 6]];
      const parent = parents[i];
      const parentLength = parent >= 0 ? distance(head, heads[parent]) : 0;
      if (Math.hypot(...dir) === 0 && parentLength > 0) dir = sub(head, heads[parent]);
      const length = options.leafLength ?? (parentLength > coincident ? 0.5 * parentLength : 0.1 * size);
      const norm = Math.hypot(...dir) || 1;
      tail = [
        head[0] + (dir[0] / norm) * length,
        head[1] + (dir[1] / norm) * length,
        head[2] + (dir[2] / norm) * length,
      ];
    }
    segments.push({ name: names[i], head: [...head], tail: [...tail] });
  }
  return segments;
}

/**
 * Tail of leaf i: head + 2·(centroid of the vertices whose nearest joint is i − head), or null when
 * no vertex is nearest to it or the tail would be shorter than `minLength` (a joint at its part's
 * centroid, where the centroid says nothing about a direction).
 */
function fitLeaf(i: number, heads: readonly Vec3[], positions: Float32Array, minLength: number): Vec3 | null {
  let sx = 0,
    sy = 0,
    sz = 0,
    count = 0;
  for (let v = 0; v + 2 < positions.length; v += 3) {
    const x = positions[v],
      y = positions[v + 1],
      z = positions[v + 2];
    let nearest = -1,
      best = Infinity;
    for (let j = 0; j < heads.length; j++) {
      const dx = x - heads[j][0],
        dy = y - heads[j][1],
        dz = z - heads[j][2];
      const d = dx * dx + dy * dy + dz * dz;
      if (d < best) {
        best = d;
        nearest = j;
      }
    }
    if (nearest === i) {
      sx += x;
      sy += y;
      sz += z;
      count++;
    }
  }
  if (count === 0) return null;
  const head = heads[i];
  const tail: Vec3 = [(2 * sx) / count - head[0], (2 * sy) / count - head[1], (2 * sz) / count - head[2]];
  return distance(tail, head) > minLength ? tail : null;
}

function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Segments packed for hot loops: head xyz, tail xyz per bone. */
export function packSegments(bones: readonly BoneSegment[]): Float64Array {
  const out = new Float64Array(6 * bones.length);
  bones.forEach((b, j) => {
    out.set(b.head, 6 * j);
    out.set(b.tail, 6 * j + 3);
  });
  return out;
}

/**
 * Closest point of packed segment `j` to p, written to `out` (xyz); returns the distance.
 * A zero-length segment is its head.
 */
export function closestOnSegment(
  segments: Float64Array,
  j: number,
  px: number,
  py: number,
  pz: number,
  out: Float64Array,
): number {
  const o = 6 * j;
  const ax = segments[o],
    ay = segments[o + 1],
    az = segments[o + 2];
  const dx = segments[o + 3] - ax,
    dy = segments[o + 4] - ay,
    dz = segments[o + 5] - az;
  const len2 = dx * dx + dy * dy + dz * dz;
  let t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy + (pz - az) * dz) / len2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const cx = ax + t * dx,
    cy = ay + t * dy,
    cz = az + t * dz;
  out[0] = cx;
  out[1] = cy;
  out[2] = cz;
  const ex = px - cx,
    ey = py - cy,
    ez = pz - cz;
  return Math.sqrt(ex * ex + ey * ey + ez * ez); // not Math.hypot: this is the hot loop of every bind
}
