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
