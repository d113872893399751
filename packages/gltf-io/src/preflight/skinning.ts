// Skins and skinned primitives: every joint index names a joint of the skin, every weight is a usable number,
// every vertex is bound to something, every inverse bind matrix is affine. Weights that merely do not sum to 1
// are left to the importer to normalize; findSkinErrors lists them, and the other skin errors import tolerates.
import { GltfError } from '../errors';
import { commonRoot, isAncestorOrSelf } from '../skinRoot';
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

/**
 * Every inverse bind matrix is affine, its bottom row (0, 0, 0, 1) exactly as the Khronos validator requires
 * (ACCESSOR_INVALID_IBM). An all-zero matrix (an exporter that had no bind pose) collapses every vertex it
 * weighs onto one point, and no repair can know the pose it stood for.
 */
export function checkInverseBindMatrices(root: Json, accessors: readonly AccessorLayout[], buffers: BufferData): void {
  list(root, 'skins').forEach((skin, s) => {
    if (skin.inverseBindMatrices === undefined) return;
    const matrices = readAccessor(accessors[skin.inverseBindMatrices as number], buffers);
    if (!matrices) return;
    for (let m = 0, o = 0; o < matrices.length; m++, o += 16) {
      if (matrices[o + 3] === 0 && matrices[o + 7] === 0 && matrices[o + 11] === 0 && matrices[o + 15] === 1) continue;
      let zero = true;
      for (let c = 0; c < 16 && zero; c++) zero = matrices[o + c] === 0;
      const row = [3, 7, 11, 15].map((c) => matrices[o + c]).join(', ');
      fail(
        'invalid',
        `skins[${s}].inverseBindMatrices`,
        zero
          ? `matrix ${m} is all zero, not the inverse of a bind pose`
          : `matrix ${m} has the bottom row (${row}), not (0, 0, 0, 1): an inverse bind matrix must be affine`,
      );
    }
  });
}

/**
 * The skin errors of the glTF spec (as the Khronos validator reports them) that import tolerates and export
 * repairs or reports: a skeleton root that is not a common root of the joints, joints with no common root,
 * joints in no scene with their mesh, a skin on a mesh without JOINTS_n, inverse bind matrices with a
 * byteStride, a joint named twice by one vertex, weights that do not sum to 1. For `rig validate`; runs after
 * the preflight passed, so every index is valid. `parent` comes from checkHierarchy.
 */
