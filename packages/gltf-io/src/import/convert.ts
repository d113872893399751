import type { Document, Node, Primitive as GltfPrimitive } from '@gltf-transform/core';
import {
  edits,
  type Clip,
  type Image,
  type Material,
  type MeshInstance,
  type RigDocument,
  type Scene,
  type Skin,
} from '@bonework/skeleton';
import type { GltfSource, SourceMapping } from '../source';
import { describeNodes, mapNodes, uniqueNames } from './nodes';
import { importMesh, type MeshMapping } from './meshes';
import { importAnimation } from './animations';
import { importSkin } from './skins';
import { ikChainsFromExtras } from '../ikExtras';
import { poseLibraryFromExtras } from '../poseExtras';
import { springChainsFromExtras } from '../springExtras';
import { importImage, importMaterial } from './materials';

export interface ImportResult {
  readonly document: RigDocument;
  readonly source: GltfSource;
  /** Things in the file the model does not carry (they are still written back on export), one line each. */
  readonly warnings: readonly string[];
}

export type { SourceMapping };

/** A glTF-Transform Document → the Bonework model, with the mapping export needs. */
export function convertDocument(
  gltf: Document,
  name: string,
): { document: RigDocument; mapping: SourceMapping; warnings: string[] } {
  const warnings: string[] = [];
  const warn = (message: string) => warnings.push(message);
  const root = gltf.getRoot();

  const nodes = root.listNodes();
  const { skeleton, nodeOfBone, boneOfNode } = mapNodes(describeNodes(nodes));
  const nodeIndex = indexMap(nodes);
  const boneName = (node: Node) => skeleton.bones[boneOfNode[nodeIndex.get(node)!]].name;

  const textures = root.listTextures();
  const textureIndex = indexMap(textures);
  const images: Image[] = textures.map(importImage);
  const gltfMaterials = root.listMaterials();
  const materialIndex = indexMap(gltfMaterials);
  const materials: Material[] = gltfMaterials.map((m) => importMaterial(m, textureIndex));

  const skinIndex = indexMap(root.listSkins());
  const skins: Skin[] = root.listSkins().map((skin, i) => importSkin(skin, i, boneName, warn));

  const meshIndex = indexMap(root.listMeshes());
  const meshContext = {
    materialIndex: (p: GltfPrimitive) => {
      const material = p.getMaterial();
      return material ? materialIndex.get(material)! : -1;
    },
    warn,
  };
  const meshMappings: MeshMapping[] = root.listMeshes().map((mesh, i) => importMesh(mesh, i, meshContext));

  const instances: MeshInstance[] = [];
  for (const bone of nodeOfBone) {
    const node = nodes[bone];
    const mesh = node.getMesh();
    if (!mesh) continue;
    const skin = node.getSkin();
    const weights = node.getWeights();
    instances.push({
      node: boneName(node),
      mesh: meshIndex.get(mesh)!,
      skin: skin ? skinIndex.get(skin)! : -1,
      morphWeights: weights.length > 0 ? [...weights] : null,
    });
  }

  const animations = root.listAnimations();
  const animationNames = animations.map((a) => a.getName());
  const clipNames = uniqueNames(animationNames, 'animation');
  const channelsOf: number[][] = [];
  const clips: Clip[] = animations.map((animation, i) => {
    const clip = importAnimation(animation, i, clipNames[i], { boneName, warn });
    channelsOf.push(clip.channels);
    return clip.clip;
  });

  const scenes: Scene[] = root.listScenes().map((scene) => ({
    name: scene.getName(),
    roots: scene.listChildren().map(boneName),
  }));
  const defaultScene = root.getDefaultScene();
  const scene = defaultScene ? root.listScenes().indexOf(defaultScene) : scenes.length > 0 ? 0 : -1;

  let document: RigDocument = {
    name,
    skeleton,
    skins,
    meshes: meshMappings.map((m) => m.mesh),
    instances,
    materials,
    images,
    clips,
    scenes,
    scene,
  };
  const ikChains = ikChainsFromExtras(root.getExtras(), document, warn);
  if (ikChains) document = { ...document, ikChains };
  // A file with 8 influences opens with the limit at 8, so that editing and export keep its second set.
  if (edits.influenceLimitOfMeshes(document) === 8) document = { ...document, influenceLimit: 8 };
  const poseLibrary = poseLibraryFromExtras(root.getExtras(), warn);
  if (poseLibrary) document = { ...document, poseLibrary };
  const springChains = springChainsFromExtras(root.getExtras(), document, warn);
  if (springChains) document = { ...document, springChains };
  const mapping: SourceMapping = {
    nodeOfBone,
    nodeNames: nodes.map((node) => node.getName()),
    primitiveOf: meshMappings.map((m) => m.primitiveOf),
    channelsOf,
    animationNames,
  };
  return { document, mapping, warnings };
}

function indexMap<T>(items: readonly T[]): Map<T, number> {
  const map = new Map<T, number>();
  items.forEach((item, index) => map.set(item, index));
  return map;
}
