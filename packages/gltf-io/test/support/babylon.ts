// Babylon.js as a client of its own in the tests: a GLB loaded by Babylon's glTF loader in a NullEngine, posed
// by its animation groups, its CPU-skinned world positions (8 influences too) by glTF node and primitive.
import {
  LoadAssetContainerAsync,
  Logger,
  NullEngine,
  Scene,
  Vector3,
  type AbstractMesh,
  type Node as BabylonNode,
  type TransformNode,
} from '@babylonjs/core';
import '@babylonjs/loaders/glTF/index.js';

Logger.LogLevels = Logger.ErrorLogLevel;

/** "/nodes/3" → 3 from the JSON pointers Babylon's loader records on what it creates. */
function pointerIndex(node: BabylonNode, pattern: RegExp): number | undefined {
  const pointers = (node as { _internalMetadata?: { gltf?: { pointers?: string[] } } })._internalMetadata?.gltf
    ?.pointers;
  for (const pointer of pointers ?? []) {
    const match = pattern.exec(pointer);
    if (match) return Number(match[1]);
  }
  return undefined;
}

/**
 * The glTF node of a Babylon mesh: itself or the first ancestor that a node became. A skinned mesh is created
 * apart from its node (placed beside the skeleton root); `skinNodes` maps it to the node's own TransformNode.
 */
function gltfNodeOf(mesh: AbstractMesh, skinNodes: ReadonlyMap<BabylonNode, BabylonNode>): number | undefined {
  for (let node: BabylonNode | null = mesh; node; node = node.parent) {
    const index = pointerIndex(skinNodes.get(node) ?? node, /^\/nodes\/(\d+)$/);
    if (index !== undefined) return index;
  }
  return undefined;
}

export async function loadInBabylon(bytes: Uint8Array) {
  const scene = new Scene(new NullEngine());
  // glTF is right-handed: no handedness flip under the loader's root, so world positions compare as they are.
  scene.useRightHandedSystem = true;
  const skinNodes = new Map<BabylonNode, BabylonNode>();
  const container = await LoadAssetContainerAsync(bytes, scene, {
    pluginExtension: '.glb',
    pluginOptions: { gltf: { onSkinLoaded: (node, skinnedNode) => void skinNodes.set(skinnedNode, node) } },
  });
  container.addAllToScene();
  const nodes = [...scene.transformNodes, ...scene.meshes] as TransformNode[];
  const depth = (node: BabylonNode) => {
    let d = 0;
    for (let p = node.parent; p; p = p.parent) d++;
    return d;
  };
  nodes.sort((a, b) => depth(a) - depth(b));
  // Babylon leaves a stopped group's values where they were: every sample starts again from the file's rest.
  const rest = nodes.map((node) => ({
    node,
    position: node.position.clone(),
    rotation: node.rotationQuaternion?.clone() ?? null,
    scaling: node.scaling.clone(),
  }));
  const targets = scene.morphTargetManagers.flatMap((manager) =>
    Array.from({ length: manager.numTargets }, (_, i) => manager.getTarget(i)),
  );
  const influences = targets.map((target) => target.influence);
  const drawn = scene.meshes.filter((mesh) => mesh.getTotalVertices() > 0);
  return {
    clips: container.animationGroups,
    /** World positions of every drawn mesh at `time` of group `clip`, by glTF node and primitive. */
    pose(clip: number | null, time: number): Map<string, Float32Array> {
      for (const r of rest) {
        r.node.position.copyFrom(r.position);
        if (r.rotation) r.node.rotationQuaternion!.copyFrom(r.rotation);
        r.node.scaling.copyFrom(r.scaling);
      }
      targets.forEach((target, i) => (target.influence = influences[i]));
      for (const group of container.animationGroups) group.stop();
      if (clip !== null) {
        const group = container.animationGroups[clip];
        group.start(false);
        group.pause();
        group.goToFrame(time * 60); // the loader keys glTF seconds at 60 frames per second
      }
      for (const node of nodes) node.computeWorldMatrix(true);
      for (const skeleton of scene.skeletons) skeleton.prepare(true);
      const out = new Map<string, Float32Array>();
      for (const mesh of drawn) {
        const local = mesh.getPositionData(true, true)!;
        const world = mesh.getWorldMatrix();
        const positions = new Float32Array(local.length);
        const v = new Vector3();
        for (let i = 0; i < local.length; i += 3) {
          Vector3.TransformCoordinatesFromFloatsToRef(local[i], local[i + 1], local[i + 2], world, v);
          positions.set([v.x, v.y, v.z], i);
        }
        const primitive = pointerIndex(mesh, /^\/meshes\/\d+\/primitives\/(\d+)$/) ?? 0;
        out.set(`${gltfNodeOf(mesh, skinNodes)}/${primitive}`, positions);
      }
      return out;
    },
    dispose: () => scene.getEngine().dispose(),
  };
}
