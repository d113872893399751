// Bind commands: give a mesh a skin over the document's bones, with weights from a bind (automatic,
// nearest bone or empty). A mesh with no skin gets a new one; the bind pose is the current rest pose.
//
// The mesh's primitives are merged into one bind input (in world space: each vertex placed by the
// mesh node's rest N) so that welding and heat cross primitive borders, and the weights are scattered
// back. Inverse bind matrices are IBM_j = B_j⁻¹·N, so at rest B_j·IBM_j·p = N·p: binding moves nothing.
import { mat4 } from 'gl-matrix';
import {
  boneIndex,
  boneSegmentsFromSkeleton,
  computeNearestBoneWeights,
  emptyWeights,
  restWorldMatrices,
  skinFromRest,
  unboundBones,
  type BindInput,
  type RigDocument,
  type SkinWeights,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';

export type BindKind = 'automatic' | 'nearest' | 'empty';

export const BIND_LABELS: Readonly<Record<BindKind, string>> = {
  automatic: 'Bind: automatic weights',
  nearest: 'Bind: nearest bone',
  empty: 'Bind: empty weights',
};

export type BindErrorCode = 'no-mesh' | 'no-bones';

/** A bind the document cannot do; the message is shown as is. */
export class BindError extends Error {
  override readonly name = 'BindError';
  constructor(
    readonly code: BindErrorCode,
    message: string,
  ) {
    super(message);
  }
}

/** What one bind works on: the input for packages/skeleton and how to put its result back. */
export interface BindTarget {
  readonly instance: number;
  /** Bone names in joint order: joint j of the result is `joints[j]`. */
  readonly joints: readonly string[];
  readonly input: BindInput;
  /** Where each primitive's vertices start in the merged input. */
  readonly firstVertex: readonly number[];
  /** The first joint with no joint above it: where an empty bind puts every vertex. */
  readonly rootJoint: number;
}

/** The bones a mesh binds to: its skin's joints when it has one, then the bones no skin lists yet. */
export function bindJoints(rig: RigDocument, instance: number): string[] {
  const inst = rig.instances[instance];
  const existing = inst.skin >= 0 ? [...rig.skins[inst.skin].joints] : [];
  return [...existing, ...unboundBones(rig).map((i) => rig.skeleton.bones[i].name)];
}

/** The merged bind input of one mesh instance (world space), with segments whose leaves fit the mesh. */
export function bindTargetOf(rig: RigDocument, instance: number): BindTarget {
  const inst = rig.instances[instance];
  const mesh = inst && rig.meshes[inst.mesh];
  if (!mesh || mesh.primitives.length === 0) throw new BindError('no-mesh', 'There is no mesh to bind');
  const joints = bindJoints(rig, instance);
  if (joints.length === 0)
    throw new BindError('no-bones', 'Add bones first: click on the mesh in Edit mode, or add a template');

  const world = restWorldMatrices(rig.skeleton);
  const node = boneIndex(rig.skeleton, inst.node);
  const n = node >= 0 ? world.subarray(16 * node, 16 * node + 16) : mat4.create();
  const firstVertex: number[] = [];
  let vertices = 0,
    indexCount = 0;
  for (const p of mesh.primitives) {
    firstVertex.push(vertices);
    vertices += p.vertexCount;
    indexCount += p.indices ? p.indices.length : p.vertexCount;
  }
  const positions = new Float32Array(3 * vertices);
  const indices = new Uint32Array(indexCount);
  let at = 0;
  mesh.primitives.forEach((p, k) => {
    const base = firstVertex[k];
    for (let v = 0; v < p.vertexCount; v++) {
      const x = p.positions[3 * v],
        y = p.positions[3 * v + 1],
        z = p.positions[3 * v + 2];
      for (let c = 0; c < 3; c++) positions[3 * (base + v) + c] = n[c] * x + n[4 + c] * y + n[8 + c] * z + n[12 + c];
    }
    if (p.indices) for (let i = 0; i < p.indices.length; i++) indices[at++] = base + p.indices[i];
    else for (let i = 0; i < p.vertexCount; i++) indices[at++] = base + i;
  });

  const jointWorld = new Float32Array(16 * joints.length);
  const parents = joints.map((name, j) => {
    const b = boneIndex(rig.skeleton, name);
    jointWorld.set(world.subarray(16 * b, 16 * b + 16), 16 * j);
    for (let p = rig.skeleton.bones[b].parent; p >= 0; p = rig.skeleton.bones[p].parent) {
      const k = joints.indexOf(rig.skeleton.bones[p].name);
      if (k >= 0) return k;
    }
    return -1;
  });
  const bones = boneSegmentsFromSkeleton(jointWorld, parents, joints, { fitLeavesTo: positions });
  return {
    instance,
    joints,
    input: { positions, indices, bones },
    firstVertex,
    rootJoint: Math.max(0, parents.indexOf(-1)),
  };
}

/** Weights for the merged input by a fast bind (the automatic one runs in a worker: see bind/). */
export function quickWeights(target: BindTarget, kind: 'nearest' | 'empty'): SkinWeights {
  if (kind === 'nearest') return computeNearestBoneWeights(target.input);
  return emptyWeights(target.input.positions.length / 3, target.rootJoint);
}

/**
 * The document with the instance skinned over `target.joints` with `weights` (for the merged input).
 * The skin is new, or replaces the instance's own when no other instance uses it.
 */
export function applyBindIn(state: EditState, target: BindTarget, weights: SkinWeights): EditState {
  const { rig } = state;
  const inst = rig.instances[target.instance];
  const shared = inst.skin >= 0 && rig.instances.some((other, i) => i !== target.instance && other.skin === inst.skin);
  const skinIndex = inst.skin >= 0 && !shared ? inst.skin : rig.skins.length;
  const mesh = rig.meshes[inst.mesh];
  const skin = skinFromRest(rig.skeleton, `${mesh.name || 'Mesh'} skin`, target.joints);
  const node = boneIndex(rig.skeleton, inst.node);
  if (node >= 0) {
    const n = restWorldMatrices(rig.skeleton).subarray(16 * node, 16 * node + 16);
    for (let j = 0; j < target.joints.length; j++) {
      const ibm = skin.inverseBindMatrices.subarray(16 * j, 16 * j + 16);
      mat4.multiply(ibm, ibm, n);
    }
  }
  const k = weights.influences;
  const primitives = mesh.primitives.map((p, i) => {
    const first = target.firstVertex[i];
    return {
      ...p,
      skin: {
        influences: weights.influences,
        joints: weights.joints.slice(k * first, k * (first + p.vertexCount)),
        weights: weights.weights.slice(k * first, k * (first + p.vertexCount)),
      },
    };
  });
  const skins = rig.skins.slice();
  skins[skinIndex] = { ...skin, skeletonRoot: target.joints[target.rootJoint] };
  const meshes = rig.meshes.slice();
  meshes[inst.mesh] = { ...mesh, primitives };
  const instances = rig.instances.map((other, i) => (i === target.instance ? { ...other, skin: skinIndex } : other));
  return { ...state, rig: { ...rig, skins, meshes, instances } };
}

/** One undo step that applies weights computed for `target`. */
export const bindCommand = (target: BindTarget, weights: SkinWeights, kind: BindKind): Command => ({
  label: BIND_LABELS[kind],
  apply: (s) => applyBindIn(s, target, weights),
});

/** The instances that can be bound: every one with a mesh. */
export function bindableInstances(rig: RigDocument): number[] {
  return rig.instances.flatMap((inst, i) => ((rig.meshes[inst.mesh]?.primitives.length ?? 0) > 0 ? [i] : []));
}
