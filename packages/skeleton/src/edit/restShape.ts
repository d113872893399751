// Where the rest pose puts a mesh instance's vertices in the world: what a second mesh is matched against
// (weight transfer) and what a mesh brought in from another file is baked to (addMeshes).
import type { RigDocument } from '../document';
import type { Primitive } from '../mesh/mesh.types';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';

/**
 * The instance's primitives with positions, normals and morph deltas in world space at the rest pose: N·p
 * for a rigid mesh (N its node's rest world matrix), Σ w_j·B_j·IBM_j·p for a skinned one (glTF ignores a
 * skinned mesh's node), B_j the joints' rest world matrices. Everything else (skin, uvs, indices) is kept.
 */
export function restShape(doc: RigDocument, instance: number): Primitive[] {
  const inst = doc.instances[instance];
  const world = restWorldMatrices(doc.skeleton);
  const skin = inst.skin >= 0 ? doc.skins[inst.skin] : null;
  // Per joint (or for the node alone) the matrix that takes mesh space to the world at rest.
  let jointMatrices: Float64Array;
  if (skin) {
    jointMatrices = new Float64Array(16 * skin.joints.length);
    skin.joints.forEach((name, j) => {
      const b = boneIndex(doc.skeleton, name);
      multiply(world, 16 * b, skin.inverseBindMatrices, 16 * j, jointMatrices, 16 * j);
    });
  } else {
    const b = boneIndex(doc.skeleton, inst.node);
    jointMatrices = b >= 0 ? Float64Array.from(world.subarray(16 * b, 16 * b + 16)) : identity();
  }
  const m = new Float64Array(16);
  return doc.meshes[inst.mesh].primitives.map((p): Primitive => {
    const positions = new Float32Array(3 * p.vertexCount);
    const normals = p.normals ? new Float32Array(3 * p.vertexCount) : null;
    const deltas = p.morphTargets.map((t) => ({
      positions: t.positions ? new Float32Array(t.positions.length) : null,
      normals: t.normals ? new Float32Array(t.normals.length) : null,
    }));
    for (let v = 0; v < p.vertexCount; v++) {
      vertexMatrix(p, v, jointMatrices, skin !== null, m);
      const o = 3 * v;
      transform(m, p.positions, o, positions, true);
      if (normals && p.normals) transformNormal(m, p.normals, o, normals);
      p.morphTargets.forEach((t, k) => {
        if (t.positions) transform(m, t.positions, o, deltas[k].positions!, false);
        if (t.normals) transformNormal(m, t.normals, o, deltas[k].normals!, false);
      });
    }
    return { ...p, positions, normals, morphTargets: deltas };
  });
}

function identity(): Float64Array {
  return Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
}

/** out = a·b for column-major 4×4 matrices at offsets. */
function multiply(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, out: Float64Array, oo: number) {
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[ao + 4 * k + r] * b[bo + 4 * c + k];
      out[oo + 4 * c + r] = s;
    }
}

/** The blended matrix of vertex v (its weights over the joint matrices), or the node's for a rigid mesh. */
function vertexMatrix(p: Primitive, v: number, joints: Float64Array, skinned: boolean, out: Float64Array): void {
  if (!skinned || !p.skin) {
    out.set(joints.subarray(0, 16));
    return;
  }
  out.fill(0);
  const inf = p.skin.influences;
  for (let k = v * inf; k < (v + 1) * inf; k++) {
    const w = p.skin.weights[k];
    if (!(w > 0)) continue;
    const o = 16 * p.skin.joints[k];
    for (let i = 0; i < 16; i++) out[i] += w * joints[o + i];
  }
}

function transform(m: Float64Array, from: ArrayLike<number>, o: number, to: Float32Array, point: boolean): void {
  const x = from[o],
    y = from[o + 1],
    z = from[o + 2];
  const w = point ? 1 : 0;
  for (let r = 0; r < 3; r++) to[o + r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r] * w;
}

/** A normal through the inverse transpose of m's linear part (its cofactors), kept at its length or unit. */
function transformNormal(m: Float64Array, from: ArrayLike<number>, o: number, to: Float32Array, unit = true): void {
  const x = from[o],
    y = from[o + 1],
    z = from[o + 2];
  // Columns of the cofactor matrix: cross products of m's columns.
  const c0 = [m[5] * m[10] - m[6] * m[9], m[6] * m[8] - m[4] * m[10], m[4] * m[9] - m[5] * m[8]];
  const c1 = [m[9] * m[2] - m[10] * m[1], m[10] * m[0] - m[8] * m[2], m[8] * m[1] - m[9] * m[0]];
  const c2 = [m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6], m[0] * m[5] - m[1] * m[4]];
  let nx = c0[0] * x + c1[0] * y + c2[0] * z,
    ny = c0[1] * x + c1[1] * y + c2[1] * z,
    nz = c0[2] * x + c1[2] * y + c2[2] * z;
  const length = Math.hypot(nx, ny, nz);
  const scale = length > 0 ? (unit ? 1 : Math.hypot(x, y, z)) / length : 0;
  nx *= scale;
  ny *= scale;
  nz *= scale;
  to[o] = nx;
  to[o + 1] = ny;
  to[o + 2] = nz;
}
