// The document slice: the edited state, the glTF source gltf-io keeps for export, and the files it came from.
import type { StateCreator } from 'zustand';
import type { GltfSource } from '@bonework/gltf-io';
import type { RigDocument } from '@bonework/skeleton';
import type { Command } from '../commands/command';
import { editStateOf, emptyDocument, type EditState } from '../model/editState';
import type { FileSet } from '../model/fileSet';
import { withAutoKey } from '../timeline/autoKey';
import { withPinsHeld } from '../ik/ikPose';
import { EMPTY_HISTORY, HISTORY_BYTES, HISTORY_LIMIT, record } from './history';
import type { EditorStore } from './store';
import { modeFor } from './uiSlice';

export interface DocumentSlice {
  readonly edit: EditState;
  /** What gltf-io returned with the document, handed back to it on export; null for a new document. */
  readonly source: GltfSource | null;
  /** The files this document was opened from (their glTF source is `source`); null for a new document. */
  readonly origin: FileSet | null;
  /** The files last opened, kept across "New": "Revert to saved" reopens them. */
  readonly lastOpened: FileSet | null;
  /**
   * An edit in progress (a G/R/S drag, a paint stroke): shown instead of `edit` while it lasts, then
   * committed as one undo step or dropped. Never autosaved.
   */
  readonly draft: { readonly label: string; readonly state: EditState } | null;
  /** Counts every change of `edit` (edits, undo, redo, loads). */
  readonly revision: number;
  /** `revision` when the document was last opened or exported: anything newer is unsaved. */
  readonly savedRevision: number;

  /** Replaces the document (opened, restored or new); clears the history and the selection, picks its mode. */
  load(
    rig: RigDocument | EditState,
    source: GltfSource | null,
    origin: FileSet | null,
    options?: { unsaved?: boolean; lastOpened?: FileSet | null },
  ): void;
  /** Runs a command as one undo step; a refused edit shows its message and changes nothing. Returns success. */
  run(command: Command): boolean;
  /** Starts or updates the draft; `state` is derived from `edit` by the caller. */
  setDraft(label: string, state: EditState): void;
  /** The draft becomes one undo step (nothing happens without a draft). */
  commitDraft(): void;
  cancelDraft(): void;
  markSaved(): void;
  isDirty(): boolean;
}

/** What the user sees: the draft while one is in progress, else the edited state. */
export const shownState = (s: {
  readonly draft: { readonly state: EditState } | null;
  readonly edit: EditState;
}): EditState => s.draft?.state ?? s.edit;

export const createDocumentSlice: StateCreator<EditorStore, [], [], DocumentSlice> = (set, get) => ({
  edit: editStateOf(emptyDocument()),
  source: null,
  origin: null,
  lastOpened: null,
  draft: null,
  revision: 0,
  savedRevision: 0,

  load: (doc, source, origin, { unsaved = false, lastOpened = origin ?? get().lastOpened } = {}) => {
    const edit = 'rig' in doc ? doc : editStateOf(doc);
    const revision = get().revision + 1;
    const mode = modeFor(edit.rig);
    set({
      edit,
      source,
      origin,
      lastOpened,
      revision,
      savedRevision: unsaved ? -1 : revision,
      history: EMPTY_HISTORY,
      draft: null,
      selection: [],
      active: null,
      mode,
      playback: {
        clip: edit.rig.clips.length ? 0 : null,
        time: 0,
        playing: edit.rig.clips.length > 0 && mode !== 'edit',
      },
      error: null,
      errorHint: null,
      warnings: [],
    });
  },

  run: (command) => {
    const before = get().edit;
    let after: EditState;
    let keyed: ReturnType<typeof withAutoKey>;
    try {
      const { clip, time } = get().playback;
      const held = withPinsHeld(before, command.apply(before), clip, time); // pinned hands and feet stay put
      keyed = withAutoKey(before, held, get().playback); // auto key: a pose change also keys its bones
      after = keyed.edit;
    } catch (e) {
      set({ error: e instanceof Error ? e.message : String(e), errorHint: null });
      return false;
    }
    if (after === before) return true;
    const history = record(get().history, { label: command.label, before, after });
    set({
      edit: after,
      history,
      revision: get().revision + 1,
      status: history.dropped
        ? `${command.label} (the oldest undo step was dropped: undo keeps ${HISTORY_LIMIT} steps and ${HISTORY_BYTES / 2 ** 20} MB of weight edits)`
        : command.label,
      error: null,
      errorHint: null,
      ...selectionWithin(get(), after),
      ...(keyed.playback ? { playback: keyed.playback } : {}),
    });
    return true;
  },

  setDraft: (label, state) =>
    set({ draft: { label, state: withPinsHeld(get().edit, state, get().playback.clip, get().playback.time) } }),
  commitDraft: () => {
    const draft = get().draft;
    if (!draft) return;
    set({ draft: null });
    get().run({ label: draft.label, apply: () => draft.state });
  },
  cancelDraft: () => set({ draft: null }),

  markSaved: () => set({ savedRevision: get().revision }),
  isDirty: () => get().revision !== get().savedRevision,
});

/** The selection without bones that no longer exist (after a delete or an undo). */
export function selectionWithin(
  ui: { readonly selection: readonly string[]; readonly active: string | null },
  state: EditState,
): { selection: readonly string[]; active: string | null } {
  const names = new Set(state.rig.skeleton.bones.map((b) => b.name));
  const selection = ui.selection.filter((b) => names.has(b));
  const active = ui.active !== null && names.has(ui.active) ? ui.active : (selection[selection.length - 1] ?? null);
  return selection.length === ui.selection.length && active === ui.active
    ? { selection: ui.selection, active }
    : { selection, active };
}
