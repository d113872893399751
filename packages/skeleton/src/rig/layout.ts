// The runtime form of a skeleton: structure-of-arrays, compiled once per edit, read every frame.
import type { Skeleton } from './skeleton.types';

export interface SkeletonLayout {
  readonly count: number;
  readonly names: readonly string[];
  /** Parent index per bone (-1 for roots), always lower than the bone's own index. */
  readonly parents: Int32Array;
  /** xyz per bone. */
  readonly restTranslations: Float32Array;
  /** xyzw per bone. */
  readonly restRotations: Float32Array;
  /** xyz per bone. */
  readonly restScales: Float32Array;
  readonly index: ReadonlyMap<string, number>;
  /** Index of the bone called `name`, or -1. */
  indexOf(name: string): number;
}

export function compileSkeleton(skeleton: Skeleton): SkeletonLayout {
  const count = skeleton.bones.length;
  const parents = new Int32Array(count);
  const restTranslations = new Float32Array(3 * count);
  const restRotations = new Float32Array(4 * count);
  const restScales = new Float32Array(3 * count);
  const index = new Map<string, number>();
  skeleton.bones.forEach((bone, i) => {
    parents[i] = bone.parent;
    restTranslations.set(bone.rest.translation, 3 * i);
    restRotations.set(bone.rest.rotation, 4 * i);
    restScales.set(bone.rest.scale, 3 * i);
    index.set(bone.name, i);
  });
  return {
    count,
    names: skeleton.bones.map((b) => b.name),
    parents,
    restTranslations,
    restRotations,
    restScales,
    index,
    indexOf: (name) => index.get(name) ?? -1,
  };
}
