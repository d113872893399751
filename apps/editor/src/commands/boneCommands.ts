// Bone commands: rename, reparent, delete and set the rest transform of a bone. The document edit is
// packages/skeleton's (`edits`: skins, weights, clips and scenes stay consistent); these label it for the
// history and keep the hand-set pose, which is editor state, in step.
import { EditError, edits, type Transform } from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import { CommandError, type Command } from './command';

export const mergeJoint = edits.mergeJoint;

export function renameBoneIn(state: EditState, from: string, to: string): EditState {
  if (from === to) return state;
  const pose: Record<string, Transform> = {};
  for (const [bone, t] of Object.entries(state.pose)) pose[bone === from ? to : bone] = t;
  const renamed = { ...state, rig: edits.renameBone(state.rig, from, to), pose };
  // A clip layer's bone mask names bones too.
  if (!state.layers?.some((l) => l.mask?.includes(from))) return renamed;
  const layers = state.layers.map((l) =>
    l.mask?.includes(from) ? { ...l, mask: l.mask.map((bone) => (bone === from ? to : bone)) } : l,
  );
  return { ...renamed, layers };
}

/** Moves a bone under a new parent (null: make it a root), keeping its world rest transform. */
export function reparentBoneIn(state: EditState, name: string, parent: string | null): EditState {
  const rig = edits.reparentBone(state.rig, name, parent);
  return rig === state.rig ? state : { ...state, rig };
}

/**
 * Deletes a bone; its children move up to its parent keeping their world rest. Vertices it deformed
 * follow the parent from now on (same rest shape), its animation tracks go. Refused (CommandError) for
 * a bone that carries a mesh, and for a root bone that deforms vertices.
 */
export function deleteBoneIn(state: EditState, name: string): EditState {
  let rig;
  try {
    rig = edits.removeBone(state.rig, name);
  } catch (error) {
    if (error instanceof EditError && (error.code === 'root-joint' || error.code === 'carries-mesh'))
      throw new CommandError(error.code, error.message);
    throw error;
  }
  const pose: Record<string, Transform> = { ...state.pose };
  delete pose[name];
  return { ...state, rig, pose };
}

/**
 * Sets a bone's rest (local) transform. With `rebind` (Edit mode) the inverse bind matrices of every
 * joint whose world rest moved are updated so that the mesh keeps its rest shape:
 * B_new · IBM_new = B_old · IBM_old. Without it (Object mode) the mesh follows the bones.
 */
export function setBoneRestIn(state: EditState, name: string, rest: Transform, rebind: boolean): EditState {
  return { ...state, rig: edits.setRest(state.rig, name, rest, { rebind }) };
}

// ——— as commands ———

export const renameBoneCommand = (from: string, to: string): Command => ({
  label: `Rename "${from}" to "${to}"`,
  apply: (s) => renameBoneIn(s, from, to),
});

export const reparentBoneCommand = (name: string, parent: string | null): Command => ({
  label: parent ? `Parent "${name}" to "${parent}"` : `Unparent "${name}"`,
  apply: (s) => reparentBoneIn(s, name, parent),
});

export const deleteBoneCommand = (name: string): Command => ({
  label: `Delete "${name}"`,
  apply: (s) => deleteBoneIn(s, name),
});

export const setBoneRestCommand = (name: string, rest: Transform, rebind: boolean): Command => ({
  label: `Set rest of "${name}"`,
  apply: (s) => setBoneRestIn(s, name, rest, rebind),
});
