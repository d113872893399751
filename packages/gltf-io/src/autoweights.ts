// Recomputing the weights of every skinned mesh of a document from its skeleton alone (`rig autoweights`).
import {
  boneSegmentsFromSkeleton,
  computeAutomaticWeights,
  computeNearestBoneWeights,
  type AutomaticWeightsOptions,
  type BindInput,
  type Mesh,
  type Primitive,
  type RigDocument,
  type Skin,
  type SkinWeights,
} from '@bonework/skeleton';

export type AutoWeightsMethod = 'heat' | 'nearest';

export interface AutoWeightsOptions {
  /** Bone heat (default) or every vertex to its nearest bone. */
  readonly method?: AutoWeightsMethod;
  /** Passed on to the bone-heat bind of each mesh. */
  readonly heat?: Omit<AutomaticWeightsOptions, 'onProgress'>;
}

/** What was done to one mesh. */
export interface MeshBindReport {
  readonly mesh: string;
  readonly skin: string;
  readonly vertices: number;
  /** Skin joints that received weights. */
  readonly deforming: number;
  /** Skin joints left without weight (see {@link deformingJoints}). */
  readonly nonDeforming: readonly string[];
  readonly ms: number;
}

export interface AutoWeightsResult {
  readonly document: RigDocument;
  readonly meshes: readonly MeshBindReport[];
  /** Meshes that could not be rebound as asked, one line each (e.g. a mesh shared by two skins). */
  readonly warnings: readonly string[];
}

/**
 * The document with the weights of every skinned mesh recomputed from its skin's joints at bind time,
 * ignoring the weights it had. Everything else is kept as is: bones, instances, skins and their joint order,
 * meshes, primitives, vertex order and positions; only each primitive's `skin` is replaced (4 influences).
 * All primitives of a mesh are bound together, as one surface. A mesh instanced with several skins is
 * bound for the first (with a warning).
 */
export function recomputeSkinWeights(document: RigDocument, options: AutoWeightsOptions = {}): AutoWeightsResult {
  const method = options.method ?? 'heat';
  const skinOfMesh = new Map<number, number>();
  const warnings: string[] = [];
  const sharedMeshes = new Set<number>();
  for (const instance of document.instances) {
    if (instance.skin < 0) continue;
    const first = skinOfMesh.get(instance.mesh);
    if (first === undefined) skinOfMesh.set(instance.mesh, instance.skin);
    else if (first !== instance.skin && !sharedMeshes.has(instance.mesh)) {
      sharedMeshes.add(instance.mesh); // one warning per mesh, however many instances share it
      warnings.push(
        `mesh "${document.meshes[instance.mesh].name}" is skinned by several skins; weights follow skin "${document.skins[first].name}"`,
      );
    }
  }

  const reports: MeshBindReport[] = [];
  const meshes = document.meshes.map((mesh, m): Mesh => {
    const skinIndex = skinOfMesh.get(m);
    if (skinIndex === undefined || mesh.primitives.every((p) => p.vertexCount === 0)) return mesh;
    const skin = document.skins[skinIndex];
    const t0 = performance.now();
    const { primitives, deforming } = bindMesh(document, mesh, skin, method, options.heat);
    reports.push({
      mesh: mesh.name,
      skin: skin.name,
      vertices: mesh.primitives.reduce((sum, p) => sum + p.vertexCount, 0),
      deforming: deforming.filter(Boolean).length,
      nonDeforming: skin.joints.filter((_, j) => !deforming[j]),
      ms: performance.now() - t0,
    });
    return { ...mesh, primitives };
  });
  return { document: { ...document, meshes }, meshes: reports, warnings };
}

