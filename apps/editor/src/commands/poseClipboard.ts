// Copy pose, paste pose, paste flipped and select mirror, as in Blender's Pose mode. The clipboard holds each
// copied bone's pose relative to its rest (what the Pose fields show), so a pose pastes onto a bone with another
// rest the same way, and flipped onto the .L/.R twin (packages/skeleton's mirrorRelativePoses). The clipboard is
// UI state: copying is no edit. Pasting sets the hand-made pose of the bones it changes, as one undo step.
import {
  absolutePose,
  boneIndex,
  mirrorRelativePoses,
  mirrorTarget,
  relativePose,
  type Skeleton,
  type Transform,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';
import { shownPoseOf } from './keyCommands';
import { samePose } from './poseCommands';

/** Copied poses, relative to each bone's rest, by bone name (in the order they were copied). */
export interface PoseClipboard {
  readonly poses: Readonly<Record<string, Transform>>;
}

/** The shown pose (hand-made, else the clip at `time`, else rest) of `bones`, relative to their rest. */
export function copyPoseOf(
  state: EditState,
  bones: readonly string[],
  clip: number | null,
  time: number,
): PoseClipboard {
  const { skeleton } = state.rig;
  const poses: Record<string, Transform> = {};
  for (const bone of bones) {
    const i = boneIndex(skeleton, bone);
    if (i >= 0) poses[bone] = relativePose(skeleton.bones[i].rest, shownPoseOf(state, clip, time, bone));
  }
  return { poses };
}

/** Where each copied pose goes and what it is there (relative to that bone's rest): by name, or flipped. */
function pasteTargets(skeleton: Skeleton, clipboard: PoseClipboard, flipped: boolean): Map<string, Transform> {
  const copied = new Map(Object.entries(clipboard.poses));
  if (flipped) return mirrorRelativePoses(skeleton, copied);
  return new Map([...copied].filter(([bone]) => boneIndex(skeleton, bone) >= 0));
}

/**
 * The clipboard pasted: each bone it reaches gets it as its hand-made pose. Bones already showing that pose
 * are left as they are; when none changes, the same state comes back (no undo step).
 */
export function pastePoseIn(
  state: EditState,
  clipboard: PoseClipboard,
  flipped: boolean,
  clip: number | null,
  time: number,
): EditState {
  const { skeleton } = state.rig;
  let pose: Record<string, Transform> | null = null;
  for (const [bone, relative] of pasteTargets(skeleton, clipboard, flipped)) {
    const local = absolutePose(skeleton.bones[boneIndex(skeleton, bone)].rest, relative);
    if (samePose(local, shownPoseOf(state, clip, time, bone))) continue;
    pose ??= { ...state.pose };
    pose[bone] = local;
  }
  return pose ? { ...state, pose } : state;
}

/** The bones a paste would reach, for labels and messages. */
export function pasteReach(skeleton: Skeleton, clipboard: PoseClipboard, flipped: boolean): string[] {
  return [...pasteTargets(skeleton, clipboard, flipped).keys()];
}

export function pastePoseCommand(
  clipboard: PoseClipboard,
  flipped: boolean,
  clip: number | null,
  time: number,
  bones: readonly string[],
): Command {
  const what = bones.length === 1 ? `"${bones[0]}"` : `${bones.length} bones`;
  return {
    label: `${flipped ? 'Paste flipped pose' : 'Paste pose'} onto ${what}`,
    apply: (s) => pastePoseIn(s, clipboard, flipped, clip, time),
  };
}

/** Blender's Select Mirror: every selected bone's .L/.R twin instead (an unsided bone, or one without a twin, stays). */
export function mirrorSelection(
  skeleton: Skeleton,
  selection: readonly string[],
  active: string | null,
): { selection: string[]; active: string | null } {
  const twin = (bone: string) => mirrorTarget(skeleton, bone) ?? bone;
  return { selection: [...new Set(selection.map(twin))], active: active === null ? null : twin(active) };
}
