// A direct reader from the checked glTF JSON and its buffers into the rig model, without building a
// glTF-Transform Document (which copies every accessor into a property graph and is slower than the whole
// three.js parse). The Document is built only when export asks for it. It runs after the preflight, which
// guarantees in-bounds accessors, valid references, and a hierarchy without cycles or second parents.
// Files with extensions that change how data is read take the glTF-Transform path instead (see canReadDirectly).
import { ImageUtils, MathUtils, FileUtils } from '@gltf-transform/core';
import type {
  Clip,
  Image,
  Interpolation,
  Material,
  Mesh,
  MeshInstance,
  MorphTarget,
  Primitive,
  RigDocument,
  Scene,
  Skin,
  SkinWeights,
  Track,
  TrackPath,
} from '@bonework/skeleton';
import { edits } from '@bonework/skeleton';
import { ikChainsFromExtras } from '../ikExtras';
import { poseLibraryFromExtras } from '../poseExtras';
import { springChainsFromExtras } from '../springExtras';
import { decodeDataUri, lookupResource, type ResourceLookup } from '../resources';
import { mapNodes, uniqueNames, type NodeDescription } from './nodes';
import { planKeyTimeRepairs, type KeyTimeRepairs } from './keyTimes';
import { identityMatrices, toTriangleList } from './shared';
import type { SourceMapping } from './convert';

type Json = { [key: string]: any };

/** Extensions that only add data the importer does not read; anything else takes the glTF-Transform path. */
const HARMLESS = /^KHR_(materials_\w+|lights_punctual|texture_transform|xmp_json_ld|node_visibility)$/;

export function canReadDirectly(json: Json): boolean {
  return (json.extensionsUsed ?? []).every((name: string) => HARMLESS.test(name));
}

const COMPONENT_SIZE: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const COMPONENTS: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
const NORMALIZE: Record<number, number> = { 5120: 127, 5121: 255, 5122: 32767, 5123: 65535, 5125: 4294967295 };
const PATHS = new Set(['translation', 'rotation', 'scale', 'weights']);
const INTERPOLATIONS = new Set(['STEP', 'LINEAR', 'CUBICSPLINE']);

export interface DirectResult {
  readonly document: RigDocument;
  readonly mapping: SourceMapping;
  readonly warnings: string[];
}

/** The checked file, ready for the per-asset readers below (each reads only the accessors it needs). */
export class DirectFile {
  readonly nodes: Json[];
  readonly reader: AccessorReader;
  private mapping: ReturnType<typeof mapNodes> | null = null;
  private repairs: KeyTimeRepairs<number> | null = null;

  constructor(
    readonly json: Json,
    bin: Uint8Array | null,
    readonly resources: ResourceLookup,
  ) {
    this.nodes = json.nodes ?? [];
    this.reader = new AccessorReader(json, buffersOf(json, bin, resources));
  }

  /** Every node as a bone, parents first (computed once). */
  skeleton(): ReturnType<typeof mapNodes> {
    this.mapping ??= mapNodes(this.nodes.map(describeNode(this.nodes)));
    return this.mapping;
  }

  /** Key times before 0 s or repeated, repaired for every animation (planned once; see keyTimes.ts). */
  keyTimeRepairs(): KeyTimeRepairs<number> {
    this.repairs ??= planKeyTimeRepairs(
      (this.json.animations ?? []).map((a: Json) => a.samplers.map((s: Json) => s.input as number)),
      (input) => this.reader.floats(input),
    );
    return this.repairs;
  }

  readonly boneName = (node: number): string => {
    const { skeleton, boneOfNode } = this.skeleton();
    return skeleton.bones[boneOfNode[node]].name;
  };

  image(index: number): Image {
    return readImage(this.json, this.json.images[index], this.reader, this.resources);
  }

  material(index: number): Material {
    const m = this.json.materials[index];
    const pbr = m.pbrMetallicRoughness ?? {};
    const texture = pbr.baseColorTexture ? this.json.textures[pbr.baseColorTexture.index].source : undefined;
    return {
      name: m.name ?? '',
      baseColorFactor: [...(pbr.baseColorFactor ?? [1, 1, 1, 1])] as Material['baseColorFactor'],
      baseColorTexture: texture ?? -1,
      doubleSided: m.doubleSided ?? false,
    };
  }

  skin(index: number, warn: (message: string) => void): Skin {
    const skin = this.json.skins[index];
    const joints: string[] = skin.joints.map(this.boneName);
    const ibm = skin.inverseBindMatrices;
    const valid = ibm !== undefined && this.json.accessors[ibm].count === joints.length;
    if (ibm !== undefined && !valid)
      warn(
        `skins[${index}]: ${this.json.accessors[ibm].count} inverse bind matrices for ${joints.length} joints; identity used`,
      );
    return {
      name: skin.name ?? '',
      joints,
      inverseBindMatrices: valid ? this.reader.floats(ibm) : identityMatrices(joints.length),
      skeletonRoot: skin.skeleton !== undefined ? this.boneName(skin.skeleton) : null,
    };
  }

