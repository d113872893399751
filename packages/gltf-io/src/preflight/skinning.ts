// Skinned primitives: every joint index names a joint of the skin, every weight is a usable number, and every
// vertex is bound to something. Weights that merely do not sum to 1 are left to the importer to normalize.
import { readAccessor, type AccessorLayout } from './accessors';
import type { BufferData } from './buffers';
import { fail, list, type Json } from './json';

export function checkSkinnedPrimitives(root: Json, accessors: readonly AccessorLayout[], buffers: BufferData): void {
  const meshes = list(root, 'meshes');
  const skins = list(root, 'skins');
  const checked = new Set<string>();
  for (const node of list(root, 'nodes')) {
    if (node.mesh === undefined || node.skin === undefined) continue;
    const key = `${node.mesh}/${node.skin}`;
    if (checked.has(key)) continue;
    checked.add(key);
    const jointCount = (skins[node.skin as number].joints as unknown[]).length;
    const primitives = meshes[node.mesh as number].primitives as Json[];
    primitives.forEach((primitive, p) => {
      checkPrimitive(primitive.attributes as Record<string, number>, jointCount, node.skin as number, accessors, buffers, `meshes[${node.mesh}].primitives[${p}].attributes`);
    });
  }
}

function checkPrimitive(attributes: Record<string, number>, jointCount: number, skin: number, accessors: readonly AccessorLayout[], buffers: BufferData, path: string): void {
  let weightSums: Float64Array | null = null;
  let firstWeights = '';
  for (let set = 0; attributes[`JOINTS_${set}`] !== undefined || attributes[`WEIGHTS_${set}`] !== undefined; set++) {
    const jointsName = `JOINTS_${set}`;
    const weightsName = `WEIGHTS_${set}`;
    if (attributes[jointsName] === undefined) fail('invalid', `${path}.${weightsName}`, `has no matching ${jointsName}`);
    if (attributes[weightsName] === undefined) fail('invalid', `${path}.${jointsName}`, `has no matching ${weightsName}`);

    const jointsLayout = accessors[attributes[jointsName]];
    if (jointsLayout.type !== 'VEC4' || (jointsLayout.componentType !== 5121 && jointsLayout.componentType !== 5123) || jointsLayout.normalized) {
      fail('invalid', `${path}.${jointsName}`, `must be VEC4 of unsigned bytes or shorts, is ${jointsLayout.type} of componentType ${jointsLayout.componentType}`);
    }
    const weightsLayout = accessors[attributes[weightsName]];
    if (weightsLayout.type !== 'VEC4') fail('invalid', `${path}.${weightsName}`, `must be VEC4, is ${weightsLayout.type}`);

    const joints = readAccessor(jointsLayout, buffers);
    if (joints) {
      for (let i = 0; i < joints.length; i++) {
        if (joints[i] >= jointCount) {
          fail('joint-out-of-range', `${path}.${jointsName}`, `vertex ${i >> 2} names joint ${joints[i]} but skins[${skin}] has ${jointCount} joints`);
        }
      }
    }
    const weights = readAccessor(weightsLayout, buffers);
    if (!weights) continue;
    weightSums ??= new Float64Array(weightsLayout.count);
    if (!firstWeights) firstWeights = weightsName;
    for (let i = 0; i < weights.length; i++) {
      const w = weights[i];
      if (Number.isNaN(w)) fail('bad-weights', `${path}.${weightsName}`, `vertex ${i >> 2} has a NaN weight`);
      if (w < 0) fail('bad-weights', `${path}.${weightsName}`, `vertex ${i >> 2} has a negative weight (${w})`);
      if (w === Infinity) fail('bad-weights', `${path}.${weightsName}`, `vertex ${i >> 2} has an infinite weight`);
      weightSums[i >> 2] += w;
    }
  }
  if (!weightSums) return;
  const unbound = weightSums.indexOf(0);
  if (unbound >= 0) fail('bad-weights', `${path}.${firstWeights}`, `vertex ${unbound} has all-zero weights`);
}
