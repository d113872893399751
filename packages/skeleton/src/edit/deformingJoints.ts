// Which joints of an imported skin get weights when it is reweighted (glTF has no "deform" flag).
import type { BindInput } from '../weights/weights.types';

/**
 * Which joints get weights. glTF has no "deform" flag, so two kinds of helper joints are recognized and
 * left out (they still end their parent's segment, and keep their place in the joint list):
 * - a zero-length joint: it has child joints and all of them sit on its head (Fox's `_rootJoint`):
 *   the children carry the same place with a direction;
 * - a placement root outside the mesh: a joint on the trunk of the hierarchy (every other joint is its
 *   ancestor or descendant) whose head lies outside the surface, like a root bone on the ground between
 *   the feet (Fox's `b_Root_00`), which would otherwise take the belly above it.
 * If that would leave no joint, every joint deforms.
 */
export function deformingJoints(
  bind: ArrayLike<number>,
  parents: readonly number[],
  mesh: Omit<BindInput, 'bones'>,
): boolean[] {
  const count = parents.length;
  const head = (j: number) => [bind[16 * j + 12], bind[16 * j + 13], bind[16 * j + 14]] as const;
  const children = parents.map((_, j) => parents.flatMap((p, c) => (p === j ? [c] : [])));
  const extent = Math.max(1e-12, ...parents.flatMap((_, a) => parents.map((_, b) => distance(head(a), head(b)))));
  // Proper ancestors and descendants of each joint, counted in one walk up from every joint.
  const ancestors = new Array<number>(count).fill(0);
  const descendants = new Array<number>(count).fill(0);
  for (let j = 0; j < count; j++) {
    for (let p = parents[j]; p >= 0 && ancestors[j] < count; p = parents[p]) {
      ancestors[j]++;
      descendants[p]++;
    }
  }

  const deforming = parents.map((_, j) => {
    const zeroLength = children[j].length > 0 && children[j].every((c) => distance(head(c), head(j)) <= 1e-6 * extent);
    if (zeroLength) return false;
    const onTrunk = descendants[j] + ancestors[j] === count - 1;
    return !(onTrunk && count > 1 && !insideMesh(head(j), mesh));
  });
  return deforming.some(Boolean) ? deforming : deforming.map(() => true);
}

/**
 * Whether a point is enclosed by the mesh: rays along ±x, ±y and ±z all hit it, but one (a hole, an open
 * neck). Not the parity of crossings, which is wrong where closed parts overlap (a robot's hip inside its
 * thigh and its pelvis). Brute force over the triangles: it runs for the few trunk joints only.
 */
function insideMesh(point: readonly [number, number, number], mesh: Omit<BindInput, 'bones'>): boolean {
  let escapes = 0;
  for (let axis = 0; axis < 3; axis++) for (const sign of [1, -1]) if (!rayHitsMesh(point, axis, sign, mesh)) escapes++;
  return escapes <= 1;
}

/** Whether the ray from `point` along ±axis (slightly tilted, so that it misses edges) hits a triangle. */
function rayHitsMesh(
  point: readonly [number, number, number],
  axis: number,
  sign: number,
  mesh: Omit<BindInput, 'bones'>,
): boolean {
  const { positions, indices } = mesh;
  const dir = [1.13e-3, 0.71e-3, 0.37e-3];
  dir[axis] = sign;
  const [dx, dy, dz] = dir;
  const triangleCount = indices ? indices.length / 3 : positions.length / 9;
  for (let f = 0; f < triangleCount; f++) {
    const a = 3 * (indices ? indices[3 * f] : 3 * f);
    const b = 3 * (indices ? indices[3 * f + 1] : 3 * f + 1);
    const c = 3 * (indices ? indices[3 * f + 2] : 3 * f + 2);
    // Möller–Trumbore, two-sided, t > 0.
    const e1x = positions[b] - positions[a],
      e1y = positions[b + 1] - positions[a + 1],
      e1z = positions[b + 2] - positions[a + 2];
    const e2x = positions[c] - positions[a],
      e2y = positions[c + 1] - positions[a + 1],
      e2z = positions[c + 2] - positions[a + 2];
    const px = dy * e2z - dz * e2y,
      py = dz * e2x - dx * e2z,
      pz = dx * e2y - dy * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    if (det === 0) continue;
    const sx = point[0] - positions[a],
      sy = point[1] - positions[a + 1],
      sz = point[2] - positions[a + 2];
    const u = (sx * px + sy * py + sz * pz) / det;
    if (u < 0 || u > 1) continue;
    const qx = sy * e1z - sz * e1y,
      qy = sz * e1x - sx * e1z,
      qz = sx * e1y - sy * e1x;
    const v = (dx * qx + dy * qy + dz * qz) / det;
    if (v < 0 || u + v > 1) continue;
    if ((e2x * qx + e2y * qy + e2z * qz) / det > 0) return true;
  }
  return false;
}

function distance(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