function bindMesh(
  document: RigDocument,
  mesh: Mesh,
  skin: Skin,
  method: AutoWeightsMethod,
  heat: AutoWeightsOptions['heat'],
): { primitives: Primitive[]; deforming: boolean[] } {
  const merged = mergePrimitives(mesh.primitives);
  const bind = bindMatrices(skin);
  const parents = jointParents(document, skin);
  const deforming = deformingJoints(bind, parents, merged);
  const deformingIndex = skin.joints.map((_, j) => j).filter((j) => deforming[j]);
  const bones = boneSegmentsFromSkeleton(bind, parents, skin.joints, { deforming, fitLeavesTo: merged.positions });
  const weights =
    method === 'heat'
      ? computeAutomaticWeights({ ...merged, bones }, heat)
      : computeNearestBoneWeights({ ...merged, bones });

  let offset = 0;
  const primitives = mesh.primitives.map((primitive): Primitive => {
    const n = primitive.vertexCount;
    const joints = new Uint16Array(4 * n);
    for (let k = 0; k < 4 * n; k++) joints[k] = deformingIndex[weights.joints[4 * offset + k]];
    const skinWeights: SkinWeights = {
      influences: 4,
      joints,
      weights: weights.weights.slice(4 * offset, 4 * (offset + n)),
    };
    offset += n;
    return { ...primitive, skin: skinWeights };
  });
  return { primitives, deforming };
}

/** All primitives as one bind input (triangles of each shifted by its vertex offset). */
function mergePrimitives(primitives: readonly Primitive[]): Omit<BindInput, 'bones'> {
  const count = primitives.reduce((sum, p) => sum + p.vertexCount, 0);
  const indexCount = primitives.reduce((sum, p) => sum + (p.indices ? p.indices.length : p.vertexCount), 0);
  const positions = new Float32Array(3 * count);
  const indices = new Uint32Array(indexCount);
  let vertex = 0,
    index = 0;
  for (const p of primitives) {
    positions.set(p.positions.subarray(0, 3 * p.vertexCount), 3 * vertex);
    if (p.indices) for (let i = 0; i < p.indices.length; i++) indices[index++] = vertex + p.indices[i];
    else for (let i = 0; i < p.vertexCount; i++) indices[index++] = vertex + i;
    vertex += p.vertexCount;
  }
  return { positions, indices };
}

