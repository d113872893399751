// BVH motion capture into Bonework's model: a skeleton (end sites as `<joint>_end` bones) and one clip.
// three.js's BVHLoader reads the checked file (loaded on first use, in its own chunk); its quaternions and
// positions become tracks: rotations for every joint, translations for the joints with position channels.
// Units: BVH says none; a skeleton taller than 10 units is taken as centimetres and scaled to metres.
import { createClip, createSkeleton, type BoneSpec, type Clip, type Skeleton, type Track } from '@bonework/skeleton';
import { checkBvh, type BvhLayout } from './checkBvh';

export interface BvhResult {
  readonly skeleton: Skeleton;
  readonly clips: readonly Clip[];
  /** Metres per file unit (0.01 for a file in centimetres). */
  readonly unitScale: number;
  readonly warnings: readonly string[];
}

/** Reads a BVH file's text; `name` names the clip (a BVH has no clip names: the file's name). */
export async function readBvh(text: string, name = 'motion'): Promise<BvhResult> {
  const layout = checkBvh(text);
  const { BVHLoader } = await import('three/examples/jsm/loaders/BVHLoader.js');
  const parsed = new BVHLoader().parse(text);
  const warnings: string[] = [];
  const unitScale = heightOf(layout) > 10 ? 0.01 : 1;
  if (unitScale !== 1)
    warnings.push(`the BVH skeleton is ${heightOf(layout).toFixed(1)} units tall: read as centimetres`);
  const names = boneNames(layout);
  const specs: BoneSpec[] = layout.joints.map((joint, i) => ({
    name: names[i],
    parent: joint.parent < 0 ? null : names[joint.parent],
    rest: {
      translation: [joint.offset[0] * unitScale, joint.offset[1] * unitScale, joint.offset[2] * unitScale],
      rotation: [0, 0, 0, 1],
      scale: [1, 1, 1],
    },
  }));
  // The loader's tracks: a position and a quaternion track per joint with channels, in the file's order.
  const tracks: Track[] = [];
  let k = 0;
  layout.joints.forEach((joint, i) => {
    if (joint.name === null) return;
    const position = parsed.clip.tracks[2 * k];
    const rotation = parsed.clip.tracks[2 * k + 1];
    k++;
    const times = Float32Array.from(rotation.times);
    tracks.push({
      target: names[i],
      path: 'rotation',
      interpolation: 'LINEAR',
      times,
      values: Float32Array.from(rotation.values),
    });
    if (joint.channels.some((c) => c.endsWith('position'))) {
      // A position channel is the joint's whole local position, as Blender reads and writes it (not an addition
      // to OFFSET, which the loader makes it); the same either way for the usual zero root OFFSET (CMU).
      const own = [0, 1, 2].map((axis) => joint.channels.includes(AXIS_CHANNELS[axis]));
      const values = Float32Array.from(
        position.values,
        (v, i) => (own[i % 3] ? v - joint.offset[i % 3] : v) * unitScale,
      );
      tracks.push({ target: names[i], path: 'translation', interpolation: 'LINEAR', times, values });
    }
  });
  const clip = createClip(name, tracks);
  return { skeleton: createSkeleton(specs), clips: [clip], unitScale, warnings };
}

const AXIS_CHANNELS = ['Xposition', 'Yposition', 'Zposition'] as const;

/** The joints' names made unique; an end site is named after its joint (`Head_end`). */
function boneNames(layout: BvhLayout): string[] {
  const taken = new Set<string>();
  const names: string[] = [];
  for (const joint of layout.joints) {
    const base = joint.name ?? `${names[joint.parent]}_end`;
    let name = base;
    for (let n = 1; taken.has(name); n++) name = `${base}.${String(n).padStart(3, '0')}`;
    taken.add(name);
    names.push(name);
  }
  return names;
}

/** Height of the rest skeleton (its joints' extent along Y), in file units. */
function heightOf(layout: BvhLayout): number {
  const y = new Float64Array(layout.joints.length);
  let low = Infinity,
    high = -Infinity;
  layout.joints.forEach((joint, i) => {
    y[i] = (joint.parent < 0 ? 0 : y[joint.parent]) + joint.offset[1];
    low = Math.min(low, y[i]);
    high = Math.max(high, y[i]);
  });
  return high - low;
}
