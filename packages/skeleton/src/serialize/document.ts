// A RigDocument as it comes back from storage (IndexedDB keeps it by structured clone, typed arrays included):
// checked before anything trusts it, with a SerializeError naming the first field that is wrong, e.g.
// `rig.skeleton.bones[1].parent: expected an integer in -1..0, got number 5`.
// The check is structural, what the editor, the renderer and the exporter rely on: every member has its type,
// every typed array the length its counts give, every index and name points at something that exists. Values
// (a NaN position, weights that do not sum to 1) are left to the tools that repair them, so that no document the
// app itself wrote is refused.
import { INTERPOLATIONS, PATHS } from '../animation/clip';
import type { Clip, Track } from '../animation/clip.types';
import type { MeshInstance, RigDocument, Scene } from '../document';
import type { Image, Material, Mesh, MorphTarget, Primitive, SkinWeights } from '../mesh/mesh.types';
import type { Bone } from '../rig/skeleton.types';
import type { Transform } from '../rig/transform';
import type { Skin } from '../skin/skin.types';
import { readIkChains } from './ikChains';
import { readPoseLibrary } from './poseLibrary';
import { readSpringChains } from './springChains';
import {
  at,
  fail,
  member,
  readArray,
  readInteger,
  readNullableString,
  readNumber,
  readObject,
  readOneOf,
  readString,
  type JsonObject,
} from './json';

type TypedArrayClass =
  Float32ArrayConstructor | Uint32ArrayConstructor | Uint16ArrayConstructor | Uint8ArrayConstructor;

function readTyped<C extends TypedArrayClass>(value: unknown, path: string, type: C, length?: number): InstanceType<C> {
  if (!(value instanceof type)) fail(path, `expected a ${type.name}`);
  const array = value as InstanceType<C>;
  if (length !== undefined && array.length !== length) fail(path, `expected ${length} values, got ${array.length}`);
  return array;
}

const readNullableTyped = <C extends TypedArrayClass>(value: unknown, path: string, type: C, length?: number) =>
  value === null ? null : readTyped(value, path, type, length);

/** `count` numbers (NaN and infinities included: a value is not what this checks). */
function readVector(value: unknown, path: string, count?: number): number[] {
  const array = readArray(value, path);
  if (count !== undefined && array.length !== count) fail(path, `expected ${count} numbers, got ${array.length}`);
  array.forEach((v, i) => typeof v !== 'number' && fail(at(path, i), `expected a number, got ${typeof v}`));
  return array as number[];
}

function readBoolean(value: unknown, path: string): boolean {
  if (typeof value !== 'boolean') fail(path, `expected true or false, got ${typeof value}`);
  return value;
}

/** Reads `object[key]` with `read(value, path)`; the path is `path.key`. */
function field<T>(object: JsonObject, key: string, path: string, read: (value: unknown, path: string) => T): T {
  return read(member(object, key, path), at(path, key));
}

function list<T>(object: JsonObject, key: string, path: string, read: (value: unknown, path: string) => T): T[] {
  return field(object, key, path, readArray).map((item, i) => read(item, at(at(path, key), i)));
}

/** A local transform: translation, rotation and scale of 3, 4 and 3 numbers. */
export function readTransform(value: unknown, path: string): Transform {
  const t = readObject(value, path);
  field(t, 'translation', path, (v, p) => readVector(v, p, 3));
  field(t, 'rotation', path, (v, p) => readVector(v, p, 4));
  field(t, 'scale', path, (v, p) => readVector(v, p, 3));
  return t as unknown as Transform;
}

function readBones(value: unknown, path: string): readonly Bone[] {
  const names = new Set<string>();
  return readArray(value, path).map((item, i) => {
    const p = at(path, i);
    const bone = readObject(item, p);
    const name = field(bone, 'name', p, readString);
    if (!name) fail(at(p, 'name'), 'expected a name, got ""');
    if (names.has(name)) fail(at(p, 'name'), `"${name}" is the name of an earlier bone`);
    names.add(name);
    // Parents before children: the one forward pass every pose computation makes depends on it.
    field(bone, 'parent', p, (v, q) => readInteger(v, q, -1, i - 1));
    field(bone, 'rest', p, readTransform);
    return bone as unknown as Bone;
  });
}

