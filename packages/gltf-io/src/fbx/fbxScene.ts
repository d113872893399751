// FBXLoader's three.js scene → a RigDocument. The bones are the scene's Bone objects; the nodes above the
// top bones (Blender's armature node, the loader's root) are folded into those bones, and the file's unit
// scale (FBX counts centimetres: UnitScaleFactor 1 = 1 cm) with it, so the document is in metres and Y up
// with no scale on any bone (a uniform scale on a bone is pushed into its children's translations).
// The rest pose is the skin's bind pose (the clusters' TransformLink) where a bone has one, else its place in
// the file. Skinned vertices are taken at their bind place in the same space; each skin's inverse bind
// matrices are the inverses of those rest poses, so the mesh sits on the skeleton as it was weighted.
import {
  Matrix3,
  Matrix4,
  PropertyBinding,
  Quaternion,
  Vector3,
  type BufferAttribute,
  type Bone as ThreeBone,
  type Group,
  type Material as ThreeMaterial,
  type Mesh as ThreeMesh,
  type Object3D,
  type SkinnedMesh,
} from 'three';
import {
  createClip,
  edits,
  createSkeleton,
  matrixToTransform,
  type BoneSpec,
  type Clip,
  type Material,
  type Mesh,
  type MeshInstance,
  type Primitive,
  type RigDocument,
  type Skin,
  type Track,
} from '@bonework/skeleton';
import { FbxError } from './fbxError';

interface Converted {
  readonly document: RigDocument;
  readonly unitScale: number;
  readonly warnings: string[];
}

interface BoneInfo {
  readonly object: ThreeBone;
  readonly name: string;
  /** Index of the nearest Bone ancestor in the list, or -1. */
  readonly parent: number;
  /** Rest world, metres, with its uniform scale taken out. */
  readonly world: Matrix4;
  /** The uniform scale the file's rest world had here (taken out of `world`). */
  readonly scale: number;
}

