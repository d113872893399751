// The bind in progress, for the progress bar: its own small store, outside the document and its history.
import { createStore, useStore } from 'zustand';

export interface BindProgress {
  /** Bones solved so far, over all meshes being bound. */
  readonly done: number;
  readonly total: number;
  /** A skeleton fit (done/total in per cent) or a weight transfer (joints inpainted) rather than a bind. */
  readonly task?: 'fit' | 'transfer';
}

export interface BindState {
  readonly progress: BindProgress | null;
}

export const bindStore = createStore<BindState>()(() => ({ progress: null }));

export function useBind<T>(selector: (s: BindState) => T): T {
  return useStore(bindStore, selector);
}
