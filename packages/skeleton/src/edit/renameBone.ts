// Rename a bone everywhere the document names it: skeleton, skin joints and roots, mesh nodes, clip targets, scenes,
// IK chains, spring chains and saved poses.
import type { RigDocument } from '../document';
import { renameBone as renameInSkeleton } from '../rig/skeleton';
import { renamePoseLibraryBones } from '../pose/library';
import { renameInIkChains } from './ikChains';
import { renameSpringChainBones } from './springChains';

/** Throws SkeletonError for an unknown bone or a name that is taken; the same document when `from === to`. */
export function renameBone(doc: RigDocument, from: string, to: string): RigDocument {
  if (from === to) return doc;
  const skeleton = renameInSkeleton(doc.skeleton, from, to);
  const rename = (name: string) => (name === from ? to : name);
  return {
    ...doc,
    skeleton,
    skins: doc.skins.map((skin) =>
      skin.joints.includes(from) || skin.skeletonRoot === from
        ? { ...skin, joints: skin.joints.map(rename), skeletonRoot: skin.skeletonRoot && rename(skin.skeletonRoot) }
        : skin,
    ),
    instances: doc.instances.map((inst) => (inst.node === from ? { ...inst, node: to } : inst)),
    clips: doc.clips.map((clip) =>
      clip.tracks.some((t) => t.target === from)
        ? { ...clip, tracks: clip.tracks.map((t) => (t.target === from ? { ...t, target: to } : t)) }
        : clip,
    ),
    scenes: doc.scenes.map((scene) =>
      scene.roots.includes(from) ? { ...scene, roots: scene.roots.map(rename) } : scene,
    ),
    ...(doc.ikChains ? { ikChains: renameInIkChains(doc.ikChains, from, to) } : {}),
    ...(doc.poseLibrary ? { poseLibrary: renamePoseLibraryBones(doc.poseLibrary, rename) } : {}),
    ...(doc.springChains ? { springChains: renameSpringChainBones(doc.springChains, rename) } : {}),
  };
}