  /** A mesh with its triangle primitives, and which glTF primitive each one is. */
  mesh(index: number, warn: (message: string) => void): { mesh: Mesh; primitiveOf: number[] } {
    const mesh = this.json.meshes[index];
    const primitives: Primitive[] = [];
    const primitiveOf: number[] = [];
    mesh.primitives.forEach((p: Json, k: number) => {
      const where = `meshes[${index}].primitives[${k}]`;
      const mode = p.mode ?? 4;
      if (mode < 4)
        return warn(`${where}: mode ${mode} (points or lines) is not editable; it is kept unchanged on export`);
      const a = p.attributes;
      if (a.POSITION === undefined) return warn(`${where}: no POSITION; it is kept unchanged on export`);
      if (a.JOINTS_2 !== undefined || a.WEIGHTS_2 !== undefined)
        warn(`${where}: more than 8 influences per vertex; only JOINTS_0/1 and WEIGHTS_0/1 are used`);
      primitives.push(this.primitive(p, mode));
      primitiveOf.push(k);
    });
    const targets = primitives.reduce((n, p) => Math.max(n, p.morphTargets.length), 0);
    const weights: number[] = mesh.weights ?? [];
    const morphWeights = Array.from({ length: targets }, (_, i) => weights[i] ?? 0);
    return { mesh: { name: mesh.name ?? '', primitives, morphWeights }, primitiveOf };
  }

  private primitive(p: Json, mode: number): Primitive {
    const reader = this.reader;
    const a = p.attributes;
    const vertexCount = this.json.accessors[a.POSITION].count;
    let indices = p.indices !== undefined ? reader.uint32(p.indices) : null;
    if (mode !== 4) indices = toTriangleList(indices, vertexCount, mode);
    return {
      vertexCount,
      positions: reader.floats(a.POSITION),
      normals: a.NORMAL !== undefined ? reader.floats(a.NORMAL) : null,
      uvs: a.TEXCOORD_0 !== undefined ? reader.floats(a.TEXCOORD_0) : null,
      indices,
      skin: skinWeights(reader, a, vertexCount),
      morphTargets: (p.targets ?? []).map((t: Json): MorphTarget => ({
        positions: t.POSITION !== undefined ? reader.floats(t.POSITION) : null,
        normals: t.NORMAL !== undefined ? reader.floats(t.NORMAL) : null,
      })),
      material: p.material ?? -1,
    };
  }

  /** Clip names: the file's, made unique (unnamed ones are `animation<i>`). */
  clipNames(): string[] {
    return uniqueNames(
      (this.json.animations ?? []).map((a: Json) => a.name ?? ''),
      'animation',
    );
  }

  /** An animation as a clip, and which of its channels became tracks. */
  clip(index: number, name: string, warn: (message: string) => void): { clip: Clip; channels: number[] } {
    const animation = this.json.animations[index];
    const tracks: Track[] = [];
    const channels: number[] = [];
    let duration = 0;
    animation.channels.forEach((channel: Json, c: number) => {
      const where = `animations[${index}].channels[${c}]`;
      const path = channel.target.path;
      const sampler = animation.samplers[channel.sampler];
      if (channel.target.node === undefined || !PATHS.has(path)) {
        return warn(
          `${where}: target "${path ?? 'none'}" is not a node transform or weights; kept unchanged on export`,
        );
      }
      const interpolation = sampler.interpolation ?? 'LINEAR';
      if (!INTERPOLATIONS.has(interpolation))
        return warn(`${where}: interpolation ${interpolation} is unknown; kept unchanged on export`);
      const times = this.keyTimeRepairs().times.get(sampler.input)?.slice() ?? this.reader.floats(sampler.input);
      if (times.length > 0) duration = Math.max(duration, times[times.length - 1]);
      channels.push(c);
      tracks.push({
        target: this.boneName(channel.target.node),
        path: path as TrackPath,
        interpolation: interpolation as Interpolation,
        times,
        values: this.reader.floats(sampler.output),
      });
    });
    return { clip: { name, duration, tracks }, channels };
  }
}