export function documentOfFbxScene(scene: Group, modelNames: readonly string[], name: string): Converted {
  const warnings: string[] = [];
  const factor = Number((scene.userData as { unitScaleFactor?: unknown }).unitScaleFactor ?? 1);
  const unitScale = Number.isFinite(factor) && factor > 0 ? factor / 100 : 0.01;
  scene.updateMatrixWorld(true);
  // File space: the loader's root (an up-axis turn) kept, our unit scale applied.
  const toMetres = new Matrix4().makeScale(unitScale, unitScale, unitScale);
  const fileSpace = (m: Matrix4) => new Matrix4().multiplyMatrices(toMetres, m);

  const original = new Map<string, string>();
  for (const n of modelNames) original.set(PropertyBinding.sanitizeNodeName(n), n);
  const bindWorld = bindWorlds(scene);

  const bones: BoneInfo[] = [];
  const index = new Map<Object3D, number>();
  const taken = new Set<string>();
  scene.traverse((object) => {
    if (!(object as ThreeBone).isBone) return;
    let up = object.parent;
    while (up && !index.has(up)) up = up.parent;
    const parent = up ? index.get(up)! : -1;
    const world = fileSpace(bindWorld.get(object) ?? object.matrixWorld);
    const scale = uniformScale(world);
    if (scale === null) warnings.push(`bone "${object.name}": a non-uniform scale at rest is read as uniform`);
    const s = scale ?? Math.cbrt(Math.abs(world.determinant()));
    world.multiply(new Matrix4().makeScale(1 / s, 1 / s, 1 / s));
    const base = original.get(object.name) ?? object.name;
    const unique = edits.uniqueBoneName(taken, base);
    taken.add(unique);
    index.set(object, bones.length);
    bones.push({ object: object as ThreeBone, name: unique, parent, world, scale: s });
  });
  if (bones.length === 0) throw new FbxError('no-skeleton', 'Objects', 'the file has no skeleton (no bones)');

  const specs: BoneSpec[] = bones.map((b) => {
    const local = b.parent < 0 ? b.world.clone() : bones[b.parent].world.clone().invert().multiply(b.world);
    const rest = matrixToTransform(local.elements);
    const values = [...rest.translation, ...rest.rotation, ...rest.scale];
    if (!values.every(Number.isFinite))
      throw new FbxError('bad-number', `model "${b.name}"`, 'its rest transform is not finite (a zero scale?)');
    return { name: b.name, parent: b.parent < 0 ? null : bones[b.parent].name, rest };
  });
  const skeleton = createSkeleton(specs);

  const materials: Material[] = [];
  const materialIndex = new Map<ThreeMaterial, number>();
  const materialOf = (m: ThreeMaterial): number => {
    let i = materialIndex.get(m);
    if (i === undefined) {
      const color = (m as { color?: { r: number; g: number; b: number } }).color;
      i = materials.length;
      materials.push({
        name: m.name,
        baseColorFactor: color ? [color.r, color.g, color.b, m.opacity] : [1, 1, 1, m.opacity],
        baseColorTexture: -1,
        doubleSided: m.side === 2,
      });
      materialIndex.set(m, i);
    }
    return i;
  };

  const meshes: Mesh[] = [];
  const skins: Skin[] = [];
  const instances: MeshInstance[] = [];
  let textures = 0;
  scene.traverse((object) => {
    const mesh = object as ThreeMesh;
    if (!mesh.isMesh) return;
    const skinned = (mesh as SkinnedMesh).isSkinnedMesh ? (mesh as SkinnedMesh) : null;
    const part = `model "${original.get(mesh.name) ?? mesh.name}"`;
    let placement: Matrix4;
    let node: string;
    let skin = -1;
    let jointOf: Int32Array | null = null;
    if (skinned) {
      const joints = skinned.skeleton.bones.map((b) => index.get(b));
      if (joints.some((j) => j === undefined))
        throw new FbxError('bad-structure', part, 'its skin names a bone outside the skeleton');
      const ibm = new Float32Array(16 * joints.length);
      joints.forEach((j, k) => ibm.set(bones[j!].world.clone().invert().elements, 16 * k));
      jointOf = Int32Array.from(joints as number[]);
      skin = skins.length;
      skins.push({
        name: mesh.name,
        joints: joints.map((j) => bones[j!].name),
        inverseBindMatrices: ibm,
        skeletonRoot: null,
      });
      let root = joints[0]!;
      while (bones[root].parent >= 0) root = bones[root].parent;
      node = bones[root].name;
      placement = fileSpace(skinned.bindMatrix);
    } else {
      let up = mesh.parent;
      while (up && !index.has(up)) up = up.parent;
      if (!up) {
        warnings.push(`${part}: a mesh under no bone is left out`);
        return;
      }
      const bone = bones[index.get(up)!];
      node = bone.name;
      placement = bone.world.clone().invert().multiply(fileSpace(mesh.matrixWorld));
    }
    const list = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
    for (const m of list) if ((m as { map?: unknown }).map) textures++;
    const primitives = primitivesOf(mesh, placement, jointOf, list.map(materialOf), part, warnings);
    instances.push({ node, mesh: meshes.length, skin, morphWeights: null });
    meshes.push({ name: original.get(mesh.name) ?? mesh.name, primitives, morphWeights: [] });
  });
  if (textures > 0) warnings.push(`${textures} texture(s) are not imported: the materials keep their colours`);

  const clips = scene.animations.map((animation, i) => clipOf(animation, bones, index, toMetres, i, warnings));
  const document: RigDocument = {
    name,
    skeleton,
    skins,
    meshes,
    instances,
    materials,
    images: [],
    clips,
    scenes: [{ name, roots: bones.filter((b) => b.parent < 0).map((b) => b.name) }],
    scene: 0,
  };
  return { document, unitScale, warnings };
}

