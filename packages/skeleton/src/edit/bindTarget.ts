// What one bind works on: a mesh instance's primitives merged into one bind input, the joints it binds to,
// and how to put the weights back. Shared by the editor (its worker) and `rig autoweights`.
import type { RigDocument } from '../document';
import type { Primitive } from '../mesh/mesh.types';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import { unboundBones } from '../skin/unboundBones';
import { limbsOfJoints, type Limb } from '../weights/bleed';
import { boneSegmentsFromSkeleton } from '../weights/segments';
import type { BindInput } from '../weights/weights.types';
import { deformingJoints } from './deformingJoints';
import { EditError } from './editError';
import { influenceLimitOf } from './influenceLimit';

/**
 * - `bind` (the editor's Bind): a new skin bound at the current rest pose, over the instance's skin joints
 *   (when it has a skin) and then the bones no skin lists yet; the input is in world space.
 * - `reweight` (`rig autoweights`): the instance's skin is kept as it is (joints, order, inverse binds); the
 *   joints are placed by their inverse bind matrices, in the mesh's space, and helper joints that only place
 *   the rig get no weight (see deformingJoints).
 */
export type BindMode = 'bind' | 'reweight';

/** Plain data and typed arrays only, so that it goes to a Web Worker as it is. */
export interface BindTarget {
  readonly mode: BindMode;
  readonly instance: number;
  /** Bone names in joint order: joint j of the result is `joints[j]`. */
  readonly joints: readonly string[];
  /** The merged primitives and one bone segment per deforming joint. */
  readonly input: BindInput;
  /** The joint of each segment of `input.bones` (weights from the solvers index segments). */
  readonly segmentJoint: readonly number[];
  /** Where each primitive's vertices start in the merged input. */
  readonly firstVertex: readonly number[];
  /** The first joint with no joint above it: where an empty bind puts every vertex. */
  readonly rootJoint: number;
  /** Influences per vertex the automatic bind keeps: the document's limit (absent: 4). */
  readonly influences?: 4 | 8;
  /** The limb of each joint (see limbsOfBones), for the bleed check of the automatic bind; absent: none known. */
  readonly jointLimbs?: readonly (Limb | null)[];
}

/** `given`: in `bind` mode, the joints to bind to instead of bindJoints' (a bind group's, see bindGroup). */
export function bindTarget(
  doc: RigDocument,
  instance: number,
  mode: BindMode = 'bind',
  given?: readonly string[],
): BindTarget {
  const inst = doc.instances[instance];
  const mesh = inst && doc.meshes[inst.mesh];
  if (!mesh || mesh.primitives.length === 0) throw new EditError('no-mesh', 'There is no mesh to bind');
  if (mode === 'reweight' && inst.skin < 0)
    throw new EditError('no-bones', `mesh "${mesh.name}" has no skin to reweight`);
  const joints = mode === 'reweight' ? [...doc.skins[inst.skin].joints] : [...(given ?? bindJoints(doc, instance))];
  if (joints.length === 0)
    throw new EditError('no-bones', 'Add bones first: click on the mesh in Edit mode, or add a template');

  const { positions, indices, firstVertex } = mergePrimitives(mesh.primitives);
  const parents = jointParents(doc, joints);
  let jointWorld: Float32Array;
  if (mode === 'reweight') {
    jointWorld = bindMatrices(doc.skins[inst.skin].inverseBindMatrices, joints.length);
  } else {
    const world = restWorldMatrices(doc.skeleton);
    placeByNode(positions, doc, inst.node, world);
    jointWorld = restJointWorld(doc, joints, world);
  }
  const deforming = mode === 'reweight' ? deformingJoints(jointWorld, parents, { positions, indices }) : undefined;
  const bones = boneSegmentsFromSkeleton(jointWorld, parents, joints, { deforming, fitLeavesTo: positions });
  const segmentJoint = joints.flatMap((_, j) => (deforming && !deforming[j] ? [] : [j]));
  return {
    mode,
    instance,
    joints,
    input: { positions, indices, bones },
    segmentJoint,
    firstVertex,
    rootJoint: Math.max(0, parents.indexOf(-1)),
    influences: influenceLimitOf(doc),
    jointLimbs: limbsOfJoints(doc.skeleton, joints),
  };
}

/** The bones a mesh binds to: its skin's joints when it has one, then the bones no skin lists yet. */
export function bindJoints(doc: RigDocument, instance: number): string[] {
  const inst = doc.instances[instance];
  const existing = inst.skin >= 0 ? [...doc.skins[inst.skin].joints] : [];
  return [...existing, ...unboundBones(doc).map((i) => doc.skeleton.bones[i].name)];
}

