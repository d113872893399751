// Mirrored poses (Blender's paste flipped): the pose a bone's twin needs to be the mirror image, in the X = 0
// plane of the character, of the bone as posed. Twins are found by the weight painting's .L/.R naming rules.
//
// With S = diag(−1, 1, 1), the mirror image of a posed world frame W is S·W·S (reflected on both sides, so it
// stays a proper rigid motion). Write a bone's posed local as rest · D (see relative.ts) and let the twin's
// world rest frame be the mirrored one turned by a fixed E: Wᵣ = S·Wₗ·S·E at rest. Going down the chain, the
// twin is the mirror image at every depth exactly when Dᵣ = E⁻¹·(S·Dₗ·S)·E. For a quaternion, S·R(q)·S is
// R(x, −y, −z, w), and S·T(t)·S is T(−x, y, z): the usual glTF mirror. E is the identity where the two sides'
// rest frames are mirror images (templates, Blender's Symmetrize); it corrects rigs whose .R frames are turned
// another way (an arm's axes flipped by 180°), so paste flipped mirrors whatever the rest frames are.
import { mat4, quat, vec3 } from 'gl-matrix';
import { rotationOfMatrix } from '../math/transform';
import { mirrorBoneName } from '../paint/mirror';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import type { Quat, Transform, Vec3 } from '../rig/transform';

/** S·R(q)·S for S = diag(−1, 1, 1): the rotation seen in the mirror. */
export const mirrorQuat = ([x, y, z, w]: Quat): Quat => [x, -y, -z, w];

const IDENTITY: Quat = [0, 0, 0, 1];
/** A quaternion in doubles (gl-matrix's create() is float32). */
const q64 = () => new Float64Array([0, 0, 0, 1]);

/**
 * E, the turn from the mirror image of one bone's world rest frame to its twin's: rotation of (S·Wₐ·S)⁻¹·W_b
 * (rotations only: where the mirror plane lies does not matter to a local pose). Identity when `a` is `b`'s
 * exact mirror image.
 */
export function mirrorFrameOffset(worldA: ArrayLike<number>, worldB: ArrayLike<number>): Quat {
  const qa = new Float64Array(4);
  const qb = new Float64Array(4);
  rotationOfMatrix(qa, worldA);
  rotationOfMatrix(qb, worldB);
  const seen = mirrorQuat([qa[0], qa[1], qa[2], qa[3]]);
  const e = quat.multiply(q64(), quat.conjugate(q64(), seen), qb);
  quat.normalize(e, e);
  return [e[0], e[1], e[2], e[3]];
}

/**
 * The pose relative to rest that makes a bone the mirror image of its twin posed by `relative`; `offset` is
 * mirrorFrameOffset(twin's world rest, this bone's world rest). Scale is carried to the axes E sends it to
 * (exact when E swaps or flips axes, as rigs' frames do).
 */
export function mirrorRelativePose(relative: Transform, offset: Quat = IDENTITY): Transform {
  const [tx, ty, tz] = relative.translation;
  const inverse = quat.conjugate(q64(), offset);
  const t = vec3.transformQuat(new Float64Array(3), [-tx, ty, tz], inverse);
  const q = quat.multiply(q64(), quat.multiply(q64(), inverse, mirrorQuat(relative.rotation)), offset);
  quat.normalize(q, q);
  if (q[3] < 0) quat.scale(q, q, -1);
  // The scale's diagonal under E⁻¹·diag(s)·E: entry i is Σⱼ E[j][i]² sⱼ.
  const e = mat4.fromQuat(new Float64Array(16), offset);
  const scale = [0, 1, 2].map((i) =>
    [0, 1, 2].reduce((sum, j) => sum + e[4 * i + j] * e[4 * i + j] * relative.scale[j], 0),
  ) as Vec3;
  return { translation: [t[0], t[1], t[2]], rotation: [q[0], q[1], q[2], q[3]], scale };
}

/** The bone a flipped paste of `bone` goes to: its .L/.R twin, itself when unsided, null when the twin is missing. */
export function mirrorTarget(skeleton: Skeleton, bone: string): string | null {
  const twin = mirrorBoneName(bone) ?? bone;
  return boneIndex(skeleton, twin) >= 0 ? twin : null;
}

/**
 * Poses (relative to rest, by bone name) mirrored onto the twins: each entry goes to `mirrorTarget`, with the
 * frame offset between the two bones' rest frames. Entries whose twin is missing are left out.
 */
export function mirrorRelativePoses(skeleton: Skeleton, poses: ReadonlyMap<string, Transform>): Map<string, Transform> {
  const world = restWorldMatrices(skeleton);
  const frame = (i: number) => world.subarray(16 * i, 16 * i + 16);
  const out = new Map<string, Transform>();
  for (const [bone, relative] of poses) {
    const target = mirrorTarget(skeleton, bone);
    if (target === null) continue;
    const from = boneIndex(skeleton, bone);
    const offset = from >= 0 ? mirrorFrameOffset(frame(from), frame(boneIndex(skeleton, target))) : IDENTITY;
    out.set(target, mirrorRelativePose(relative, offset));
  }
  return out;
}
