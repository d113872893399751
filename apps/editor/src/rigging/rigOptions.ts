// Edit-mode options of the rigging tools (X-mirror): UI state, never in the document or its history.
import { createStore, useStore } from 'zustand';
import type { RigEditOptions } from '../commands/rigCommands';

export const rigOptionsStore = createStore<RigEditOptions & { setMirror(on: boolean): void }>()((set) => ({
  mirror: false,
  setMirror: (mirror) => set({ mirror }),
}));

export function useRigOptions<T>(selector: (s: RigEditOptions & { setMirror(on: boolean): void }) => T): T {
  return useStore(rigOptionsStore, selector);
}

/** The options for a command now, with the centre tolerance scaled to the model. */
export function rigOptions(size = 1): RigEditOptions {
  return { mirror: rigOptionsStore.getState().mirror, centreTolerance: 0.01 * size };
}

/**
 * The shortest bone Edit mode makes, for a model `size` across (its bounding diagonal): 0.5% of it. A bone
 * of zero length has no direction, so bone heat and drawing would have to guess one.
 */
export function minBoneLength(size = 1): number {
  return 0.005 * size;
}
