// three.js as the test oracle: GLTFLoader.parse in Node, AnimationMixer, SkinnedMesh.getVertexPosition.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import {
  AnimationMixer,
  LoopOnce,
  Matrix4,
  Quaternion,
  Vector3,
  type AnimationClip,
  type Object3D,
  type SkinnedMesh,
} from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';

export interface ThreeModel {
  readonly gltf: GLTF;
  /** Puts every object back to the transform (and morph weights) it was loaded with. */
  resetToRest(): void;
  /** glTF node index of an object, from the loader's associations. */
  nodeIndex(object: Object3D): number | undefined;
  primitiveIndex(object: Object3D): number | undefined;
}

/**
 * Loads a .glb or .gltf with three.js. Images are stripped from a copy of the JSON (three's texture loaders
 * need a DOM), and every buffer becomes a data: URI so that nothing is read through a file loader.
 */
export async function loadThree(path: string): Promise<ThreeModel> {
  return loadParsed(readAsJson(path));
}

/** The same, from GLB bytes in memory. */
export async function loadThreeBytes(glb: Uint8Array): Promise<ThreeModel> {
  return loadParsed(glbAsJson(glb));
}

async function loadParsed({ json, buffers }: { json: any; buffers: Uint8Array[] }): Promise<ThreeModel> {
  delete json.images;
  delete json.textures;
  delete json.samplers;
  for (const material of json.materials ?? []) stripTextures(material);
  const loader = new GLTFLoader();
  // Node has no ProgressEvent, which three's FileLoader needs for data: URIs: hand three one GLB instead.
  const gltf = await loader.parseAsync(toGlb(json, buffers), '');
  const associations = gltf.parser.associations as Map<Object3D, { nodes?: number; primitives?: number }>;
  const rest = new Map<Object3D, { p: Vector3; q: Quaternion; s: Vector3; w: number[] | undefined }>();
  gltf.scene.traverse((o) => {
    const w = (o as SkinnedMesh).morphTargetInfluences;
    rest.set(o, { p: o.position.clone(), q: o.quaternion.clone(), s: o.scale.clone(), w: w ? [...w] : undefined });
  });
  return {
    gltf,
    resetToRest: () => {
      for (const [o, r] of rest) {
        o.position.copy(r.p);
        o.quaternion.copy(r.q);
        o.scale.copy(r.s);
        if (r.w) (o as SkinnedMesh).morphTargetInfluences!.splice(0, r.w.length, ...r.w);
      }
    },
    nodeIndex: (object) => associations.get(object)?.nodes,
    primitiveIndex: (object) => associations.get(object)?.primitives,
  };
}

function readAsJson(path: string): { json: any; buffers: Uint8Array[] } {
  const bytes = new Uint8Array(readFileSync(path));
  if (path.endsWith('.gltf')) {
    const json = JSON.parse(new TextDecoder().decode(bytes));
    const buffers = (json.buffers ?? []).map((b: { uri: string }) =>
      b.uri.startsWith('data:')
        ? new Uint8Array(Buffer.from(b.uri.slice(b.uri.indexOf(',') + 1), 'base64'))
        : new Uint8Array(readFileSync(join(dirname(path), decodeURIComponent(b.uri)))),
    );
    return { json, buffers };
  }
  return glbAsJson(bytes);
}

function glbAsJson(bytes: Uint8Array): { json: any; buffers: Uint8Array[] } {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const binStart = 20 + jsonLength;
  const bin =
    binStart + 8 <= bytes.length
      ? bytes.subarray(binStart + 8, binStart + 8 + view.getUint32(binStart, true))
      : new Uint8Array();
  return { json, buffers: [bin] };
}

/** One GLB from JSON and its buffers: the buffers are concatenated (8-byte aligned) into the BIN chunk. */
function toGlb(json: any, buffers: Uint8Array[]): ArrayBuffer {
  const offsets: number[] = [];
  let length = 0;
  for (const buffer of buffers) {
    offsets.push(length);
    length += Math.ceil(buffer.length / 8) * 8;
  }
  const bin = new Uint8Array(length);
  buffers.forEach((buffer, i) => bin.set(buffer, offsets[i]));
  for (const view of json.bufferViews ?? []) {
    view.byteOffset = (view.byteOffset ?? 0) + offsets[view.buffer];
    view.buffer = 0;
  }
  json.buffers = buffers.length > 0 ? [{ byteLength: bin.length }] : [];
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = Math.ceil(text.length / 4) * 4;
  const total = 12 + 8 + jsonLength + (bin.length > 0 ? 8 + bin.length : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.fill(0x20, 20, 20 + jsonLength);
  out.set(text, 20);
  if (bin.length > 0) {
    view.setUint32(20 + jsonLength, bin.length, true);
    view.setUint32(24 + jsonLength, 0x004e4942, true);
    out.set(bin, 28 + jsonLength);
  }
  return out.buffer;
}

function stripTextures(value: any): void {
  if (!value || typeof value !== 'object') return;
  for (const key of Object.keys(value)) {
    if (/Texture$/.test(key)) delete value[key];
    else stripTextures(value[key]);
  }
}

export interface ThreePrimitive {
  readonly node: number;
  readonly primitive: number;
  readonly positions: Float32Array;
}

/**
 * World-space skinned positions of every skinned mesh of the loaded scene, for `clip` at `time`
 * (played once and clamped, so the clip's end holds its last key), sorted by node then primitive.
 */
export function threePose(model: ThreeModel, clip: AnimationClip | null, time: number): ThreePrimitive[] {
  const scene = model.gltf.scene;
  model.resetToRest();
  const mixer = new AnimationMixer(scene);
  if (clip) {
    const action = mixer.clipAction(clip);
    action.setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  mixer.setTime(time);
  scene.updateMatrixWorld(true);
  const result: ThreePrimitive[] = [];
  const vertex = new Vector3();
  scene.traverse((object) => {
    const mesh = object as SkinnedMesh;
    if (!mesh.isSkinnedMesh) return;
    const primitive = model.primitiveIndex(mesh) ?? 0;
    const node = model.nodeIndex(mesh) ?? model.nodeIndex(mesh.parent!);
    const count = mesh.geometry.attributes.position.count;
    const positions = new Float32Array(count * 3);
    for (let i = 0; i < count; i++) {
      mesh.getVertexPosition(i, vertex).applyMatrix4(mesh.matrixWorld);
      positions.set([vertex.x, vertex.y, vertex.z], i * 3);
    }
    result.push({ node: node!, primitive, positions });
  });
  mixer.stopAllAction();
  mixer.uncacheRoot(scene);
  return result.sort((a, b) => a.node - b.node || a.primitive - b.primitive);
}

/** three's bind matrix of every skinned mesh: r187 binds with identity, as the glTF spec says. */
export function bindMatrices(model: ThreeModel): Matrix4[] {
  const matrices: Matrix4[] = [];
  model.gltf.scene.traverse((object) => {
    if ((object as SkinnedMesh).isSkinnedMesh) matrices.push((object as SkinnedMesh).bindMatrix.clone());
  });
  return matrices;
}