/** Each skinned bone's world at bind time, from its skin's inverse bind matrix (the cluster's TransformLink). */
function bindWorlds(scene: Object3D): Map<Object3D, Matrix4> {
  const worlds = new Map<Object3D, Matrix4>();
  scene.traverse((object) => {
    const skinned = object as SkinnedMesh;
    if (!skinned.isSkinnedMesh) return;
    skinned.skeleton.bones.forEach((bone, k) => {
      if (!worlds.has(bone)) worlds.set(bone, skinned.skeleton.boneInverses[k].clone().invert());
    });
  });
  return worlds;
}

/** The scale of a similarity matrix (the same along every axis, within 1e-4), else null. */
function uniformScale(m: Matrix4): number | null {
  const e = m.elements;
  const sx = Math.hypot(e[0], e[1], e[2]);
  const sy = Math.hypot(e[4], e[5], e[6]);
  const sz = Math.hypot(e[8], e[9], e[10]);
  return Math.abs(sx - sy) <= 1e-4 * sx && Math.abs(sx - sz) <= 1e-4 * sx ? sx : null;
}

function primitivesOf(
  mesh: ThreeMesh,
  placement: Matrix4,
  jointOf: Int32Array | null,
  materialIndices: number[],
  part: string,
  warnings: string[],
): Primitive[] {
  const geometry = mesh.geometry;
  const position = geometry.getAttribute('position') as BufferAttribute | undefined;
  if (!position || position.itemSize !== 3) throw new FbxError('bad-structure', part, 'its geometry has no vertices');
  const normal = geometry.getAttribute('normal') as BufferAttribute | undefined;
  const uv = geometry.getAttribute('uv') as BufferAttribute | undefined;
  const skinIndex = geometry.getAttribute('skinIndex') as BufferAttribute | undefined;
  const skinWeight = geometry.getAttribute('skinWeight') as BufferAttribute | undefined;
  const index = geometry.getIndex();
  const count = index ? index.count : position.count;
  const groups = geometry.groups.length > 0 ? geometry.groups : [{ start: 0, count, materialIndex: 0 }];
  const normalMatrix = new Matrix3().getNormalMatrix(placement);
  const v = new Vector3();
  let unweighted = 0;
  const out: Primitive[] = [];
  for (const group of groups) {
    const n = Math.max(0, Math.min(group.count, count - group.start));
    if (n === 0) continue;
    const positions = new Float32Array(3 * n);
    const normals = normal ? new Float32Array(3 * n) : null;
    const uvs = uv ? new Float32Array(2 * n) : null;
    const joints = jointOf ? new Uint16Array(4 * n) : null;
    const weights = jointOf ? new Float32Array(4 * n) : null;
    for (let k = 0; k < n; k++) {
      const i = index ? index.getX(group.start + k) : group.start + k;
      v.fromBufferAttribute(position, i).applyMatrix4(placement);
      v.toArray(positions, 3 * k);
      if (normal && normals) {
        v.fromBufferAttribute(normal, i).applyMatrix3(normalMatrix).normalize();
        v.toArray(normals, 3 * k);
      }
      if (uv && uvs) {
        uvs[2 * k] = uv.getX(i);
        uvs[2 * k + 1] = uv.getY(i);
      }
      if (jointOf && joints && weights) {
        let sum = 0;
        for (let c = 0; c < 4; c++) {
          const w = skinIndex && skinWeight ? skinWeight.getComponent(i, c) : 0;
          const j = skinIndex ? skinIndex.getComponent(i, c) : 0;
          const ok = Number.isFinite(w) && w > 0 && j >= 0 && j < jointOf.length;
          joints[4 * k + c] = ok ? j : 0;
          weights[4 * k + c] = ok ? w : 0;
          sum += ok ? w : 0;
        }
        if (sum > 0) for (let c = 0; c < 4; c++) weights[4 * k + c] /= sum;
        else {
          // glTF wants weights that sum to 1: an unweighted vertex follows the skin's first bone.
          weights[4 * k] = 1;
          unweighted++;
        }
      }
    }
    if (!positions.every(Number.isFinite))
      throw new FbxError('bad-number', part, 'a vertex position is not a finite number');
    out.push({
      vertexCount: n,
      positions,
      normals: normals && normals.every(Number.isFinite) ? normals : null,
      uvs,
      indices: null,
      skin: joints && weights ? { influences: 4, joints, weights } : null,
      morphTargets: [],
      material: materialIndices[group.materialIndex ?? 0] ?? -1,
    });
  }
  if (unweighted > 0)
    warnings.push(`${part}: ${unweighted} vertices had no skin weight and follow the skin's first bone`);
  return out;
}

