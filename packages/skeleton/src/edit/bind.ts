// The bind pipeline, one for the editor and `rig autoweights`: bindTarget (what to bind) → bindWeights (the
// solve; the editor runs the automatic one in a worker) → applyBind (the document with the weights in place).
import { mat4 } from 'gl-matrix';
import type { RigDocument } from '../document';
import type { Primitive, SkinWeights } from '../mesh/mesh.types';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import { skinFromRest } from '../skin/skin';
import { computeAutomaticWeights } from '../weights/automatic';
import { computeChosenWeights, type AutomaticChoiceOptions } from '../weights/automaticChoice';
import { emptyWeights } from '../weights/empty';
import { keepToOwnLimb } from '../weights/limbConstraint';
import { computeNearestBoneWeights } from '../weights/nearest';
import { computeVoxelWeights } from '../weights/voxel';
import { applyBindGroup, bindGroup } from './bindGroup';
import { bindTarget, type BindMode, type BindTarget } from './bindTarget';

/**
 * `automatic`: bone heat, with geodesic voxel weights on the parts where heat bleeds across limbs (see
 * computeChosenWeights); `heat`: bone heat alone (Blender's automatic weights); `voxel`: geodesic voxel binding
 * alone, each vertex kept to its own limb and the limbs meeting it where the joints' limbs are known
 * (keepToOwnLimb); `nearest`: every vertex to its nearest bone; `empty`: all on the root joint.
 */
export type BindMethod = 'automatic' | 'heat' | 'voxel' | 'nearest' | 'empty';

/** Weights for the merged input of `target`, indexed by its joints (not by its segments). */
export function bindWeights(target: BindTarget, method: BindMethod, options: AutomaticChoiceOptions = {}): SkinWeights {
  if (method === 'empty') return emptyWeights(target.input.positions.length / 3, target.rootJoint);
  const map = target.segmentJoint;
  // The document's influence limit (4 or 8) holds for every method that blends.
  const given = { ...options, influences: target.influences ?? options.influences };
  const weights =
    method === 'automatic'
      ? computeChosenWeights(
          target.input,
          map.map((j) => target.jointLimbs?.[j] ?? null),
          given,
        )
      : method === 'heat'
        ? computeAutomaticWeights(target.input, given)
        : method === 'voxel'
          ? keepToOwnLimb(
              computeVoxelWeights(target.input, { ...given, ...given.voxel, influences: given.influences }),
              map.map((j) => target.jointLimbs?.[j] ?? null),
            )
          : computeNearestBoneWeights(target.input);
  if (map.every((j, k) => j === k)) return weights;
  const joints = new Uint16Array(weights.joints.length);
  for (let k = 0; k < joints.length; k++) joints[k] = map[weights.joints[k]];
  return { influences: weights.influences, joints, weights: weights.weights };
}

/**
 * The document with `weights` (joint-indexed, for the merged input) scattered back to the instance's
 * primitives. `bind`: the instance gets a skin over `target.joints` bound at rest (IBM_j = B_j⁻¹·N, so at
 * rest B_j·IBM_j·p = N·p and binding moves nothing), new or replacing its own when no other instance uses
 * it. `reweight`: only the weights change; the skin is kept.
 */
export function applyBind(doc: RigDocument, target: BindTarget, weights: SkinWeights): RigDocument {
  const inst = doc.instances[target.instance];
  const mesh = doc.meshes[inst.mesh];
  const k = weights.influences;
  const primitives = mesh.primitives.map((p: Primitive, i): Primitive => {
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
  const meshes = doc.meshes.slice();
  meshes[inst.mesh] = { ...mesh, primitives };
  if (target.mode === 'reweight') return { ...doc, meshes };

  const shared = inst.skin >= 0 && doc.instances.some((other, i) => i !== target.instance && other.skin === inst.skin);
  const skinIndex = inst.skin >= 0 && !shared ? inst.skin : doc.skins.length;
  const skin = skinFromRest(doc.skeleton, `${mesh.name || 'Mesh'} skin`, target.joints);
  const node = boneIndex(doc.skeleton, inst.node);
  if (node >= 0) {
    const n = restWorldMatrices(doc.skeleton).subarray(16 * node, 16 * node + 16);
    for (let j = 0; j < target.joints.length; j++) {
      const ibm = skin.inverseBindMatrices.subarray(16 * j, 16 * j + 16);
      mat4.multiply(ibm, ibm, n);
    }
  }
  const skins = doc.skins.slice();
  skins[skinIndex] = { ...skin, skeletonRoot: target.joints[target.rootJoint] };
  const instances = doc.instances.map((other, i) => (i === target.instance ? { ...other, skin: skinIndex } : other));
  return { ...doc, skins, meshes, instances };
}

export interface BindOptions {
  readonly method: BindMethod;
  /** Default `bind`: see BindMode. */
  readonly mode?: BindMode;
  /** Instances to bind; default: every instance with a mesh (`bind`) or with a skin (`reweight`). */
  readonly instances?: readonly number[];
  /** For the automatic, heat and voxel methods. */
  readonly heat?: AutomaticChoiceOptions;
}

/**
 * The whole pipeline in one call, synchronously (the CLI, tests). Targets are planned on the given document. A
 * `bind` binds the instances together (bindGroup: one solid, one set of distances); `reweight` each in its own
 * skin's space.
 */
export function bind(doc: RigDocument, options: BindOptions): RigDocument {
  const mode = options.mode ?? 'bind';
  const instances = options.instances ?? bindableInstances(doc, mode);
  if (mode === 'bind') {
    const group = bindGroup(doc, instances);
    return applyBindGroup(doc, group, bindWeights(group.target, options.method, options.heat), applyBind);
  }
  const targets = instances.map((i) => bindTarget(doc, i, mode));
  return targets.reduce((d, t) => applyBind(d, t, bindWeights(t, options.method, options.heat)), doc);
}

/** The instances a bind of `mode` can work on: with a mesh that has primitives (and a skin, to reweight). */
export function bindableInstances(doc: RigDocument, mode: BindMode = 'bind'): number[] {
  return doc.instances.flatMap((inst, i) =>
    (doc.meshes[inst.mesh]?.primitives.length ?? 0) > 0 && (mode === 'bind' || inst.skin >= 0) ? [i] : [],
  );
}
