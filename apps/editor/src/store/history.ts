// Undo/redo stacks as pure functions. An entry keeps the whole state before and after its command: with immutable,
// structurally shared documents that costs two pointers, however large the meshes. The exception is an edit of
// weights alone (a paint stroke): its two states each hold a full copy of the mesh's weights. The last few steps keep
// them (undo hands back the very arrays, which every cache knows); older ones keep only the vertices they changed
// (store/skinPatch.ts) and rebuild either state from their neighbour.
import type { EditState } from '../model/editState';
import { applySkinPatch, patchBytes, skinPatchBetween, type SkinPatch } from './skinPatch';

export type HistoryEntry =
  | { readonly label: string; readonly before: EditState; readonly after: EditState; readonly patch?: undefined }
  | { readonly label: string; readonly patch: SkinPatch; readonly before?: undefined; readonly after?: undefined };

export interface History {
  /** Oldest first; the last entry is the next to undo. */
  readonly past: readonly HistoryEntry[];
  /** The next to redo first. */
  readonly future: readonly HistoryEntry[];
  /** Steps the last `record` dropped from the oldest end to stay within the limits. */
  readonly dropped: number;
}

export const EMPTY_HISTORY: History = { past: [], future: [], dropped: 0 };

/** Steps kept; older ones fall off (they still cost memory through the meshes they alone hold). */
export const HISTORY_LIMIT = 200;
/** What the weights edits of the undo stack may hold; older steps fall off beyond it. */
export const HISTORY_BYTES = 256 * 2 ** 20;

/** The newest steps keep their whole states. */
export const WHOLE_STEPS = 4;

const entryBytes = (entry: HistoryEntry) => (entry.patch ? patchBytes(entry.patch) : 0);

/** The entry as a patch when it edited weights alone, else itself. */
function compacted(entry: HistoryEntry): HistoryEntry {
  if (entry.patch) return entry;
  const patch = skinPatchBetween(entry.before, entry.after);
  return patch ? { label: entry.label, patch } : entry;
}

/** A new edit: it goes on the undo stack and clears the redo stack. */
export function record(
  h: History,
  step: { readonly label: string; readonly before: EditState; readonly after: EditState },
  limit = HISTORY_LIMIT,
  bytes = HISTORY_BYTES,
  whole = WHOLE_STEPS,
): History {
  const past: HistoryEntry[] = [...h.past, step];
  const older = past.length - 1 - whole;
  if (older >= 0) past[older] = compacted(past[older]);
  let total = past.reduce((sum, e) => sum + entryBytes(e), 0);
  let drop = Math.max(0, past.length - limit);
  for (let i = 0; i < drop; i++) total -= entryBytes(past[i]);
  while (drop < past.length - 1 && total > bytes) total -= entryBytes(past[drop++]);
  return { past: drop ? past.slice(drop) : past, future: [], dropped: drop };
}

/** The state to go back to from `current` (the last entry's after) and the history after undoing. */
export function undo(
  h: History,
  current: EditState,
): { history: History; state: EditState; entry: HistoryEntry } | null {
  const entry = h.past[h.past.length - 1];
  if (!entry) return null;
  const state = entry.patch ? applySkinPatch(current, entry.patch, 'before') : entry.before;
  return { history: { past: h.past.slice(0, -1), future: [entry, ...h.future], dropped: 0 }, state, entry };
}

export function redo(
  h: History,
  current: EditState,
): { history: History; state: EditState; entry: HistoryEntry } | null {
  const entry = h.future[0];
  if (!entry) return null;
  const state = entry.patch ? applySkinPatch(current, entry.patch, 'after') : entry.after;
  return { history: { past: [...h.past, entry], future: h.future.slice(1), dropped: 0 }, state, entry };
}