export function findSkinErrors(
  root: Json,
  accessors: readonly AccessorLayout[],
  buffers: BufferData,
  parent: Int32Array,
): GltfError[] {
  const errors: GltfError[] = [];
  const nodes = list(root, 'nodes');
  const views = list(root, 'bufferViews');
  const topOf = (n: number) => {
    while (parent[n] >= 0) n = parent[n];
    return n;
  };
  const scenesOfRoot = new Map<number, Set<number>>();
  list(root, 'scenes').forEach((scene, s) => {
    for (const n of (scene.nodes as number[] | undefined) ?? []) {
      let set = scenesOfRoot.get(n);
      if (!set) scenesOfRoot.set(n, (set = new Set()));
      set.add(s);
    }
  });

  const commonRoots = list(root, 'skins').map((skin, s) => {
    const path = `skins[${s}]`;
    const joints = skin.joints as number[];
    const common = commonRoot(parent, joints);
    if (common < 0) {
      const apart = joints.findIndex((j) => topOf(j) !== topOf(joints[0]));
      errors.push(
        new GltfError(
          'invalid',
          `${path}.joints`,
          `have no common root: joints[0] (nodes[${joints[0]}]) and joints[${apart}] (nodes[${joints[apart]}]) are in separate trees`,
        ),
      );
    } else if (skin.skeleton !== undefined && !isAncestorOrSelf(parent, skin.skeleton as number, common)) {
      const below = joints.findIndex((j) => !isAncestorOrSelf(parent, skin.skeleton as number, j));
      errors.push(
        new GltfError(
          'invalid',
          `${path}.skeleton`,
          `nodes[${skin.skeleton as number}] is not a common root of the joints: joints[${below}] (nodes[${joints[below]}]) is not below it`,
        ),
      );
    }
    if (skin.inverseBindMatrices !== undefined) {
      const view = list(root, 'accessors')[skin.inverseBindMatrices as number].bufferView as number | undefined;
      if (view !== undefined && views[view].byteStride !== undefined)
        errors.push(
          new GltfError(
            'invalid',
            `${path}.inverseBindMatrices`,
            `accessors[${skin.inverseBindMatrices as number}] is in bufferViews[${view}], which has a byteStride; inverse bind matrices must be tightly packed`,
          ),
        );
    }
    return common;
  });

  const meshes = list(root, 'meshes');
  nodes.forEach((node, n) => {
    if (node.skin === undefined || node.mesh === undefined) return;
    const s = node.skin as number;
    const unskinned = (meshes[node.mesh as number].primitives as Json[]).findIndex(
      (p) => (p.attributes as Json).JOINTS_0 === undefined,
    );
    if (unskinned >= 0)
      errors.push(
        new GltfError(
          'invalid',
          `nodes[${n}].skin`,
          `is set but meshes[${node.mesh as number}].primitives[${unskinned}] has no JOINTS_0 to bind`,
        ),
      );
    const common = commonRoots[s];
    if (common < 0) return;
    const jointScenes = scenesOfRoot.get(topOf(common));
    const nodeScenes = scenesOfRoot.get(topOf(n));
    if (!nodeScenes || !jointScenes || ![...nodeScenes].some((scene) => jointScenes.has(scene)))
      errors.push(
        new GltfError(
          'invalid',
          `nodes[${n}].skin`,
          `skins[${s}]'s joints are in no scene with this node, so nothing poses its mesh`,
        ),
      );
  });

  meshes.forEach((mesh, m) =>
    (mesh.primitives as Json[]).forEach((primitive, p) => {
      const error = influenceError(
        primitive.attributes as Record<string, number>,
        accessors,
        buffers,
        `meshes[${m}].primitives[${p}].attributes`,
      );
      if (error) errors.push(error);
    }),
  );
  return errors;
}

/**
 * The first vertex of a primitive that names a joint twice with non-zero weights, or whose weights do not
 * sum to 1. The sum and its tolerance are the Khronos validator's (float32 sums, 2e-7 per non-zero weight),
 * so that the two agree on what "normalized" means; import normalizes such weights.
 */
function influenceError(
  attributes: Record<string, number>,
  accessors: readonly AccessorLayout[],
  buffers: BufferData,
  path: string,
): GltfError | null {
  const sets: { joints: ArrayLike<number>; weights: ArrayLike<number> }[] = [];
  for (let set = 0; attributes[`JOINTS_${set}`] !== undefined && attributes[`WEIGHTS_${set}`] !== undefined; set++) {
    const joints = readAccessor(accessors[attributes[`JOINTS_${set}`]], buffers);
    const weights = readAccessor(accessors[attributes[`WEIGHTS_${set}`]], buffers);
    if (!joints || !weights) return null;
    sets.push({ joints, weights });
  }
  if (sets.length === 0) return null;
  const vertices = sets[0].weights.length >> 2;
  const used = new Set<number>();
  for (let v = 0; v < vertices; v++) {
    used.clear();
    let sum = 0;
    let tolerance = 0;
    for (let set = 0; set < sets.length; set++) {
      for (let k = 0; k < 4; k++) {
        const w = sets[set].weights[4 * v + k];
        if (w === 0) continue;
        const joint = sets[set].joints[4 * v + k];
        if (used.has(joint))
          return new GltfError(
            'bad-weights',
            `${path}.JOINTS_${set}`,
            `vertex ${v} names joint ${joint} twice with non-zero weights`,
          );
        used.add(joint);
        sum = Math.fround(sum + w);
        tolerance += 2e-7;
      }
    }
    if (Math.abs(sum - 1) > tolerance)
      return new GltfError('bad-weights', `${path}.WEIGHTS_0`, `vertex ${v}'s weights sum to ${sum}, not 1`);
  }
  return null;
}
