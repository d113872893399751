// Delete a bone from the document: its children move up to its parent keeping their world rest, the vertices
// it deformed follow the parent from now on (same rest shape), its animation tracks go.
import { mat4 } from 'gl-matrix';
import type { RigDocument } from '../document';
import type { Mesh, SkinWeights } from '../mesh/mesh.types';
import { boneIndex, removeBone as removeFromSkeleton } from '../rig/skeleton';
import { EditError } from './editError';
import { pruneChains } from './pruneChains';
import { replaceAt, scenesAfter } from './shared';

/**
 * Refused (EditError) for a bone that carries a mesh ('carries-mesh') and for a root bone that deforms
 * vertices ('root-joint'); throws SkeletonError for an unknown bone.
 */
export function removeBone(doc: RigDocument, name: string): RigDocument {
  const k = boneIndex(doc.skeleton, name);
  const bone = doc.skeleton.bones[k];
  const carried = doc.instances.find((inst) => inst.node === name);
  if (carried) {
    throw new EditError(
      'carries-mesh',
      `"${name}" carries the mesh "${doc.meshes[carried.mesh]?.name ?? carried.mesh}"; it cannot be deleted`,
    );
  }
  const parent = bone && bone.parent >= 0 ? doc.skeleton.bones[bone.parent] : null;
  const skeleton = removeFromSkeleton(doc.skeleton, name);

  let meshes = doc.meshes;
  const skins = doc.skins.map((skin, skinIndex) => {
    const j = skin.joints.indexOf(name);
    if (j < 0) return skin.skeletonRoot === name ? { ...skin, skeletonRoot: parent?.name ?? null } : skin;
    if (!parent)
      throw new EditError('root-joint', `"${name}" is a root bone that deforms a mesh; it cannot be deleted`);
    const p = skin.joints.indexOf(parent.name);
    const skeletonRoot = skin.skeletonRoot === name ? parent.name : skin.skeletonRoot;
    if (p < 0) {
      // The parent takes the joint's place. Its inverse bind is chosen so that the bind shape stays:
      // B_parent = B_bone · L_bone⁻¹, hence IBM_parent = L_bone · IBM_bone.
      const inverseBindMatrices = skin.inverseBindMatrices.slice();
      const local = mat4.fromRotationTranslationScale(
        mat4.create(),
        bone.rest.rotation,
        bone.rest.translation,
        bone.rest.scale,
      );
      const ibm = inverseBindMatrices.subarray(16 * j, 16 * j + 16);
      mat4.multiply(ibm, local, ibm);
      return {
        ...skin,
        joints: skin.joints.map((n) => (n === name ? parent.name : n)),
        inverseBindMatrices,
        skeletonRoot,
      };
    }
    // The parent is a joint already: its vertices take over the bone's weights and the joint goes.
    for (const m of meshesOfSkin(doc, skinIndex))
      meshes = replaceAt(
        meshes,
        m,
        mapWeights(meshes[m], (w) => mergeJoint(w, j, p)),
      );
    const inverseBindMatrices = new Float32Array(skin.inverseBindMatrices.length - 16);
    inverseBindMatrices.set(skin.inverseBindMatrices.subarray(0, 16 * j));
    inverseBindMatrices.set(skin.inverseBindMatrices.subarray(16 * j + 16), 16 * j);
    return { ...skin, joints: skin.joints.filter((n) => n !== name), inverseBindMatrices, skeletonRoot };
  });

  return pruneChains({
    ...doc,
    skeleton,
    skins,
    meshes,
    clips: doc.clips.map((clip) =>
      clip.tracks.some((t) => t.target === name)
        ? { ...clip, tracks: clip.tracks.filter((t) => t.target !== name) }
        : clip,
    ),
    scenes: scenesAfter(doc, skeleton),
  });
}

/** Indices of the meshes drawn with skin `skinIndex`. */
function meshesOfSkin(doc: RigDocument, skinIndex: number): number[] {
  return [...new Set(doc.instances.filter((i) => i.skin === skinIndex).map((i) => i.mesh))];
}

function mapWeights(mesh: Mesh, f: (w: SkinWeights) => SkinWeights): Mesh {
  return { ...mesh, primitives: mesh.primitives.map((prim) => (prim.skin ? { ...prim, skin: f(prim.skin) } : prim)) };
}

/**
 * Weights with joint `from` merged into joint `into`, and joint indices above `from` shifted down by one
 * (the joint leaves the skin). Where a vertex then names `into` twice, the weights are added into the first.
 */
export function mergeJoint(w: SkinWeights, from: number, into: number): SkinWeights {
  const joints = new Uint16Array(w.joints.length);
  const weights = w.weights.slice();
  const target = into > from ? into - 1 : into;
  const n = w.influences;
  for (let v = 0; v < joints.length; v += n) {
    let first = -1;
    for (let i = v; i < v + n; i++) {
      const jt = w.joints[i];
      const mapped = jt === from ? target : jt > from ? jt - 1 : jt;
      joints[i] = mapped;
      if (mapped !== target || weights[i] === 0) continue;
      if (first < 0) first = i;
      else {
        weights[first] += weights[i];
        weights[i] = 0;
        joints[i] = 0;
      }
    }
  }
  return { influences: w.influences, joints, weights };
}