/**
 * One of the loader's clips as tracks on our bones. A bone's local keys stay as they are, except for the
 * uniform scales taken out of the rest (a translation is scaled by its parent's, a scale divided by its own)
 * and for the top bones, whose keys take the nodes above them (at their place in the file) and the unit scale.
 */
function clipOf(
  animation: Group['animations'][number],
  bones: readonly BoneInfo[],
  index: ReadonlyMap<Object3D, number>,
  toMetres: Matrix4,
  which: number,
  warnings: string[],
): Clip {
  const byName = new Map<string, number>();
  for (const [object, i] of index) byName.set(object.name, i);
  const above = bones.map((b) => {
    if (b.parent >= 0) return null;
    const m = new Matrix4().multiplyMatrices(toMetres, b.object.parent ? b.object.parent.matrixWorld : new Matrix4());
    const t = new Vector3();
    const q = new Quaternion();
    const s = new Vector3();
    m.decompose(t, q, s);
    return { t, q, s: s.x };
  });
  const name = animation.name || `animation ${which}`;
  let start = Infinity;
  for (const track of animation.tracks) if (track.times.length > 0) start = Math.min(start, track.times[0]);
  const tracks: Track[] = [];
  let dropped = 0;
  for (const track of animation.tracks) {
    const dot = track.name.lastIndexOf('.');
    const target = track.name.slice(0, dot);
    const property = track.name.slice(dot + 1);
    const b = byName.get(target);
    if (b === undefined || !['position', 'quaternion', 'scale'].includes(property)) {
      if (!isConstant(track.values, track.getValueSize())) dropped++;
      continue;
    }
    const bone = bones[b];
    const parentScale = bone.parent >= 0 ? bones[bone.parent].scale : above[b]!.s;
    const fold = above[b];
    const values = Float32Array.from(track.values);
    const v = new Vector3();
    const q = new Quaternion();
    for (let k = 0; k < track.times.length; k++) {
      if (property === 'position') {
        v.fromArray(values, 3 * k);
        if (fold) v.multiplyScalar(fold.s).applyQuaternion(fold.q).add(fold.t);
        else v.multiplyScalar(parentScale);
        v.toArray(values, 3 * k);
      } else if (property === 'quaternion') {
        if (fold)
          q.fromArray(values, 4 * k)
            .premultiply(fold.q)
            .toArray(values, 4 * k);
      } else {
        for (let c = 0; c < 3; c++) values[3 * k + c] *= parentScale / bone.scale;
      }
    }
    if (!values.every(Number.isFinite))
      throw new FbxError('bad-number', `animation "${name}"`, `a key of bone "${bone.name}" is not finite`);
    const times = Float32Array.from(track.times, (t) => t - start);
    for (let k = 1; k < times.length; k++)
      if (!(times[k] > times[k - 1]))
        throw new FbxError('bad-number', `animation "${name}"`, `the key times of bone "${bone.name}" do not increase`);
    tracks.push({
      target: bone.name,
      path: property === 'position' ? 'translation' : property === 'quaternion' ? 'rotation' : 'scale',
      interpolation: 'LINEAR',
      times,
      values,
    });
  }
  if (dropped > 0) warnings.push(`animation "${name}": ${dropped} track(s) on nodes that are not bones are left out`);
  return createClip(name, tracks);
}

function isConstant(values: ArrayLike<number>, size: number): boolean {
  for (let i = size; i < values.length; i++) if (Math.abs(values[i] - values[i % size]) > 1e-6) return false;
  return true;
}
