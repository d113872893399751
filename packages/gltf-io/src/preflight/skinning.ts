// Skinned primitives: every joint index names a joint of the skin, every weight is a usable number, and every
// vertex is bound to something. Weights that merely do not sum to 1 are left to the importer to normalize.
import { readAccessor, type AccessorLayout } from './accessors';
import type { BufferData } from './buffers';
import { fail, list, type Json } from './json';

/** The largest joint index a primitive uses, and where, so each (mesh, skin) pair costs one comparison. */
interface JointUse {
  readonly max: number;
  readonly vertex: number;
  readonly attribute: string;
}

export function checkSkinnedPrimitives(root: Json, accessors: readonly AccessorLayout[], buffers: BufferData): void {
  const meshes = list(root, 'meshes');
  const skins = list(root, 'skins');
  // Per mesh, per primitive: read once, however many nodes and skins use the mesh.
  const jointUse = new Map<number, (JointUse | null)[]>();
  for (const node of list(root, 'nodes')) {
    if (node.mesh === undefined || node.skin === undefined) continue;
    const m = node.mesh as number;
    let uses = jointUse.get(m);
    if (!uses) {
      uses = (meshes[m].primitives as Json[]).map((primitive, p) =>
        checkPrimitive(
          primitive.attributes as Record<string, number>,
          accessors,
          buffers,
          `meshes[${m}].primitives[${p}].attributes`,
        ),
      );
      jointUse.set(m, uses);
    }
    const jointCount = (skins[node.skin as number].joints as unknown[]).length;
    for (const use of uses) {
      if (use && use.max >= jointCount) {
        fail(
          'joint-out-of-range',
          use.attribute,
          `vertex ${use.vertex} names joint ${use.max} but skins[${node.skin as number}] has ${jointCount} joints`,
        );
      }
    }
  }
}

/** Checks the weights of one primitive and returns its largest joint index (null without JOINTS_n data). */
function checkPrimitive(
  attributes: Record<string, number>,
  accessors: readonly AccessorLayout[],
  buffers: BufferData,
  path: string,
): JointUse | null {
  let use: JointUse | null = null;
  let sets = 0;
  while (attributes[`JOINTS_${sets}`] !== undefined || attributes[`WEIGHTS_${sets}`] !== undefined) sets++;
  // One set (the usual case) sums each vertex in its own loop; only several sets need a sum per vertex.
  let weightSums: Float64Array | null = null;
  let unbound = -1;
  let firstWeights = '';
  for (let set = 0; set < sets; set++) {
    const jointsName = `JOINTS_${set}`;
    const weightsName = `WEIGHTS_${set}`;
    if (attributes[jointsName] === undefined)
      fail('invalid', `${path}.${weightsName}`, `has no matching ${jointsName}`);
    if (attributes[weightsName] === undefined)
      fail('invalid', `${path}.${jointsName}`, `has no matching ${weightsName}`);

    const jointsLayout = accessors[attributes[jointsName]];
    if ((jointsLayout.componentType !== 5121 && jointsLayout.componentType !== 5123) || jointsLayout.normalized) {
      fail(
        'invalid',
        `${path}.${jointsName}`,
        `must be unsigned bytes or shorts, is componentType ${jointsLayout.componentType}${jointsLayout.normalized ? ' normalized' : ''}`,
      );
    }
    const joints = readAccessor(jointsLayout, buffers);
    if (joints) {
      let max: number = use?.max ?? -1;
      let at = -1;
      for (let i = 0; i < joints.length; i++) {
        if (joints[i] > max) {
          max = joints[i];
          at = i;
        }
      }
      if (at >= 0) use = { max, vertex: at >> 2, attribute: `${path}.${jointsName}` };
    }

    const weights = readAccessor(accessors[attributes[weightsName]], buffers);
    if (!weights) continue;
    const vertices = weights.length >> 2; // VEC4, checked with the attribute types
    if (sets > 1) weightSums ??= new Float64Array(vertices);
    if (!firstWeights) firstWeights = weightsName;
    for (let v = 0, i = 0; v < vertices; v++) {
      let sum = 0;
      for (let k = 0; k < 4; k++, i++) {
        const w = weights[i];
        // One comparison for the usual finite, non-negative weight; NaN fails it too.
        if (!(w >= 0 && w !== Infinity)) {
          if (Number.isNaN(w)) fail('bad-weights', `${path}.${weightsName}`, `vertex ${v} has a NaN weight`);
          if (w < 0) fail('bad-weights', `${path}.${weightsName}`, `vertex ${v} has a negative weight (${w})`);
          fail('bad-weights', `${path}.${weightsName}`, `vertex ${v} has an infinite weight`);
        }
        sum += w;
      }
      if (weightSums) weightSums[v] += sum;
      else if (sum === 0 && unbound < 0) unbound = v;
    }
  }
  if (weightSums) unbound = weightSums.indexOf(0);
  if (unbound >= 0) fail('bad-weights', `${path}.${firstWeights}`, `vertex ${unbound} has all-zero weights`);
  return use;
}
