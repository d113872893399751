// The pose library as stored (autosave) or written in a glTF's extras: checked field by field, with a
// SerializeError naming the first one that is wrong (`extras.bonework.poseLibrary[0].bones.Head.rotation: …`).
import type { LibraryPose } from '../pose/library';
import type { Quat, Transform, Vec3 } from '../rig/transform';
import { at, fail, member, readArray, readNumbers, readObject, readString } from './json';

function readPoseTransform(value: unknown, path: string): Transform {
  const o = readObject(value, path);
  const rotation = readNumbers(member(o, 'rotation', path), at(path, 'rotation'), 4) as Quat;
  if (!(Math.hypot(...rotation) > 0)) fail(at(path, 'rotation'), 'a rotation must be a non-zero quaternion');
  return {
    translation: readNumbers(member(o, 'translation', path), at(path, 'translation'), 3) as Vec3,
    rotation,
    scale: readNumbers(member(o, 'scale', path), at(path, 'scale'), 3) as Vec3,
  };
}

/** The longest thumbnail kept: a few kilobytes are a thumbnail; more is not one, and would bloat every save. */
export const MAX_THUMBNAIL_CHARS = 200_000;
const THUMBNAIL = /^data:image\/(png|jpeg|webp);base64,[A-Za-z0-9+/]+=*$/;

function readThumbnail(value: unknown, path: string): string {
  const url = readString(value, path);
  if (url.length > MAX_THUMBNAIL_CHARS) fail(path, `a thumbnail is at most ${MAX_THUMBNAIL_CHARS} characters`);
  if (!THUMBNAIL.test(url)) fail(path, 'a thumbnail is a data: URL of a PNG, JPEG or WebP image in base64');
  return url;
}

/** Library poses; bones are kept by name whether or not the skeleton has them (applying skips missing ones). */
export function readPoseLibrary(value: unknown, path: string): LibraryPose[] {
  const names = new Set<string>();
  return readArray(value, path).map((item, i) => {
    const p = at(path, i);
    const o = readObject(item, p);
    const name = readString(member(o, 'name', p), at(p, 'name'));
    if (!name.trim()) fail(at(p, 'name'), 'a pose needs a name');
    if (names.has(name)) fail(at(p, 'name'), `"${name}" is the name of an earlier pose`);
    names.add(name);
    const bonesAt = at(p, 'bones');
    const bones = readObject(member(o, 'bones', p), bonesAt);
    const read: Record<string, Transform> = {};
    for (const [bone, t] of Object.entries(bones)) read[bone] = readPoseTransform(t, at(bonesAt, bone));
    const thumbnail = o.thumbnail === undefined ? undefined : readThumbnail(o.thumbnail, at(p, 'thumbnail'));
    return thumbnail ? { name, bones: read, thumbnail } : { name, bones: read };
  });
}

export function poseLibraryToJson(library: readonly LibraryPose[]): unknown[] {
  return library.map((pose) => ({
    name: pose.name,
    ...(pose.thumbnail ? { thumbnail: pose.thumbnail } : {}),
    bones: Object.fromEntries(
      Object.entries(pose.bones).map(([bone, t]) => [
        bone,
        { translation: [...t.translation], rotation: [...t.rotation], scale: [...t.scale] },
      ]),
    ),
  }));
}
