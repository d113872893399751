// Add a bone whose joint is at a world point (Edit mode's click and extrude). A mesh already bound keeps its shape.
import { mat4, quat, vec3 } from 'gl-matrix';
import type { RigDocument } from '../document';
import { matrixToTransform } from '../math/transform';
import { addBone as addToSkeleton, boneIndex, getBone, restWorldMatrices } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import type { Transform, Vec3 } from '../rig/transform';
import { setRest } from './setRest';
import { withSceneRoot } from './shared';

export interface AddBoneAt {
  readonly name: string;
  /** The bone the new one hangs under, or null for a new root of the shown scene. */
  readonly parent: string | null;
  /** World position of the new joint. */
  readonly head: Vec3;
}

/**
 * Adds one bone with its joint at `head`. Its world rotation and scale are its parent's. A parent that had
 * no child yet is turned so its +Y points at the new joint (Blender's convention: a bone points at its
 * child), which gives roll and leaf directions a meaning; a node that carries a mesh is left as it is.
 * Throws SkeletonError for a taken name.
 */
export function addBone(doc: RigDocument, spec: AddBoneAt): RigDocument {
  const { name, parent, head } = spec;
  let next = doc;
  if (parent !== null) {
    const p = boneIndex(doc.skeleton, getBone(doc.skeleton, parent).name);
    const hasChild = doc.skeleton.bones.some((b) => b.parent === p);
    // A node that carries a mesh is not turned: its rotation places the mesh (a rigid one would move).
    const carries = doc.instances.some((inst) => inst.node === parent);
    const world = worldOf(doc.skeleton, p);
    const from: Vec3 = [world[12], world[13], world[14]];
    const dir = vec3.sub(vec3.create(), head, from);
    if (!hasChild && !carries && vec3.length(dir) > 1e-9) {
      const scale = matrixToTransform(world).scale;
      // `as quat`: gl-matrix types rotationTo's result as any.
      const turn = quat.rotationTo(quat.create(), [0, 1, 0], vec3.normalize(dir, dir)) as quat;
      const aimed = mat4.fromRotationTranslationScale(mat4.create(), turn, from, scale);
      const grand = doc.skeleton.bones[p].parent;
      next = setRest(doc, parent, localFor(doc.skeleton, grand, aimed), { rebind: true });
    }
  }
  const skeleton0 = next.skeleton;
  const p = parent === null ? -1 : boneIndex(skeleton0, parent);
  // Same world rotation and scale as the parent, joint at `head`.
  const placed = p < 0 ? mat4.create() : worldOf(skeleton0, p);
  placed[12] = head[0];
  placed[13] = head[1];
  placed[14] = head[2];
  const skeleton = addToSkeleton(skeleton0, { name, parent, rest: localFor(skeleton0, p, placed) });
  const added = { ...next, skeleton };
  return parent === null ? withSceneRoot(added, name) : added;
}

function worldOf(skeleton: Skeleton, i: number): mat4 {
  return mat4.clone(restWorldMatrices(skeleton).subarray(16 * i, 16 * i + 16));
}

/** The local rest that puts a bone under parent index `p` (-1: a root) at `world`. */
export function localFor(skeleton: Skeleton, p: number, world: ArrayLike<number>): Transform {
  const inverse = p < 0 ? mat4.create() : (mat4.invert(mat4.create(), worldOf(skeleton, p)) ?? mat4.create());
  return matrixToTransform(mat4.multiply(mat4.create(), inverse, world as mat4));
}
