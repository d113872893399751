// Skeleton files: {format: "bonework.skeleton", version: 1, bones: [{name, parent, rest}]},
// bones parents-first, parents by name (null for a root).
import { SkeletonError } from '../errors';
import { createSkeleton } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import type { Quat, Transform, Vec3 } from '../rig/transform';
import {
  at,
  fail,
  member,
  parseJson,
  readArray,
  readHeader,
  readNullableString,
  readNumbers,
  readObject,
  readString,
} from './json';

export const SKELETON_FORMAT = 'bonework.skeleton';
export const SKELETON_VERSION = 1;

export interface TransformJson {
  translation: Vec3;
  rotation: Quat;
  scale: Vec3;
}

export interface SkeletonFile {
  format: typeof SKELETON_FORMAT;
  version: typeof SKELETON_VERSION;
  bones: { name: string; parent: string | null; rest: TransformJson }[];
}

export function transformToJson(t: Transform): TransformJson {
  return { translation: [...t.translation], rotation: [...t.rotation], scale: [...t.scale] };
}

/** Reads a {translation, rotation, scale} object; the rotation must be a unit quaternion (±1e-3). */
export function transformFromJson(value: unknown, path: string): Transform {
  const object = readObject(value, path);
  const translation = readNumbers(member(object, 'translation', path), at(path, 'translation'), 3) as Vec3;
  const rotation = readNumbers(member(object, 'rotation', path), at(path, 'rotation'), 4) as Quat;
  const scale = readNumbers(member(object, 'scale', path), at(path, 'scale'), 3) as Vec3;
  if (Math.abs(Math.hypot(...rotation) - 1) > 1e-3) fail(at(path, 'rotation'), 'expected a unit quaternion');
  return { translation: [...translation], rotation: [...rotation], scale: [...scale] };
}

export function skeletonToJson(s: Skeleton): SkeletonFile {
  return {
    format: SKELETON_FORMAT,
    version: SKELETON_VERSION,
    bones: s.bones.map((bone) => ({
      name: bone.name,
      parent: bone.parent < 0 ? null : s.bones[bone.parent].name,
      rest: transformToJson(bone.rest),
    })),
  };
}

export function skeletonFromJson(value: unknown): Skeleton {
  const file = readHeader(value, SKELETON_FORMAT, SKELETON_VERSION);
  const bones = readArray(member(file, 'bones', ''), 'bones');
  const specs = bones.map((b, i) => {
    const path = at('bones', i);
    const bone = readObject(b, path);
    return {
      name: readString(member(bone, 'name', path), at(path, 'name')),
      parent: readNullableString(member(bone, 'parent', path), at(path, 'parent')),
      rest: transformFromJson(member(bone, 'rest', path), at(path, 'rest')),
    };
  });
  try {
    return createSkeleton(specs);
  } catch (error) {
    if (!(error instanceof SkeletonError)) throw error;
    // Name the field of the (last, for duplicates) bone the skeleton refused.
    const i = specs.map((s) => s.name).lastIndexOf(error.bone ?? '');
    const field = error.code === 'unknown-parent' || error.code === 'cycle' ? 'parent' : 'name';
    return fail(at(at('bones', Math.max(i, 0)), field), error.message);
  }
}

export function stringifySkeleton(s: Skeleton): string {
  return JSON.stringify(skeletonToJson(s), null, 1);
}

export function parseSkeleton(text: string): Skeleton {
  return skeletonFromJson(parseJson(text));
}
