// The editor store: { document, history, ui } slices in one zustand store.
// The vanilla store works in Node (unit tests) as well as under React (useEditor).
import { createStore, useStore, type StoreApi } from 'zustand';
import { createDocumentSlice, type DocumentSlice } from './documentSlice';
import { createHistorySlice, type HistorySlice } from './historySlice';
import { createUiSlice, type UiSlice } from './uiSlice';

export type EditorStore = DocumentSlice & HistorySlice & UiSlice;

export function createEditorStore(): StoreApi<EditorStore> {
  return createStore<EditorStore>()((...a) => ({
    ...createDocumentSlice(...a),
    ...createHistorySlice(...a),
    ...createUiSlice(...a),
  }));
}

/** The app's one store. */
export const editorStore = createEditorStore();

export function useEditor<T>(selector: (s: EditorStore) => T): T {
  return useStore(editorStore, selector);
}
