// Pose commands: the pose set by hand in Pose mode. Posing never touches the rest pose or the bind.
import type { Transform } from '@bonework/skeleton';
import type { EditState, PoseEdits } from '../model/editState';
import type { Command } from './command';

/** Sets (or with null, clears) the hand-set local pose of a bone. */
export function setBonePoseIn(state: EditState, name: string, pose: Transform | null): EditState {
  const next: Record<string, Transform> = { ...state.pose };
  if (pose) next[name] = pose;
  else delete next[name];
  return { ...state, pose: next as PoseEdits };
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