/** The whole file as the rig model, with the mapping export needs. */
export function readDirectly(
  json: Json,
  bin: Uint8Array | null,
  resources: ResourceLookup,
  name: string,
): DirectResult {
  const file = new DirectFile(json, bin, resources);
  const warnings: string[] = [];
  const warn = (message: string) => void warnings.push(message);
  const { skeleton, nodeOfBone } = file.skeleton();
  const indices = (key: string) => Array.from({ length: (json[key] ?? []).length }, (_, i) => i);

  const images = indices('images').map((i) => file.image(i));
  const materials = indices('materials').map((i) => file.material(i));
  const skins = indices('skins').map((i) => file.skin(i, warn));
  const meshMappings = indices('meshes').map((i) => file.mesh(i, warn));

  const instances: MeshInstance[] = [];
  for (const nodeIndex of nodeOfBone) {
    const node = file.nodes[nodeIndex];
    if (node.mesh === undefined) continue;
    instances.push({
      node: file.boneName(nodeIndex),
      mesh: node.mesh,
      skin: node.skin ?? -1,
      morphWeights: node.weights && node.weights.length > 0 ? [...node.weights] : null,
    });
  }

  const clipNames = file.clipNames();
  file.keyTimeRepairs().warnings.forEach(warn);
  const clipMappings = indices('animations').map((i) => file.clip(i, clipNames[i], warn));
  const scenes: Scene[] = (json.scenes ?? []).map((scene: Json) => ({
    name: scene.name ?? '',
    roots: (scene.nodes ?? []).map(file.boneName),
  }));
  const scene = json.scene ?? (scenes.length > 0 ? 0 : -1);
  let document: RigDocument = {
    name,
    skeleton,
    skins,
    meshes: meshMappings.map((m) => m.mesh),
    instances,
    materials,
    images,
    clips: clipMappings.map((c) => c.clip),
    scenes,
    scene,
  };
  const ikChains = ikChainsFromExtras(json.extras, document, warn);
  if (ikChains) document = { ...document, ikChains };
  // A file with 8 influences opens with the limit at 8, so that editing and export keep its second set.
  if (edits.influenceLimitOfMeshes(document) === 8) document = { ...document, influenceLimit: 8 };
  const poseLibrary = poseLibraryFromExtras(json.extras, warn);
  if (poseLibrary) document = { ...document, poseLibrary };
  const springChains = springChainsFromExtras(json.extras, document, warn);
  if (springChains) document = { ...document, springChains };
  const mapping: SourceMapping = {
    nodeOfBone,
    nodeNames: file.nodes.map((n) => n.name ?? ''),
    primitiveOf: meshMappings.map((m) => m.primitiveOf),
    channelsOf: clipMappings.map((c) => c.channels),
    animationNames: (json.animations ?? []).map((a: Json) => a.name ?? ''),
  };
  return { document, mapping, warnings };
}

/** glTF node JSON → what the skeleton needs; a matrix is decomposed as glTF-Transform does it. */
function describeNode(nodes: Json[]): (node: Json, index: number) => NodeDescription {
  const parentOf = new Array<number>(nodes.length).fill(-1);
  nodes.forEach((node, i) => (node.children ?? []).forEach((child: number) => (parentOf[child] = i)));
  return (node, i) => {
    const name = node.name ?? '';
    if (!node.matrix) {
      return {
        name,
        parent: parentOf[i],
        translation: node.translation ?? [0, 0, 0],
        rotation: node.rotation ?? [0, 0, 0, 1],
        scale: node.scale ?? [1, 1, 1],
      };
    }
    const translation: [number, number, number] = [0, 0, 0];
    const rotation: [number, number, number, number] = [0, 0, 0, 1];
    const scale: [number, number, number] = [1, 1, 1];
    MathUtils.decompose(node.matrix, translation, rotation, scale);
    return { name, parent: parentOf[i], translation, rotation, scale };
  };
}

function buffersOf(json: Json, bin: Uint8Array | null, resources: ResourceLookup): Uint8Array[] {
  return (json.buffers ?? []).map((buffer: Json) => {
    if (buffer.uri === undefined) return bin!;
    if (/^data:/i.test(buffer.uri)) return decodeDataUri(buffer.uri)!;
    return lookupResource(resources, buffer.uri)!;
  });
}

function readImage(json: Json, image: Json, reader: AccessorReader, resources: ResourceLookup): Image {
  let data: Uint8Array;
  if (image.bufferView !== undefined) {
    const view = json.bufferViews[image.bufferView];
    const offset = view.byteOffset ?? 0;
    data = reader.buffers[view.buffer].slice(offset, offset + view.byteLength);
  } else {
    data = /^data:/i.test(image.uri) ? decodeDataUri(image.uri)! : lookupResource(resources, image.uri)!;
  }
  const mimeType = image.mimeType ?? (image.uri ? ImageUtils.extensionToMimeType(FileUtils.extension(image.uri)) : '');
  return { name: image.name ?? '', mimeType, data };
}

