// Motion paths: where bones' joints go in world space over a range of times (Blender's motion paths, Cascadeur's
// trajectories), so an animator sees arcs and spacing. Pure: the caller says how to pose the skeleton at a time.
import type { Pose } from './pose';

/** Which end of the bone is followed: its joint (head), or where its first child starts (tail). */
export type MotionPathEnd = 'head' | 'tail';

/**
 * Writes the world position of each bone in `bones` at each of `times` into `out`, bone after bone:
 * out[3 · (b · times.length + t) + k]. `poseAt(time, pose)` sets the pose's local channels for a time (reset to rest,
 * then sample a clip or layers); world matrices are computed here. A tail is the first child's rest offset carried by
 * the bone (a bone without a child has its head as tail). `out` needs 3 · bones.length · times.length floats.
 * Allocates nothing: call it on a pose of its own, not the one being drawn.
 */
export function sampleMotionPath(
  pose: Pose,
  poseAt: (time: number, pose: Pose) => void,
  bones: ArrayLike<number>,
  times: ArrayLike<number>,
  out: Float32Array,
  end: MotionPathEnd = 'head',
): void {
  const needed = 3 * bones.length * times.length;
  if (out.length < needed) throw new RangeError(`motion path: out holds ${out.length} floats, ${needed} needed`);
  const { layout } = pose;
  for (let b = 0; b < bones.length; b++)
    if (!(bones[b] >= 0 && bones[b] < layout.count)) throw new RangeError(`motion path: no bone ${bones[b]}`);
  for (let t = 0; t < times.length; t++) {
    poseAt(times[t], pose);
    pose.computeWorld();
    for (let b = 0; b < bones.length; b++) {
      const bone = bones[b];
      const m = pose.worldViews[bone];
      const o = 3 * (b * times.length + t);
      const child = end === 'tail' ? firstChild(pose, bone) : -1;
      if (child < 0) {
        out[o] = m[12];
        out[o + 1] = m[13];
        out[o + 2] = m[14];
      } else {
        // The child's joint in the bone's frame is its local translation.
        const x = pose.translations[3 * child],
          y = pose.translations[3 * child + 1],
          z = pose.translations[3 * child + 2];
        out[o] = m[0] * x + m[4] * y + m[8] * z + m[12];
        out[o + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
        out[o + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
      }
    }
  }
}

/** The first bone whose parent is `bone` (children come after their parent), or -1. */
function firstChild(pose: Pose, bone: number): number {
  const { parents, count } = pose.layout;
  for (let i = bone + 1; i < count; i++) if (parents[i] === bone) return i;
  return -1;
}
