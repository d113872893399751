// Pose commands: the pose set by hand in Pose mode. Posing never touches the rest pose or the bind.
import type { Transform } from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';
import { clipPoseOf } from './keyCommands';

/** Sets (or with null, clears) the hand-set local pose of a bone. */
export function setBonePoseIn(state: EditState, name: string, pose: Transform | null): EditState {
  const next: Record<string, Transform> = { ...state.pose };
  if (pose) next[name] = pose;
  else delete next[name];
  return { ...state, pose: next };
}

/** Every bone back to rest (or to the clip, when one plays). */
export function resetPoseIn(state: EditState): EditState {
  return Object.keys(state.pose).length === 0 ? state : { ...state, pose: {} };
}

export const setBonePoseCommand = (name: string, pose: Transform | null, label = `Pose "${name}"`): Command => ({
  label,
  apply: (s) => setBonePoseIn(s, name, pose),
});

export const resetPoseCommand = (): Command => ({ label: 'Reset pose', apply: resetPoseIn });

/** A channel of a bone's local pose: Blender's location, rotation and scale. */
export type PoseChannel = 'translation' | 'rotation' | 'scale';

export const CHANNEL_NAME: Record<PoseChannel, string> = {
  translation: 'location',
  rotation: 'rotation',
  scale: 'scale',
};

function sameChannel(channel: PoseChannel, a: Transform, b: Transform): boolean {
  const x = a[channel];
  const y = b[channel];
  // q and -q are the same rotation.
  const sign = channel === 'rotation' && x.reduce((d, v, i) => d + v * y[i], 0) < 0 ? -1 : 1;
  return x.every((v, i) => Math.abs(v - sign * y[i]) < 1e-5);
}

/** Whether two local poses are the same (within 1e-5; q and −q are one rotation). */
export const samePose = (a: Transform, b: Transform) =>
  sameChannel('translation', a, b) && sameChannel('rotation', a, b) && sameChannel('scale', a, b);

/** The bones of `bones` whose hand-set pose differs in `channel` from what the clip (or rest) gives them. */
export function handPosedIn(
  state: EditState,
  bones: readonly string[],
  channel: PoseChannel,
  clip: number | null,
  time: number,
): string[] {
  return bones.filter((bone) => {
    const hand = state.pose[bone];
    return hand !== undefined && !sameChannel(channel, hand, clipPoseOf(state, clip, time, bone));
  });
}

/**
 * Clears `channel` of the hand-set pose of `bones`: that channel goes back to the clip at `time` (or rest).
 * A hand-set pose left the same as the clip is dropped, so that the bone follows its keys again.
 */
export function clearPoseChannelIn(
  state: EditState,
  bones: readonly string[],
  channel: PoseChannel,
  clip: number | null,
  time: number,
): EditState {
  const posed = handPosedIn(state, bones, channel, clip, time);
  if (posed.length === 0) return state;
  const next: Record<string, Transform> = { ...state.pose };
  for (const bone of posed) {
    const under = clipPoseOf(state, clip, time, bone);
    const cleared = { ...next[bone], [channel]: under[channel] };
    if (samePose(cleared, under)) delete next[bone];
    else next[bone] = cleared;
  }
  return { ...state, pose: next };
}

/** Blender's Alt+G / Alt+R / Alt+S on the selected bones, as one undo step. */
export function clearPoseChannelCommand(
  bones: readonly string[],
  channel: PoseChannel,
  clip: number | null,
  time: number,
): Command {
  const what = bones.length === 1 ? `"${bones[0]}"` : `${bones.length} bones`;
  return {
    label: `Clear ${CHANNEL_NAME[channel]} of ${what}`,
    apply: (s) => clearPoseChannelIn(s, bones, channel, clip, time),
  };
}

/**
 * Why clearing `channel` of `bones` changes nothing, for the status bar: the clip poses them (its keys are
 * edited on the timeline), or they are at rest in that channel.
 */
export function nothingToClearMessage(
  state: EditState,
  bones: readonly string[],
  channel: PoseChannel,
  clip: number | null,
): string {
  const name = CHANNEL_NAME[channel];
  const c = clip !== null ? state.rig.clips[clip] : undefined;
  const keyed = c ? bones.filter((bone) => c.tracks.some((t) => t.target === bone && t.path === channel)) : [];
  const what = (names: readonly string[]) => (names.length === 1 ? `"${names[0]}"` : `${names.length} bones`);
  if (c && keyed.length > 0) {
    return `No hand-made ${name} to clear: the clip "${c.name}" sets the ${name} of ${what(keyed)}. Edit its keys on the timeline.`;
  }
  const one = bones.length === 1;
  return `No hand-made ${name} to clear: ${what(bones)} ${one ? 'is' : 'are'} at ${one ? 'its' : 'their'} rest ${name}.`;
}

/** Whether the clip moves any bone: then a pose with no hand-made part still comes from it. */
export function clipPosesBones(state: EditState, clip: number | null): boolean {
  const c = clip !== null ? state.rig.clips[clip] : undefined;
  return c !== undefined && c.tracks.some((t) => t.path !== 'weights');
}
