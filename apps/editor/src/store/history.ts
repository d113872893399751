// Undo/redo stacks as pure functions. An entry keeps the whole state before and after its command:
// with immutable, structurally shared documents that costs two pointers, however large the meshes.
import type { EditState } from '../model/editState';

export interface HistoryEntry {
  readonly label: string;
  readonly before: EditState;
  readonly after: EditState;
}

export interface History {
  /** Oldest first; the last entry is the next to undo. */
  readonly past: readonly HistoryEntry[];
  /** The next to redo first. */
  readonly future: readonly HistoryEntry[];
}

export const EMPTY_HISTORY: History = { past: [], future: [] };

/** Steps kept; older ones fall off (they still cost memory through the meshes they alone hold). */
export const HISTORY_LIMIT = 200;

/** A new edit: it goes on the undo stack and clears the redo stack. */
export function record(h: History, entry: HistoryEntry, limit = HISTORY_LIMIT): History {
  const past = h.past.length >= limit ? h.past.slice(h.past.length - limit + 1) : h.past.slice();
  past.push(entry);
  return { past, future: [] };
}

/** The state to go back to and the history after undoing, or null when there is nothing to undo. */
export function undo(h: History): { history: History; state: EditState; entry: HistoryEntry } | null {
  const entry = h.past[h.past.length - 1];
  if (!entry) return null;
  return { history: { past: h.past.slice(0, -1), future: [entry, ...h.future] }, state: entry.before, entry };
}

export function redo(h: History): { history: History; state: EditState; entry: HistoryEntry } | null {
  const entry = h.future[0];
  if (!entry) return null;
  return { history: { past: [...h.past, entry], future: h.future.slice(1) }, state: entry.after, entry };
}
