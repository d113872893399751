// The pose library's commands, each one undo step: save the shown pose of bones under a name, apply a saved
// pose (to the selection or every bone it has, optionally flipped, blended by a factor) as the hand-made pose,
// and delete one. The library is document data (RigDocument.poseLibrary): autosaved and exported in extras.
import {
  applyPose,
  findPose,
  removePose,
  savePose,
  type ApplyOptions,
  type RigDocument,
  type Transform,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';
import { copyPoseOf } from './poseClipboard';
import { shownPoseOf } from './keyCommands';
import { samePose } from './poseCommands';

const withLibrary = (state: EditState, poseLibrary: RigDocument['poseLibrary']): EditState => ({
  ...state,
  rig: { ...state.rig, poseLibrary },
});

/** `thumbnail`: the picture of the pose as the viewport shows it (a data: URL), kept with it. */
export function savePoseCommand(
  name: string,
  bones: readonly string[],
  clip: number | null,
  time: number,
  thumbnail: string | null = null,
): Command {
  return {
    label: `Save pose "${name.trim()}"`,
    apply: (s) => {
      const { poses } = copyPoseOf(s, bones, clip, time);
      const pose = thumbnail ? { name, bones: poses, thumbnail } : { name, bones: poses };
      return withLibrary(s, savePose(s.rig.poseLibrary ?? [], pose));
    },
  };
}

export function deletePoseCommand(name: string): Command {
  return { label: `Delete pose "${name}"`, apply: (s) => withLibrary(s, removePose(s.rig.poseLibrary ?? [], name)) };
}

/** The saved pose as the hand-made pose of the bones it reaches; bones already so are left (no step when none changes). */
export function applyPoseCommand(name: string, clip: number | null, time: number, options: ApplyOptions = {}): Command {
  const how = options.flipped ? ' flipped' : '';
  const blend = options.factor !== undefined && options.factor !== 1 ? ` at ${Math.round(options.factor * 100)} %` : '';
  return {
    label: `Apply pose "${name}"${how}${blend}`,
    apply: (s) => {
      const saved = findPose(s.rig.poseLibrary ?? [], name);
      const posed = applyPose(s.rig.skeleton, saved, (bone) => shownPoseOf(s, clip, time, bone), options);
      let pose: Record<string, Transform> | null = null;
      for (const [bone, local] of posed) {
        if (samePose(local, shownPoseOf(s, clip, time, bone))) continue;
        pose ??= { ...s.pose };
        pose[bone] = local;
      }
      return pose ? { ...s, pose } : s;
    },
  };
}
