// "Empty weights": a bind that gives no bone any part of the mesh yet, ready for painting.
import type { SkinWeights } from '../mesh/mesh.types';

/**
 * Weights for a bind with empty groups. Blender's "Empty weights" makes vertex groups with no vertices;
 * an all-zero vertex would break the skin invariant (each vertex sums to 1) and glTF's rule that a
 * vertex's weights are not all zero. So every vertex gets weight 1 on `rootJoint` (default 0, the first
 * joint, normally the skeleton's root): the mesh follows the root rigidly until weights are painted,
 * and every other bone's group is empty.
 */
export function emptyWeights(vertexCount: number, rootJoint = 0): SkinWeights {
  const joints = new Uint16Array(4 * vertexCount);
  const weights = new Float32Array(4 * vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    joints[4 * v] = rootJoint;
    weights[4 * v] = 1;
  }
  return { influences: 4, joints, weights };
}