/** Each joint's world matrix at bind time, in the mesh's space: the inverse of its inverse bind matrix. */
function bindMatrices(skin: Skin): Float32Array {
  const bind = new Float32Array(skin.inverseBindMatrices.length);
  for (let j = 0; j < skin.joints.length; j++) invertAffine(skin.inverseBindMatrices, 16 * j, bind);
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

/** Per joint, the index of its nearest ancestor bone that is also a joint of the skin, or -1. */
function jointParents(document: RigDocument, skin: Skin): number[] {
  const bones = document.skeleton.bones;
  const boneIndex = new Map(bones.map((bone, i) => [bone.name, i]));
  const jointOfBone = new Map(skin.joints.map((name, j) => [boneIndex.get(name) ?? -1, j]));
  return skin.joints.map((name) => {
    for (let b = bones[boneIndex.get(name) ?? -1]?.parent ?? -1; b >= 0; b = bones[b].parent) {
      const joint = jointOfBone.get(b);
      if (joint !== undefined) return joint;
    }
    return -1;
  });
}

/**
 * Which joints get weights. glTF has no "deform" flag, so two kinds of helper joints are recognized and
 * left out (they still end their parent's segment, and keep their place in the joint list):
 * - a zero-length joint: it has child joints and all of them sit on its head (Fox's `_rootJoint`):
 *   the children carry the same place with a direction;
 * - a placement root outside the mesh: a joint on the trunk of the hierarchy (every other joint is its
 *   ancestor or descendant) whose head lies outside the surface, like a root bone on the ground between
 *   the feet (Fox's `b_Root_00`), which would otherwise take the belly above it.
 * If that would leave no joint, every joint deforms.
 */
export function deformingJoints(
  bind: ArrayLike<number>,
  parents: readonly number[],
  mesh: Omit<BindInput, 'bones'>,
): boolean[] {
  const count = parents.length;
  const head = (j: number) => [bind[16 * j + 12], bind[16 * j + 13], bind[16 * j + 14]] as const;
  const children = parents.map((_, j) => parents.flatMap((p, c) => (p === j ? [c] : [])));
  const extent = Math.max(1e-12, ...parents.flatMap((_, a) => parents.map((_, b) => distance(head(a), head(b)))));
  // Proper ancestors and descendants of each joint, counted in one walk up from every joint.
  const ancestors = new Array<number>(count).fill(0);
  const descendants = new Array<number>(count).fill(0);
  for (let j = 0; j < count; j++) {
    for (let p = parents[j]; p >= 0 && ancestors[j] < count; p = parents[p]) {
      ancestors[j]++;
      descendants[p]++;
    }
  }

  const deforming = parents.map((_, j) => {
    const zeroLength = children[j].length > 0 && children[j].every((c) => distance(head(c), head(j)) <= 1e-6 * extent);
    if (zeroLength) return false;
    const onTrunk = descendants[j] + ancestors[j] === count - 1;
    return !(onTrunk && count > 1 && !insideMesh(head(j), mesh));
  });
  return deforming.some(Boolean) ? deforming : deforming.map(() => true);
}

/**
 * Whether a point is enclosed by the mesh: rays along ±x, ±y and ±z all hit it, but one (a hole, an open
 * neck). Not the parity of crossings, which is wrong where closed parts overlap (a robot's hip inside its
 * thigh and its pelvis). Brute force over the triangles: it runs for the few trunk joints only.
 */
function insideMesh(point: readonly [number, number, number], mesh: Omit<BindInput, 'bones'>): boolean {
  let escapes = 0;
  for (let axis = 0; axis < 3; axis++) for (const sign of [1, -1]) if (!rayHitsMesh(point, axis, sign, mesh)) escapes++;
  return escapes <= 1;
}

/** Whether the ray from `point` along ±axis (slightly tilted, so that it misses edges) hits a triangle. */
function rayHitsMesh(
  point: readonly [number, number, number],
  axis: number,
  sign: number,
  mesh: Omit<BindInput, 'bones'>,
): boolean {
  const { positions, indices } = mesh;
  const dir = [1.13e-3, 0.71e-3, 0.37e-3];
  dir[axis] = sign;
  const [dx, dy, dz] = dir;
  const triangleCount = indices ? indices.length / 3 : positions.length / 9;
  for (let f = 0; f < triangleCount; f++) {
    const a = 3 * (indices ? indices[3 * f] : 3 * f);
    const b = 3 * (indices ? indices[3 * f + 1] : 3 * f + 1);
    const c = 3 * (indices ? indices[3 * f + 2] : 3 * f + 2);
    // Möller–Trumbore, two-sided, t > 0.
    const e1x = positions[b] - positions[a],
      e1y = positions[b + 1] - positions[a + 1],
      e1z = positions[b + 2] - positions[a + 2];
    const e2x = positions[c] - positions[a],
      e2y = positions[c + 1] - positions[a + 1],
      e2z = positions[c + 2] - positions[a + 2];
    const px = dy * e2z - dz * e2y,
      py = dz * e2x - dx * e2z,
      pz = dx * e2y - dy * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    if (det === 0) continue;
    const sx = point[0] - positions[a],
      sy = point[1] - positions[a + 1],
      sz = point[2] - positions[a + 2];
    const u = (sx * px + sy * py + sz * pz) / det;
    if (u < 0 || u > 1) continue;
    const qx = sy * e1z - sz * e1y,
      qy = sz * e1x - sx * e1z,
      qz = sx * e1y - sy * e1x;
    const v = (dx * qx + dy * qy + dz * qz) / det;
    if (v < 0 || u + v > 1) continue;
    if ((e2x * qx + e2y * qy + e2z * qz) / det > 0) return true;
  }
  return false;
}

function distance(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
