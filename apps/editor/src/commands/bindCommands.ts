// Bind commands: give a mesh a skin over the document's bones, with weights from a bind (automatic,
// nearest bone or empty). The pipeline is packages/skeleton's (`edits.bindTarget` → `edits.bindWeights` →
// `edits.applyBind`), the same one `rig autoweights` runs; these label it and keep the editor's names.
import {
  EditError,
  edits,
  type BindGroup,
  type BindTarget,
  type RigDocument,
  type SkinWeights,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';

export type { BindGroup, BindTarget };

export type BindKind = 'automatic' | 'nearest' | 'empty';

export const BIND_LABELS: Readonly<Record<BindKind, string>> = {
  automatic: 'Bind: automatic weights',
  nearest: 'Bind: nearest bone',
  empty: 'Bind: empty weights',
};

export type BindErrorCode = 'no-mesh' | 'no-bones';

/** A bind the document cannot do; the message is shown as is. */
export class BindError extends Error {
  override readonly name = 'BindError';
  constructor(
    readonly code: BindErrorCode,
    message: string,
  ) {
    super(message);
  }
}

/** The bones a mesh binds to: its skin's joints when it has one, then the bones no skin lists yet. */
export const bindJoints = (rig: RigDocument, instance: number): string[] => edits.bindJoints(rig, instance);

/** The merged bind input of one mesh instance (world space), with segments whose leaves fit the mesh. */
export function bindTargetOf(rig: RigDocument, instance: number): BindTarget {
  return asBindError(() => edits.bindTarget(rig, instance, 'bind'));
}

/**
 * The instances as one bind (world space): a separate jacket, eyes or hair bind with the body under them, in one
 * solid and one set of distances (see edits.bindGroup).
 */
export function bindGroupOf(rig: RigDocument, instances: readonly number[]): BindGroup {
  return asBindError(() => edits.bindGroup(rig, instances));
}

function asBindError<T>(plan: () => T): T {
  try {
    return plan();
  } catch (error) {
    if (error instanceof EditError && (error.code === 'no-mesh' || error.code === 'no-bones'))
      throw new BindError(error.code, error.message);
    throw error;
  }
}

/** Weights for the merged input by a fast bind (the automatic one runs in a worker: see bind/). */
export function quickWeights(target: BindTarget, kind: 'nearest' | 'empty'): SkinWeights {
  return edits.bindWeights(target, kind);
}

/**
 * The document with the instance skinned over `target.joints` with `weights` (for the merged input).
 * The skin is new, or replaces the instance's own when no other instance uses it.
 */
export function applyBindIn(state: EditState, target: BindTarget, weights: SkinWeights): EditState {
  return { ...state, rig: edits.applyBind(state.rig, target, weights) };
}

/** The document with every instance of `group` bound with its part of `weights` (for `group.target`). */
export function applyBindGroupIn(state: EditState, group: BindGroup, weights: SkinWeights): EditState {
  return { ...state, rig: edits.applyBindGroup(state.rig, group, weights, edits.applyBind) };
}

/** One undo step that applies weights computed for `target`. */
export const bindCommand = (target: BindTarget, weights: SkinWeights, kind: BindKind): Command => ({
  label: BIND_LABELS[kind],
  apply: (s) => applyBindIn(s, target, weights),
});

/** The instances that can be bound: every one with a mesh. */
export const bindableInstances = (rig: RigDocument): number[] => edits.bindableInstances(rig, 'bind');
