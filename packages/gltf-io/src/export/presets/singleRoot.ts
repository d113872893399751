// Engines build one skeleton per skin from its joints and want a single root joint above the rest (Unreal
// refuses a skin with two; Godot and Unity make up a root of their own otherwise). Where a skin's joints have
// several top joints, their common ancestor becomes a joint, or a new root bone is put above their trees.
import { mat4 } from 'gl-matrix';
import { edits, restWorldMatrices, type Bone, type RigDocument, type Skin } from '@bonework/skeleton';
import { commonRoot } from '../../skinRoot';

function topJoints(parents: readonly number[], joints: readonly number[]): number[] {
  const set = new Set(joints);
  return joints.filter((j) => {
    for (let p = parents[j]; p >= 0; p = parents[p]) if (set.has(p)) return false;
    return true;
  });
}

function treeRoot(parents: readonly number[], bone: number): number {
  let b = bone;
  while (parents[b] >= 0) b = parents[b];
  return b;
}

/** `doc` with a new root bone (identity rest, at index 0) above the trees of `below`. */
function addRootAbove(doc: RigDocument, name: string, below: ReadonlySet<number>): RigDocument {
  const bones: Bone[] = [
    { name, parent: -1, rest: { translation: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    ...doc.skeleton.bones.map((bone, i) =>
      bone.parent >= 0 ? { ...bone, parent: bone.parent + 1 } : below.has(i) ? { ...bone, parent: 0 } : bone,
    ),
  ];
  const moved = new Set([...below].map((i) => doc.skeleton.bones[i].name));
  const scenes = doc.scenes.map((scene) => {
    if (!scene.roots.some((r) => moved.has(r))) return scene;
    const roots: string[] = [];
    for (const r of scene.roots) {
      if (!moved.has(r)) roots.push(r);
      else if (!roots.includes(name)) roots.push(name);
    }
    return { ...scene, roots };
  });
  return { ...doc, skeleton: { bones }, scenes };
}

/** The inverse bind of a new joint `bone`, bound as the skin's other joints are (its first joint's bind space). */
function inverseBindFor(doc: RigDocument, skin: Skin, bone: number): Float32Array {
  const world = restWorldMatrices(doc.skeleton);
  const index = new Map(doc.skeleton.bones.map((b, i) => [b.name, i]));
  const first = index.get(skin.joints[0])!;
  const worldOf = (b: number) => world.subarray(16 * b, 16 * b + 16);
  const bindSpace = mat4.multiply(mat4.create(), worldOf(first), skin.inverseBindMatrices.subarray(0, 16));
  const inverse = mat4.invert(mat4.create(), worldOf(bone))!;
  return Float32Array.from(mat4.multiply(mat4.create(), inverse, bindSpace));
}

/** Every skin with one root joint; `rootName` names the bone added when the joints share no ancestor. */
export function singleRootPerSkin(doc: RigDocument, rootName: string, warn: (message: string) => void): RigDocument {
  let out = doc;
  out.skins.forEach((_, s) => {
    const skin = out.skins[s];
    const index = new Map(out.skeleton.bones.map((b, i) => [b.name, i]));
    let parents = out.skeleton.bones.map((b) => b.parent);
    const joints = skin.joints.map((j) => index.get(j)!);
    const tops = topJoints(parents, joints);
    if (tops.length <= 1) return;
    let root = commonRoot(parents, joints);
    const topNames = tops.map((t) => `"${out.skeleton.bones[t].name}"`).join(', ');
    if (root < 0) {
      const name = edits.uniqueBoneName(new Set(index.keys()), rootName);
      out = addRootAbove(out, name, new Set(tops.map((t) => treeRoot(parents, t))));
      parents = out.skeleton.bones.map((b) => b.parent);
      root = 0;
      warn(
        `skin "${skin.name}": its top joints ${topNames} are in separate trees; a root bone "${name}" was added above them`,
      );
    } else {
      warn(
        `skin "${skin.name}": its top joints ${topNames} had no joint above them; "${out.skeleton.bones[root].name}" became the root joint`,
      );
    }
    const rootBone = out.skeleton.bones[root].name;
    const ibm = new Float32Array(skin.inverseBindMatrices.length + 16);
    ibm.set(skin.inverseBindMatrices);
    ibm.set(inverseBindFor(out, skin, root), skin.inverseBindMatrices.length);
    const skins = [...out.skins];
    skins[s] = { ...skin, joints: [...skin.joints, rootBone], inverseBindMatrices: ibm, skeletonRoot: rootBone };
    out = { ...out, skins };
  });
  return out;
}
