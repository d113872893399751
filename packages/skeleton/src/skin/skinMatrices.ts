// Skin matrices: T_j = N⁻¹ · B_j · IBM_j, where B_j is joint j's world matrix and N the world matrix
// of the node the skinned mesh hangs under. Drawing with T and then N gives glTF's world-space
// result (glTF ignores the skinned mesh node's own transform; it is cancelled here).
import { mat4 } from 'gl-matrix';
import { SkinBindError } from '../errors';
import type { Pose } from '../pose/pose';
import type { SkeletonLayout } from '../rig/layout';
import type { Skin } from './skin.types';

/** A skin resolved against one skeleton layout. */
export interface SkinBinding {
  readonly name: string;
  /** Bone index per joint. */
  readonly joints: Int32Array;
  /** 16 floats per joint (identity where the skin has none). */
  readonly inverseBindMatrices: Float32Array;
}

export function bindSkin(skin: Skin, layout: SkeletonLayout): SkinBinding {
  const joints = Int32Array.from(skin.joints, (name) => {
    const bone = layout.indexOf(name);
    if (bone < 0) throw new SkinBindError(skin.name, name);
    return bone;
  });
  const inverseBindMatrices = new Float32Array(16 * joints.length);
  for (let j = 0; j < joints.length; j++) mat4.identity(inverseBindMatrices.subarray(16 * j, 16 * j + 16));
  inverseBindMatrices.set(skin.inverseBindMatrices.subarray(0, inverseBindMatrices.length));
  return { name: skin.name, joints, inverseBindMatrices };
}

const inverseN = new Float64Array(16);
const ibm = new Float64Array(16);
const product = new Float64Array(16);

/**
 * Writes T_j for every joint of `binding` into `out` (16 floats each). `meshNode` is the bone index
 * of the node the mesh hangs under, or -1 for world-space matrices (N = identity). No allocation.
 */
export function computeSkinMatrices(
  pose: Pose,
  binding: SkinBinding,
  meshNode: number,
  out: Float32Array = new Float32Array(16 * binding.joints.length),
): Float32Array {
  if (meshNode < 0 || !mat4.invert(inverseN, pose.worldViews[meshNode])) mat4.identity(inverseN);
  const { joints, inverseBindMatrices } = binding;
  for (let j = 0; j < joints.length; j++) {
    for (let k = 0; k < 16; k++) ibm[k] = inverseBindMatrices[16 * j + k];
    mat4.multiply(product, pose.worldViews[joints[j]], ibm);
    mat4.multiply(product, inverseN, product);
    out.set(product, 16 * j);
  }
  return out;
}
