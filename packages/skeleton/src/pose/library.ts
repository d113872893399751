// The pose library: named poses kept in the document (RigDocument.poseLibrary), each bone's pose relative to
// its rest (see relative.ts), so a pose applies to a bone whatever its rest, and flipped onto the .L/.R twins
// (mirror.ts). Applying blends from the pose shown towards the stored one: factor 1 is the stored pose.
// Pure functions over plain data; a bad name or factor is a PoseLibraryError and nothing changes.
import { quat } from 'gl-matrix';
import type { Skeleton } from '../rig/skeleton.types';
import { boneIndex } from '../rig/skeleton';
import type { Quat, Transform, Vec3 } from '../rig/transform';
import { mirrorRelativePoses } from './mirror';
import { absolutePose } from './relative';

export interface LibraryPose {
  readonly name: string;
  /** Bone name → pose relative to that bone's rest. */
  readonly bones: Readonly<Record<string, Transform>>;
  /** A small picture of the pose taken when it was saved (a data: URL, PNG or JPEG); absent when none was. */
  readonly thumbnail?: string;
}

export type PoseLibraryErrorCode =
  | 'empty-name' // a pose needs a name
  | 'no-bones' // a pose of no bone, or applied to none of its bones
  | 'unknown-pose' // no pose of that name
  | 'bad-factor'; // a blend factor outside 0..1 or not a number

export class PoseLibraryError extends Error {
  override readonly name = 'PoseLibraryError';
  constructor(
    readonly code: PoseLibraryErrorCode,
    message: string,
  ) {
    super(message);
  }
}

/** The library with `pose` saved under its name (trimmed); a pose of the same name is replaced in its place. */
export function savePose(library: readonly LibraryPose[], pose: LibraryPose): LibraryPose[] {
  const name = pose.name.trim();
  if (!name) throw new PoseLibraryError('empty-name', 'give the pose a name');
  if (Object.keys(pose.bones).length === 0) throw new PoseLibraryError('no-bones', `pose "${name}" has no bones`);
  const entry: LibraryPose = pose.thumbnail
    ? { name, bones: pose.bones, thumbnail: pose.thumbnail }
    : { name, bones: pose.bones };
  const at = library.findIndex((p) => p.name === name);
  return at < 0 ? [...library, entry] : library.map((p, i) => (i === at ? entry : p));
}

export function findPose(library: readonly LibraryPose[], name: string): LibraryPose {
  const pose = library.find((p) => p.name === name);
  if (!pose) throw new PoseLibraryError('unknown-pose', `the pose library has no pose "${name}"`);
  return pose;
}

export function removePose(library: readonly LibraryPose[], name: string): LibraryPose[] {
  findPose(library, name);
  return library.filter((p) => p.name !== name);
}

/** The library with every bone name passed through `rename` (a bone renamed, or the names an export writes). */
export function renamePoseLibraryBones(
  library: readonly LibraryPose[] | undefined,
  rename: (name: string) => string,
): readonly LibraryPose[] | undefined {
  if (!library) return library;
  return library.map((pose) => {
    const names = Object.keys(pose.bones);
    if (names.every((n) => rename(n) === n)) return pose;
    return { ...pose, bones: Object.fromEntries(names.map((n) => [rename(n), pose.bones[n]])) };
  });
}

const lerp = (a: readonly number[], b: readonly number[], f: number) => a.map((x, i) => x + (b[i] - x) * f);

/** From `from` towards `to` by f: locations and scales linearly, rotations by slerp (the short way). */
export function blendTransform(from: Transform, to: Transform, f: number): Transform {
  const q = quat.slerp(new Float64Array(4), from.rotation, to.rotation, f);
  quat.normalize(q, q);
  return {
    translation: lerp(from.translation, to.translation, f) as Vec3,
    rotation: [q[0], q[1], q[2], q[3]] as Quat,
    scale: lerp(from.scale, to.scale, f) as Vec3,
  };
}

export interface ApplyOptions {
  /** Only these bones (after flipping); absent: every bone the pose has. */
  readonly bones?: ReadonlySet<string>;
  /** Onto the .L/.R twins, mirrored. */
  readonly flipped?: boolean;
  /** 0..1: how far from the shown pose towards the stored one (default 1). */
  readonly factor?: number;
}

/**
 * The absolute local pose of each bone the library pose reaches: `shown(bone)` blended towards the stored pose
 * by the factor. Bones the skeleton no longer has are left out; reaching none is a `no-bones` error.
 */
export function applyPose(
  skeleton: Skeleton,
  pose: LibraryPose,
  shown: (bone: string) => Transform,
  options: ApplyOptions = {},
): Map<string, Transform> {
  const factor = options.factor ?? 1;
  if (!(factor >= 0 && factor <= 1))
    throw new PoseLibraryError('bad-factor', `a blend factor is 0 to 1, not ${factor}`);
  const stored = new Map(Object.entries(pose.bones).filter(([bone]) => boneIndex(skeleton, bone) >= 0));
  const targets = options.flipped ? mirrorRelativePoses(skeleton, stored) : stored;
  const out = new Map<string, Transform>();
  for (const [bone, relative] of targets) {
    if (options.bones && !options.bones.has(bone)) continue;
    const target = absolutePose(skeleton.bones[boneIndex(skeleton, bone)].rest, relative);
    out.set(bone, factor === 1 ? target : blendTransform(shown(bone), target, factor));
  }
  if (out.size === 0)
    throw new PoseLibraryError('no-bones', `pose "${pose.name}" has none of the bones it is applied to`);
  return out;
}
