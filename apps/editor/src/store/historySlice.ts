// The history slice: undo and redo swap the edited state for the one recorded before or after a command.
import type { StateCreator } from 'zustand';
import { selectionWithin } from './documentSlice';
import { EMPTY_HISTORY, redo, undo, type History } from './history';
import type { EditorStore } from './store';

export interface HistorySlice {
  readonly history: History;
  undo(): void;
  redo(): void;
}

export const createHistorySlice: StateCreator<EditorStore, [], [], HistorySlice> = (set, get) => {
  const step = (f: typeof undo, verb: string) => {
    if (get().draft) return; // finish the edit in progress first
    const result = f(get().history, get().edit);
    if (!result) return;
    set({
      history: result.history,
      edit: result.state,
      revision: get().revision + 1,
      status: `${verb} ${result.entry.label}`,
      ...selectionWithin(get(), result.state),
    });
  };
  return {
    history: EMPTY_HISTORY,
    undo: () => step(undo, 'Undo'),
    redo: () => step(redo, 'Redo'),
  };
};
