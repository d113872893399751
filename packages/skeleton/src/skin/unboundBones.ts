// The bones a bind would add: shared by the renderer (what is drawn) and the editor (what a bind binds to),
// so that what the viewport shows as bones is what will deform the mesh.
import type { RigDocument } from '../document';

/**
 * Indices (skeleton order) of the bones that would deform a mesh but no skin lists yet: every bone that
 * carries no mesh, is neither a joint of any skin nor an ancestor of one (an armature or scene root above
 * the skeleton), and is not a plain transform node above a mesh (CesiumMan's `Z_UP` → `Armature` over
 * its mesh: a chain from a root down to meshes with no bone hanging off it). On a rig never bound these
 * are all the bones the user made; after a bind, the bones added since.
 */
export function unboundBones(doc: RigDocument): number[] {
  const bones = doc.skeleton.bones;
  const n = bones.length;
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
  const carrier = new Uint8Array(n);
  for (const instance of doc.instances) {
    const i = index.get(instance.node);
    if (i !== undefined) carrier[i] = 1;
  }
  // Bottom-up (children come after parents): does a subtree hold a mesh, and does it hold a bone, i.e. a
  // node that is no mesh carrier and has no mesh below it?
  const meshBelow = new Uint8Array(n);
  const boneBelow = new Uint8Array(n);
  for (let i = n - 1; i >= 0; i--) {
    const p = bones[i].parent;
    if (p < 0) continue;
    if (carrier[i] || meshBelow[i]) meshBelow[p] = 1;
    if (boneBelow[i] || (!carrier[i] && !meshBelow[i])) boneBelow[p] = 1;
  }
  // Top-down: a transform node hangs from a root or from another transform node.
  const transformNode = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    const p = bones[i].parent;
    transformNode[i] = !carrier[i] && meshBelow[i] && !boneBelow[i] && (p < 0 || transformNode[p]) ? 1 : 0;
  }
  const result: number[] = [];
  for (let i = 0; i < n; i++)
    if (!carrier[i] && !joints.has(i) && !ancestors.has(i) && !transformNode[i]) result.push(i);
  return result;
}