function readBoneName(bones: ReadonlySet<string>) {
  return (value: unknown, path: string): string => {
    const name = readString(value, path);
    if (!bones.has(name)) fail(path, `"${name}" is not a bone of the skeleton`);
    return name;
  };
}

function readSkin(bones: ReadonlySet<string>) {
  return (value: unknown, path: string): Skin => {
    const skin = readObject(value, path);
    field(skin, 'name', path, readString);
    const joints = list(skin, 'joints', path, readBoneName(bones));
    field(skin, 'inverseBindMatrices', path, (v, p) => readTyped(v, p, Float32Array, 16 * joints.length));
    field(skin, 'skeletonRoot', path, readNullableString);
    return skin as unknown as Skin;
  };
}

function readWeights(vertexCount: number) {
  return (value: unknown, path: string): SkinWeights | null => {
    if (value === null) return null;
    const weights = readObject(value, path);
    const influences = field(weights, 'influences', path, readInteger);
    if (influences !== 4 && influences !== 8) fail(at(path, 'influences'), `expected 4 or 8, got ${influences}`);
    const length = vertexCount * influences;
    field(weights, 'joints', path, (v, p) => readTyped(v, p, Uint16Array, length));
    field(weights, 'weights', path, (v, p) => readTyped(v, p, Float32Array, length));
    return weights as unknown as SkinWeights;
  };
}

function readPrimitive(materialCount: number) {
  return (value: unknown, path: string): Primitive => {
    const primitive = readObject(value, path);
    const n = field(primitive, 'vertexCount', path, (v, p) => readInteger(v, p, 0));
    field(primitive, 'positions', path, (v, p) => readTyped(v, p, Float32Array, 3 * n));
    field(primitive, 'normals', path, (v, p) => readNullableTyped(v, p, Float32Array, 3 * n));
    field(primitive, 'uvs', path, (v, p) => readNullableTyped(v, p, Float32Array, 2 * n));
    const indices = field(primitive, 'indices', path, (v, p) => readNullableTyped(v, p, Uint32Array));
    if (indices) {
      const p = at(path, 'indices');
      if (indices.length % 3 !== 0) fail(p, `expected whole triangles, got ${indices.length} indices`);
      const i = indices.findIndex((index) => index >= n);
      if (i >= 0) fail(at(p, i), `${indices[i]} is not a vertex (the primitive has ${n})`);
    }
    field(primitive, 'skin', path, readWeights(n));
    list(primitive, 'morphTargets', path, (v, p): MorphTarget => {
      const target = readObject(v, p);
      field(target, 'positions', p, (w, q) => readNullableTyped(w, q, Float32Array, 3 * n));
      field(target, 'normals', p, (w, q) => readNullableTyped(w, q, Float32Array, 3 * n));
      return target as unknown as MorphTarget;
    });
    field(primitive, 'material', path, (v, p) => readInteger(v, p, -1, materialCount - 1));
    return primitive as unknown as Primitive;
  };
}

function readMesh(materialCount: number) {
  return (value: unknown, path: string): Mesh => {
    const mesh = readObject(value, path);
    field(mesh, 'name', path, readString);
    list(mesh, 'primitives', path, readPrimitive(materialCount));
    field(mesh, 'morphWeights', path, readVector);
    return mesh as unknown as Mesh;
  };
}

function readMaterial(imageCount: number) {
  return (value: unknown, path: string): Material => {
    const material = readObject(value, path);
    field(material, 'name', path, readString);
    field(material, 'baseColorFactor', path, (v, p) => readVector(v, p, 4));
    field(material, 'baseColorTexture', path, (v, p) => readInteger(v, p, -1, imageCount - 1));
    field(material, 'doubleSided', path, readBoolean);
    return material as unknown as Material;
  };
}

