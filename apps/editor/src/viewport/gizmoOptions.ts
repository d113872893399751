// The transform gizmo's settings (which gizmo, which orientation) and the handle under the pointer: UI state,
// never in the document or its history. The viewport redraws when they change.
import { createStore, useStore } from 'zustand';
import type { GizmoHandle, GizmoMode } from '@bonework/renderer';

export type GizmoChoice = GizmoMode | 'off';
/** Global: the world axes; local: the bone's own; parent: its parent's (the world's for a root). */
export type GizmoOrientation = 'global' | 'local' | 'parent';

interface GizmoOptionsState {
  readonly mode: GizmoChoice;
  readonly orientation: GizmoOrientation;
  /** The handle under the pointer, or being dragged: drawn highlighted. */
  readonly hover: GizmoHandle | null;
  setMode(mode: GizmoChoice): void;
  setOrientation(orientation: GizmoOrientation): void;
  setHover(hover: GizmoHandle | null): void;
}

export const gizmoOptions = createStore<GizmoOptionsState>()((set, get) => ({
  mode: 'off',
  orientation: 'global',
  hover: null,
  setMode: (mode) => set({ mode, hover: null }),
  setOrientation: (orientation) => set({ orientation }),
  setHover: (hover) => {
    if (get().hover !== hover) set({ hover });
  },
}));

export function useGizmoOptions<T>(selector: (s: GizmoOptionsState) => T): T {
  return useStore(gizmoOptions, selector);
}
