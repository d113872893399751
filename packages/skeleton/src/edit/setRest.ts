// Set a bone's rest (local) transform, in Edit mode (the meshes keep their shape) or Object mode (they follow).
import { mat4 } from 'gl-matrix';
import type { RigDocument } from '../document';
import { matrixToTransform } from '../math/transform';
import { boneIndex, restWorldMatrices, setRest as setRestInSkeleton } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import type { Transform } from '../rig/transform';
import { rebindSkins } from './shared';

export interface SetRestOptions {
  /**
   * Edit mode: the inverse bind matrices of every joint whose world rest moved are corrected so that the
   * meshes keep their rest shape (B_new · IBM_new = B_old · IBM_old). Without it (Object mode) they follow.
   */
  readonly rebind: boolean;
  /** The bone's children keep their world rest (their local rests change); default false: they follow. */
  readonly keepChildren?: boolean;
}

export function setRest(doc: RigDocument, name: string, rest: Transform, options: SetRestOptions): RigDocument {
  let skeleton = setRestInSkeleton(doc.skeleton, name, rest);
  if (options.keepChildren) skeleton = keepChildrenOf(doc.skeleton, skeleton, name);
  const skins = options.rebind ? rebindSkins(doc.skins, doc.skeleton, skeleton) : doc.skins;
  return { ...doc, skeleton, skins };
}

/** `after` with the children of `name` given the local rests that put them where they were in `before`. */
function keepChildrenOf(before: Skeleton, after: Skeleton, name: string): Skeleton {
  const k = boneIndex(after, name);
  const children = after.bones.flatMap((b, i) => (b.parent === k ? [i] : []));
  if (children.length === 0) return after;
  const oldWorld = restWorldMatrices(before);
  const newWorld = restWorldMatrices(after);
  const inverseParent = mat4.invert(new Float64Array(16), newWorld.subarray(16 * k, 16 * k + 16));
  if (!inverseParent) return after; // a zero-scale bone: its children cannot be placed anywhere but on it
  const local = new Float64Array(16);
  const bones = after.bones.slice();
  for (const c of children) {
    mat4.multiply(local, inverseParent, oldWorld.subarray(16 * c, 16 * c + 16));
    bones[c] = { ...bones[c], rest: matrixToTransform(local) };
  }
  return { bones };
}