function readImage(value: unknown, path: string): Image {
  const image = readObject(value, path);
  field(image, 'name', path, readString);
  field(image, 'mimeType', path, readString);
  field(image, 'data', path, (v, p) => readTyped(v, p, Uint8Array));
  return image as unknown as Image;
}

function readTrack(value: unknown, path: string): Track {
  const track = readObject(value, path);
  field(track, 'target', path, readString);
  field(track, 'path', path, (v, p) => readOneOf(v, p, PATHS));
  const interpolation = field(track, 'interpolation', path, (v, p) => readOneOf(v, p, INTERPOLATIONS));
  const times = field(track, 'times', path, (v, p) => readTyped(v, p, Float32Array));
  const values = field(track, 'values', path, (v, p) => readTyped(v, p, Float32Array));
  const perKey = times.length * (interpolation === 'CUBICSPLINE' ? 3 : 1);
  if (times.length === 0) fail(at(path, 'times'), 'expected at least one key');
  if (values.length === 0 || values.length % perKey !== 0)
    fail(at(path, 'values'), `expected a multiple of ${perKey} values, got ${values.length}`);
  return track as unknown as Track;
}

function readClip(value: unknown, path: string): Clip {
  const clip = readObject(value, path);
  field(clip, 'name', path, readString);
  field(clip, 'duration', path, readNumber);
  list(clip, 'tracks', path, readTrack);
  return clip as unknown as Clip;
}

/**
 * Checks that `value` is a RigDocument every part of Bonework can use and returns it (the same object), or throws
 * a SerializeError naming the first field that is wrong (under `path`, e.g. "rig").
 */
export function readRigDocument(value: unknown, path = ''): RigDocument {
  const doc = readObject(value, path);
  field(doc, 'name', path, readString);
  const skeleton = field(doc, 'skeleton', path, readObject);
  const boneList = field(skeleton, 'bones', at(path, 'skeleton'), readBones);
  const bones = new Set(boneList.map((b) => b.name));
  const skins = list(doc, 'skins', path, readSkin(bones));
  const images = list(doc, 'images', path, readImage);
  const materials = list(doc, 'materials', path, readMaterial(images.length));
  const meshes = list(doc, 'meshes', path, readMesh(materials.length));
  list(doc, 'instances', path, (v, p): MeshInstance => {
    const instance = readObject(v, p);
    field(instance, 'node', p, readBoneName(bones));
    field(instance, 'mesh', p, (w, q) => readInteger(w, q, 0, meshes.length - 1));
    field(instance, 'skin', p, (w, q) => readInteger(w, q, -1, skins.length - 1));
    field(instance, 'morphWeights', p, (w, q) => (w === null ? null : readVector(w, q)));
    return instance as unknown as MeshInstance;
  });
  list(doc, 'clips', path, readClip);
  const scenes = list(doc, 'scenes', path, (v, p): Scene => {
    const scene = readObject(v, p);
    field(scene, 'name', p, readString);
    list(scene, 'roots', p, readBoneName(bones));
    return scene as unknown as Scene;
  });
  field(doc, 'scene', path, (v, p) => readInteger(v, p, -1, scenes.length - 1));
  // Optional: documents from before IK have no chains.
  if (doc.ikChains !== undefined) readIkChains(doc.ikChains, at(path, 'ikChains'), bones);
  // Optional: documents from before the setting have the default of 4.
  if (doc.influenceLimit !== undefined && doc.influenceLimit !== 4 && doc.influenceLimit !== 8)
    fail(at(path, 'influenceLimit'), `expected 4 or 8, got ${JSON.stringify(doc.influenceLimit)}`);
  if (doc.poseLibrary !== undefined) readPoseLibrary(doc.poseLibrary, at(path, 'poseLibrary'));
  if (doc.springChains !== undefined) readSpringChains(doc.springChains, at(path, 'springChains'), { bones: boneList });
  return doc as unknown as RigDocument;
}