/** All primitives as one surface (the triangles of each shifted by its first vertex), so weld and heat cross borders. */
export function mergePrimitives(primitives: readonly Primitive[]): {
  positions: Float32Array;
  indices: Uint32Array;
  firstVertex: number[];
} {
  const firstVertex: number[] = [];
  let vertices = 0,
    indexCount = 0;
  for (const p of primitives) {
    firstVertex.push(vertices);
    vertices += p.vertexCount;
    indexCount += p.indices ? p.indices.length : p.vertexCount;
  }
  const positions = new Float32Array(3 * vertices);
  const indices = new Uint32Array(indexCount);
  let at = 0;
  primitives.forEach((p, k) => {
    const base = firstVertex[k];
    positions.set(p.positions.subarray(0, 3 * p.vertexCount), 3 * base);
    if (p.indices) for (let i = 0; i < p.indices.length; i++) indices[at++] = base + p.indices[i];
    else for (let i = 0; i < p.vertexCount; i++) indices[at++] = base + i;
  });
  return { positions, indices, firstVertex };
}

/** Places mesh-space positions in the world by the rest matrix N of the node the mesh hangs under. */
export function placeByNode(positions: Float32Array, doc: RigDocument, node: string, world: Float32Array): void {
  const b = boneIndex(doc.skeleton, node);
  if (b < 0) return;
  const n = world.subarray(16 * b, 16 * b + 16);
  for (let v = 0; v < positions.length; v += 3) {
    const x = positions[v],
      y = positions[v + 1],
      z = positions[v + 2];
    for (let c = 0; c < 3; c++) positions[v + c] = n[c] * x + n[4 + c] * y + n[8 + c] * z + n[12 + c];
  }
}

/** Each joint's world matrix at rest (`world`: restWorldMatrices of the skeleton). */
export function restJointWorld(doc: RigDocument, joints: readonly string[], world: Float32Array): Float32Array {
  const jointWorld = new Float32Array(16 * joints.length);
  joints.forEach((name, j) => {
    const b = boneIndex(doc.skeleton, name);
    jointWorld.set(world.subarray(16 * b, 16 * b + 16), 16 * j);
  });
  return jointWorld;
}

/** Per joint, the index of its nearest ancestor bone that is also one of `joints`, or -1. */
export function jointParents(doc: RigDocument, joints: readonly string[]): number[] {
  const bones = doc.skeleton.bones;
  const jointOfBone = new Map(joints.map((name, j) => [boneIndex(doc.skeleton, name), j]));
  return joints.map((name) => {
    for (let b = bones[boneIndex(doc.skeleton, name)]?.parent ?? -1; b >= 0; b = bones[b].parent) {
      const joint = jointOfBone.get(b);
      if (joint !== undefined) return joint;
    }
    return -1;
  });
}

/** Each joint's world matrix at bind time, in the mesh's space: the inverse of its inverse bind matrix. */
function bindMatrices(inverseBindMatrices: Float32Array, count: number): Float32Array {
  const bind = new Float32Array(16 * count);
  for (let j = 0; j < count; j++) invertAffine(inverseBindMatrices, 16 * j, bind);
  return bind;
}

/**
 * Inverse of the affine column-major matrix at `m[o..o+16]` into `out[o..o+16]` (glTF requires inverse bind
 * matrices to be affine). A singular one (zero scale) gives identity: the joint sits at the origin.
 */
function invertAffine(m: ArrayLike<number>, o: number, out: Float32Array): void {
  const a = m[o],
    b = m[o + 4],
    c = m[o + 8];
  const d = m[o + 1],
    e = m[o + 5],
    f = m[o + 9];
  const g = m[o + 2],
    h = m[o + 6],
    i = m[o + 10];
  const A = e * i - f * h,
    B = f * g - d * i,
    C = d * h - e * g;
  const det = a * A + b * B + c * C;
  out.fill(0, o, o + 16);
  out[o + 15] = 1;
  if (!(Math.abs(det) > 0) || !Number.isFinite(det)) {
    out[o] = out[o + 5] = out[o + 10] = 1;
    return;
  }
  const r = [A, c * h - b * i, b * f - c * e, B, a * i - c * g, c * d - a * f, C, b * g - a * h, a * e - b * d].map(
    (x) => x / det,
  );
  // r is the inverse 3×3, row-major: out column k row l = r[3l + k].
  for (let row = 0; row < 3; row++) for (let col = 0; col < 3; col++) out[o + 4 * col + row] = r[3 * row + col];
  const tx = m[o + 12],
    ty = m[o + 13],
    tz = m[o + 14];
  for (let row = 0; row < 3; row++) out[o + 12 + row] = -(r[3 * row] * tx + r[3 * row + 1] * ty + r[3 * row + 2] * tz);
}
