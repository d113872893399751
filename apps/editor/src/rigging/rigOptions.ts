// Edit-mode options of the rigging tools (X-mirror, move children too): UI state, never in the document or
// its history.
import { createStore, useStore } from 'zustand';
import type { RigEditOptions } from '../commands/rigCommands';
import type { WeightsMethod } from '../bind/bindProtocol';

interface RigOptionsState extends RigEditOptions {
  /** How Automatic weights binds: bone heat with voxels where it bleeds (default), or one of the two alone. */
  weightsMethod: WeightsMethod;
  setMirror(on: boolean): void;
  setWithChildren(on: boolean): void;
  setWeightsMethod(method: WeightsMethod): void;
}

export const rigOptionsStore = createStore<RigOptionsState>()((set) => ({
  mirror: false,
  withChildren: false,
  weightsMethod: 'automatic',
  setMirror: (mirror) => set({ mirror }),
  setWithChildren: (withChildren) => set({ withChildren }),
  setWeightsMethod: (weightsMethod) => set({ weightsMethod }),
}));

export function useRigOptions<T>(selector: (s: RigOptionsState) => T): T {
  return useStore(rigOptionsStore, selector);
}

/** The options for a command now, with the centre tolerance scaled to the model. */
export function rigOptions(size = 1): RigEditOptions {
  const { mirror, withChildren } = rigOptionsStore.getState();
  return { mirror, withChildren, centreTolerance: 0.01 * size };
}

/**
 * The shortest bone Edit mode makes, for a model `size` across (its bounding diagonal): 0.5% of it. A bone
 * of zero length has no direction, so bone heat and drawing would have to guess one.
 */
export function minBoneLength(size = 1): number {
  return 0.005 * size;
}
