// Bring the meshes of another document (a second file: a jacket, a helmet, a finer body) into this one,
// unbound, where they stood in their own file, so that they can be bound or take weights by transfer.
import type { MeshInstance, RigDocument } from '../document';
import type { Material, Mesh } from '../mesh/mesh.types';
import { addBone } from '../rig/skeleton';
import { uniqueBoneName } from './applyTemplate';
import { EditError } from './editError';
import { restShape } from './restShape';
import { withSceneRoot } from './shared';

/**
 * Each mesh instance of `other` becomes a rigid mesh on a new root node (named after its node, numbered
 * when taken) with its rest shape baked into world space (restShape), so the node is the identity and the
 * other file's hierarchy and skins are not needed. Materials and images come along. Returns the document
 * and the indices of the new instances.
 */
export function addMeshes(doc: RigDocument, other: RigDocument): { doc: RigDocument; instances: number[] } {
  const instances = other.instances.flatMap((inst, i) =>
    (other.meshes[inst.mesh]?.primitives.length ?? 0) ? [i] : [],
  );
  if (instances.length === 0) throw new EditError('no-mesh', `"${other.name}" has no mesh to add`);
  const materialBase = doc.materials.length,
    imageBase = doc.images.length;
  const materials = other.materials.map((m): Material => ({
    ...m,
    baseColorTexture: m.baseColorTexture >= 0 ? m.baseColorTexture + imageBase : -1,
  }));
  const taken = new Set(doc.skeleton.bones.map((b) => b.name));
  let skeleton = doc.skeleton;
  const meshes: Mesh[] = [];
  const added: MeshInstance[] = [];
  const roots: string[] = [];
  for (const i of instances) {
    const inst = other.instances[i];
    const mesh = other.meshes[inst.mesh];
    const primitives = restShape(other, i).map((p) => ({
      ...p,
      skin: null,
      material: p.material >= 0 ? p.material + materialBase : -1,
    }));
    const node = uniqueBoneName(taken, inst.node || mesh.name || 'Mesh');
    taken.add(node);
    skeleton = addBone(skeleton, { name: node, parent: null });
    roots.push(node);
    added.push({ node, mesh: doc.meshes.length + meshes.length, skin: -1, morphWeights: inst.morphWeights });
    meshes.push({ ...mesh, primitives });
  }
  let result: RigDocument = {
    ...doc,
    skeleton,
    meshes: [...doc.meshes, ...meshes],
    instances: [...doc.instances, ...added],
    materials: [...doc.materials, ...materials],
    images: [...doc.images, ...other.images],
  };
  for (const root of roots) result = withSceneRoot(result, root);
  return { doc: result, instances: added.map((_, k) => doc.instances.length + k) };
}
