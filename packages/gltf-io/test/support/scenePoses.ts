// Our runtime's world positions of every mesh of a file's default scene, keyed as other clients' results are:
// by glTF node and primitive index. The Babylon.js oracle test and the Blender interop bench compare with it.
import { RigRuntime, type RigDocument } from '@bonework/skeleton';
import { importGltf } from '../../src/index';

/** World positions of every mesh instance of the default scene, by glTF node and primitive. */
export async function loadInBonework(bytes: Uint8Array, adapt: (document: RigDocument) => RigDocument = (d) => d) {
  const imported = await importGltf(bytes);
  const { source } = imported;
  const document = adapt(imported.document);
  const runtime = new RigRuntime(document);
  const bones = document.skeleton.bones;
  const boneIndex = new Map(bones.map((bone, i) => [bone.name, i]));
  const scene = document.scenes[document.scene] ?? document.scenes[0];
  const roots = new Set((scene?.roots ?? []).map((name) => boneIndex.get(name)));
  const inScene = (bone: number): boolean => {
    let b = bone;
    while (bones[b].parent >= 0) b = bones[b].parent;
    return !scene || roots.has(b);
  };
  return {
    clips: document.clips,
    pose(clip: number | null, time: number): Map<string, Float32Array> {
      runtime.evaluate(clip, time);
      const out = new Map<string, Float32Array>();
      document.instances.forEach((instance, i) => {
        const bone = boneIndex.get(instance.node)!;
        if (!inScene(bone)) return;
        document.meshes[instance.mesh].primitives.forEach((primitive, p) => {
          const positions = new Float32Array(primitive.vertexCount * 3);
          runtime.skinPrimitive(i, p, positions, null);
          out.set(`${source.nodeOfBone[bone]}/${source.primitiveOf[instance.mesh][p]}`, positions);
        });
      });
      return out;
    },
  };
}
