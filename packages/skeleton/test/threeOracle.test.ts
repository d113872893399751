// The whole chain (clip sampling, world matrices, skin matrices, LBS) against three.js as an oracle,
// on real models. The RigDocument is built straight from three.js's parsed scene, so this test
// depends on neither gltf-io nor our own glTF reading: both sides start from the same numbers.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import {
  createSkeleton,
  RigRuntime,
  type BoneSpec,
  type Primitive,
  type RigDocument,
  type Track,
  type TrackPath,
} from '../src/index';

const ASSETS = resolve(import.meta.dirname, '../../..', '../shared/assets/gltf');

/** GLTFLoader cannot decode images in Node: drop the textures from the GLB's JSON chunk. */
function withoutTextures(glb: Uint8Array): ArrayBuffer {
  const jsonLength = new DataView(glb.buffer, glb.byteOffset).getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength)));
  delete json.images;
  delete json.textures;
  for (const m of json.materials ?? []) {
    for (const key of ['normalTexture', 'occlusionTexture', 'emissiveTexture']) delete m[key];
    delete m.pbrMetallicRoughness?.baseColorTexture;
    delete m.pbrMetallicRoughness?.metallicRoughnessTexture;
  }
  const text = JSON.stringify(json);
  const chunk = new TextEncoder().encode(text.padEnd(Math.ceil(text.length / 4) * 4, ' '));
  const bin = glb.subarray(20 + jsonLength);
  const out = new Uint8Array(20 + chunk.length + bin.length);
  const view = new DataView(out.buffer);
  out.set(glb.subarray(0, 12));
  view.setUint32(8, out.length, true);
  view.setUint32(12, chunk.length, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(chunk, 20);
  out.set(bin, 20 + chunk.length);
  return out.buffer;
}

const PATHS: Record<string, TrackPath> = { position: 'translation', quaternion: 'rotation', scale: 'scale' };

/** Every three.js object becomes a bone (named by uuid, unique), every SkinnedMesh an instance. */
function documentFromThree(
  scene: THREE.Object3D,
  clip: THREE.AnimationClip,
): { doc: RigDocument; meshes: THREE.SkinnedMesh[] } {
  const specs: BoneSpec[] = [];
  scene.traverse((o) =>
    specs.push({
      name: o.uuid,
      parent: o === scene ? null : o.parent!.uuid,
      rest: {
        translation: o.position.toArray(),
        rotation: o.quaternion.toArray(),
        scale: o.scale.toArray(),
      },
    }),
  );
  const meshes: THREE.SkinnedMesh[] = [];
  scene.traverse((o) => (o as THREE.SkinnedMesh).isSkinnedMesh && meshes.push(o as THREE.SkinnedMesh));
  const primitive = (mesh: THREE.SkinnedMesh): Primitive => {
    const a = mesh.geometry.attributes;
    const count = a.position.count;
    const read = (attr: THREE.BufferAttribute | THREE.InterleavedBufferAttribute, n: number) => {
      const out = new Float32Array(n * count);
      for (let i = 0; i < count; i++) for (let c = 0; c < n; c++) out[n * i + c] = attr.getComponent(i, c);
      return out;
    };
    return {
      vertexCount: count,
      positions: read(a.position, 3),
      normals: null,
      uvs: null,
      indices: null,
      skin: { influences: 4, joints: Uint16Array.from(read(a.skinIndex, 4)), weights: read(a.skinWeight, 4) },
      morphTargets: [],
      material: -1,
    };
  };
  const tracks: Track[] = clip.tracks.map((t) => {
    const { nodeName, propertyName } = THREE.PropertyBinding.parseTrackName(t.name);
    const node = THREE.PropertyBinding.findNode(scene, nodeName) as THREE.Object3D;
    return { target: node.uuid, path: PATHS[propertyName], interpolation: 'LINEAR', times: t.times, values: t.values };
  });
  const doc: RigDocument = {
    name: 'oracle',
    skeleton: createSkeleton(specs),
    skins: meshes.map((m) => {
      const inverseBindMatrices = new Float32Array(16 * m.skeleton.bones.length);
      m.skeleton.boneInverses.forEach((ibm, j) => ibm.toArray(inverseBindMatrices, 16 * j));
      return { name: m.uuid, joints: m.skeleton.bones.map((b) => b.uuid), inverseBindMatrices, skeletonRoot: null };
    }),
    meshes: meshes.map((m) => ({ name: m.name, primitives: [primitive(m)], morphWeights: [] })),
    instances: meshes.map((m, i) => ({ node: m.uuid, mesh: i, skin: i, morphWeights: null })),
    materials: [],
    images: [],
    clips: [{ name: clip.name, duration: clip.duration, tracks }],
    scenes: [{ name: 'scene', roots: [scene.uuid] }],
    scene: 0,
  };
  return { doc, meshes };
}

describe('CPU skinning matches three.js on real models', () => {
  for (const model of ['CesiumMan', 'Fox', 'BrainStem']) {
    const file = resolve(ASSETS, model, 'glTF-Binary', `${model}.glb`);
    it(`${model}: every posed vertex within 1e-5 of the model size`, async () => {
      const gltf = await new GLTFLoader().parseAsync(withoutTextures(new Uint8Array(readFileSync(file))), '');
      const clip = gltf.animations[0];
      const { doc, meshes } = documentFromThree(gltf.scene, clip);
      const runtime = new RigRuntime(doc);
      const mixer = new THREE.AnimationMixer(gltf.scene);
      mixer.clipAction(clip).play();
      const v = new THREE.Vector3();
      for (const time of [0.3, clip.duration * 0.61]) {
        mixer.setTime(time);
        gltf.scene.updateMatrixWorld(true);
        runtime.evaluate(0, time);
        let error = 0;
        let extent = 0;
        let moved = 0;
        meshes.forEach((mesh, i) => {
          const primitive = doc.meshes[i].primitives[0];
          const out = new Float32Array(3 * primitive.vertexCount);
          runtime.skinPrimitive(i, 0, out, null);
          for (let q = 0; q < primitive.vertexCount; q++) {
            mesh.getVertexPosition(q, v).applyMatrix4(mesh.matrixWorld);
            error = Math.max(
              error,
              Math.abs(v.x - out[3 * q]),
              Math.abs(v.y - out[3 * q + 1]),
              Math.abs(v.z - out[3 * q + 2]),
            );
            extent = Math.max(extent, Math.abs(v.x), Math.abs(v.y), Math.abs(v.z));
            moved = Math.max(moved, Math.abs(out[3 * q] - primitive.positions[3 * q]));
          }
        });
        expect(moved / extent).toBeGreaterThan(1e-3); // the pose really deforms the mesh
        expect(error / extent).toBeLessThan(1e-5);
      }
    });
  }
});
