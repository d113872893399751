// The bones a bind would add: shared by the renderer (what is drawn) and the editor (what a bind binds to),
// so that what the viewport shows as bones is what will deform the mesh.
import type { RigDocument } from '../document';

/**
 * Indices (skeleton order) of the bones that would deform a mesh but no skin lists yet: every bone that
 * carries no mesh and is neither a joint of any skin nor an ancestor of one (an armature or scene root
 * above the skeleton). On a rig never bound these are all the bones; after a bind, the bones added since.
 */
export function unboundBones(doc: RigDocument): number[] {
  const bones = doc.skeleton.bones;
  const index = new Map(bones.map((b, i) => [b.name, i]));
  const joints = new Set<number>();
  const ancestors = new Set<number>();
  for (const skin of doc.skins) {
    for (const joint of skin.joints) {
      const i = index.get(joint);
      if (i === undefined) continue;
      joints.add(i);
      for (let p = bones[i].parent; p >= 0 && !ancestors.has(p); p = bones[p].parent) ancestors.add(p);
    }
  }
  const carriers = new Set(doc.instances.map((instance) => index.get(instance.node)));
  const result: number[] = [];
  for (let i = 0; i < bones.length; i++) if (!carriers.has(i) && !joints.has(i) && !ancestors.has(i)) result.push(i);
  return result;
}
