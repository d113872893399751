import { RigRuntime, type RigDocument } from '@bonework/skeleton';
import type { GltfSource } from './source';

export interface PosedPrimitive {
  /** glTF node index (bone index for a document without a source file). */
  readonly node: number;
  /** glTF primitive index within the node's mesh. */
  readonly primitive: number;
  readonly count: number;
  /** World-space skinned positions, xyz per vertex. */
  readonly positions: number[];
}

export interface PoseReport {
  readonly time: number;
  readonly clip: string | null;
  readonly primitives: PosedPrimitive[];
}

export interface PoseOptions {
  /** Clip name or index; null for no animation (rest pose). Default: the first clip, if any. */
  readonly clip?: string | number | null;
  /** Seconds (default 0). */
  readonly time?: number;
}

/**
 * What `rig pose` prints: for every skinned mesh node of the default scene, every primitive's world-space
 * vertices, with morph targets (the node's weights) and the clip sampled at `time`.
 */
export function posePrimitives(
  document: RigDocument,
  source: GltfSource | null,
  options: PoseOptions = {},
): PoseReport {
  const time = options.time ?? 0;
  const clip = findClip(document, options.clip === undefined ? (document.clips.length > 0 ? 0 : null) : options.clip);
  const runtime = new RigRuntime(document).evaluate(clip, time);
  const bones = document.skeleton.bones;
  const boneIndex = new Map(bones.map((bone, i) => [bone.name, i]));
  const inScene = sceneMembers(document, boneIndex);

  const primitives: PosedPrimitive[] = [];
  document.instances.forEach((instance, instanceIndex) => {
    const bone = boneIndex.get(instance.node)!;
    if (instance.skin < 0 || !inScene[bone]) return;
    const node = source ? source.nodeOfBone[bone] : bone;
    const primitiveOf = source && instance.mesh < source.primitiveOf.length ? source.primitiveOf[instance.mesh] : null;
    document.meshes[instance.mesh].primitives.forEach((primitive, p) => {
      const out = new Float32Array(primitive.vertexCount * 3);
      runtime.skinPrimitive(instanceIndex, p, out, null);
      primitives.push({
        node,
        primitive: primitiveOf ? primitiveOf[p] : p,
        count: primitive.vertexCount,
        positions: Array.from(out),
      });
    });
  });
  primitives.sort((a, b) => a.node - b.node || a.primitive - b.primitive);
  return { time, clip: clip === null ? null : document.clips[clip].name, primitives };
}

/** A clip by name, else by index (a numeric string counts as an index when no clip has that name). */
export function findClip(document: RigDocument, clip: string | number | null): number | null {
  if (clip === null) return null;
  const byName = typeof clip === 'string' ? document.clips.findIndex((c) => c.name === clip) : -1;
  if (byName >= 0) return byName;
  const index = typeof clip === 'number' ? clip : /^\d+$/.test(clip) ? Number(clip) : -1;
  if (index >= 0 && index < document.clips.length) return index;
  const names = document.clips.map((c) => `"${c.name}"`).join(', ') || 'none';
  throw new RangeError(`no clip ${typeof clip === 'string' ? `"${clip}"` : clip} (clips: ${names})`);
}

/** Which bones lie in the default scene (all of them when the document has no scenes). */
function sceneMembers(document: RigDocument, boneIndex: ReadonlyMap<string, number>): boolean[] {
  const bones = document.skeleton.bones;
  const scene = document.scenes[document.scene] ?? document.scenes[0];
  if (!scene) return bones.map(() => true);
  const member = bones.map(() => false);
  for (const root of scene.roots) member[boneIndex.get(root) ?? -1] = true;
  // Parents come first, so one pass marks every descendant.
  bones.forEach((bone, i) => {
    if (bone.parent >= 0 && member[bone.parent]) member[i] = true;
  });
  return member;
}