function skinWeights(reader: AccessorReader, a: Json, vertexCount: number): SkinWeights | null {
  if (a.JOINTS_0 === undefined || a.WEIGHTS_0 === undefined) return null;
  // Four influences are the file's layout already: read straight into the model's arrays.
  if (a.JOINTS_1 === undefined || a.WEIGHTS_1 === undefined) {
    return { influences: 4, joints: reader.uint16(a.JOINTS_0), weights: reader.floats(a.WEIGHTS_0) };
  }
  const joints = new Uint16Array(vertexCount * 8);
  const weights = new Float32Array(vertexCount * 8);
  [
    [a.JOINTS_0, a.WEIGHTS_0],
    [a.JOINTS_1, a.WEIGHTS_1],
  ].forEach(([j, w], set) => {
    const js = reader.uint16(j);
    const ws = reader.floats(w);
    for (let v = 0; v < vertexCount; v++) {
      for (let k = 0; k < 4; k++) {
        joints[v * 8 + set * 4 + k] = js[v * 4 + k];
        weights[v * 8 + set * 4 + k] = ws[v * 4 + k];
      }
    }
  });
  return { influences: 8, joints, weights };
}

/** Reads accessors (strided, normalized, sparse) into fresh typed arrays. */
export class AccessorReader {
  constructor(
    private readonly json: Json,
    readonly buffers: Uint8Array[],
  ) {}

  floats(index: number): Float32Array {
    const accessor = this.json.accessors[index];
    const out = new Float32Array(accessor.count * COMPONENTS[accessor.type]);
    this.read(accessor, out);
    if (accessor.normalized && accessor.componentType !== 5126) {
      const scale = 1 / NORMALIZE[accessor.componentType];
      for (let i = 0; i < out.length; i++) out[i] = Math.max(out[i] * scale, -1);
    }
    return out;
  }

  uint32(index: number): Uint32Array {
    const accessor = this.json.accessors[index];
    const out = new Uint32Array(accessor.count * COMPONENTS[accessor.type]);
    this.read(accessor, out);
    return out;
  }

  /** Joint indices (unsigned bytes or shorts, the preflight checked). */
  uint16(index: number): Uint16Array {
    const accessor = this.json.accessors[index];
    const out = new Uint16Array(accessor.count * COMPONENTS[accessor.type]);
    this.read(accessor, out);
    return out;
  }

  private read(accessor: Json, out: Float32Array | Uint32Array | Uint16Array): void {
    const n = COMPONENTS[accessor.type];
    const type = accessor.componentType;
    if (accessor.bufferView !== undefined) {
      const view = this.json.bufferViews[accessor.bufferView];
      const bytes = this.buffers[view.buffer];
      const size = COMPONENT_SIZE[type];
      const stride = view.byteStride ?? size * n;
      const start = bytes.byteOffset + (view.byteOffset ?? 0) + (accessor.byteOffset ?? 0);
      if (stride === size * n && start % size === 0) {
        out.set(typedView(type, bytes.buffer, start, accessor.count * n));
      } else {
        const data = new DataView(bytes.buffer);
        for (let i = 0; i < accessor.count; i++) {
          for (let k = 0; k < n; k++) out[i * n + k] = component(data, type, start + i * stride + k * size);
        }
      }
    }
    const sparse = accessor.sparse;
    if (sparse) {
      const indices = this.plain(sparse.indices, sparse.indices.componentType, sparse.count);
      const values = this.plain(sparse.values, type, sparse.count * n);
      for (let i = 0; i < sparse.count; i++) for (let k = 0; k < n; k++) out[indices[i] * n + k] = values[i * n + k];
    }
  }

  /** Tightly packed sparse indices or values. */
  private plain(part: Json, type: number, length: number): ArrayLike<number> {
    const view = this.json.bufferViews[part.bufferView];
    const bytes = this.buffers[view.buffer];
    const start = bytes.byteOffset + (view.byteOffset ?? 0) + (part.byteOffset ?? 0);
    if (start % COMPONENT_SIZE[type] === 0) return typedView(type, bytes.buffer, start, length);
    const data = new DataView(bytes.buffer);
    return Array.from({ length }, (_, i) => component(data, type, start + i * COMPONENT_SIZE[type]));
  }
}

function typedView(type: number, buffer: ArrayBufferLike, offset: number, length: number): ArrayLike<number> {
  switch (type) {
    case 5120:
      return new Int8Array(buffer, offset, length);
    case 5121:
      return new Uint8Array(buffer, offset, length);
    case 5122:
      return new Int16Array(buffer, offset, length);
    case 5123:
      return new Uint16Array(buffer, offset, length);
    case 5125:
      return new Uint32Array(buffer, offset, length);
    default:
      return new Float32Array(buffer, offset, length);
  }
}

function component(data: DataView, type: number, offset: number): number {
  switch (type) {
    case 5120:
      return data.getInt8(offset);
    case 5121:
      return data.getUint8(offset);
    case 5122:
      return data.getInt16(offset, true);
    case 5123:
      return data.getUint16(offset, true);
    case 5125:
      return data.getUint32(offset, true);
    default:
      return data.getFloat32(offset, true);
  }
}
