// IK commands: chains made from a selection and removed, IK/FK switched, tips pinned, pins baked into keys.
// Each is one undo step; a refused edit (EditError, BakeIkError) shows its message and changes nothing.
import { bakeIk, edits } from '@bonework/skeleton';
import { ikPinIn } from '../ik/ikPose';
import type { EditState } from '../model/editState';
import type { Command } from './command';

const onRig = (label: string, edit: (rig: EditState['rig']) => EditState['rig']): Command => ({
  label,
  apply: (s) => ({ ...s, rig: edit(s.rig) }),
});

/** A chain ending at `tip` turning the `length` bones above it (two-bone for 2). */
export const addIkChainCommand = (tip: string, length: number): Command =>
  onRig(`Add IK chain "${tip}"`, (rig) => edits.addIkChain(rig, { tip, length }));

export const removeIkChainCommand = (tip: string): Command =>
  onRig(`Remove IK chain "${tip}"`, (rig) => edits.removeIkChain(rig, tip));

export const setIkModeCommand = (tip: string, ik: boolean): Command =>
  onRig(`${ik ? 'IK' : 'FK'} for "${tip}"`, (rig) => edits.setIkMode(rig, tip, ik));

/** Pins the tip where it is shown at the playhead, or frees it. */
export const setIkPinCommand = (tip: string, pinned: boolean, clip: number | null, time: number): Command => ({
  label: `${pinned ? 'Pin' : 'Unpin'} "${tip}"`,
  apply: (s) => ikPinIn(s, clip, time, tip, pinned),
});

/**
 * Bake IK: a rotation key per frame of [from, to] in clip `clip` for the bones of every pinned chain (the clip's
 * own animation solved with the pins), and their hand-set poses dropped so that they follow the keys.
 */
export function bakeIkIn(state: EditState, clip: number, from: number, to: number, fps: number): EditState {
  const baked = bakeIk(state.rig, clip, { from, to, fps });
  const clips = state.rig.clips.slice();
  clips[clip] = baked;
  const bakedBones = new Set(baked.tracks.map((t) => t.target));
  const pose = Object.fromEntries(Object.entries(state.pose).filter(([bone]) => !bakedBones.has(bone)));
  return { ...state, rig: { ...state.rig, clips }, pose };
}

export const bakeIkCommand = (clip: number, from: number, to: number, fps: number): Command => ({
  label: `Bake IK ${from.toFixed(2)}–${to.toFixed(2)} s`,
  apply: (s) => bakeIkIn(s, clip, from, to, fps),
});
