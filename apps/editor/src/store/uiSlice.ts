// UI state: what the user looks at and has selected. Never part of the document or its history.
import type { StateCreator } from 'zustand';
import type { RigDocument } from '@bonework/skeleton';
import type { PoseClipboard } from '../commands/poseClipboard';
import type { EditorStore } from './store';
import { loadPanelLayout, savePanelLayout, type PanelLayout } from '../panels/panelLayout';

export type Mode = 'object' | 'edit' | 'pose' | 'weight-paint';
export const MODES: readonly { id: Mode; label: string }[] = [
  { id: 'object', label: 'Object' },
  { id: 'edit', label: 'Edit' },
  { id: 'pose', label: 'Pose' },
  { id: 'weight-paint', label: 'Weight Paint' },
];

/**
 * The mode a document opens in: a mesh without a skin or clips needs bones first (Edit, where they are
 * built), and so does an empty document; a rigged or animated model opens in Object mode, its first clip playing.
 */
export function modeFor(rig: RigDocument): Mode {
  const unrigged = rig.skins.length === 0 && rig.clips.length === 0;
  return unrigged && (rig.meshes.length > 0 || rig.skeleton.bones.length === 0) ? 'edit' : 'object';
}

export interface ViewOptions {
  readonly skinning: 'linear' | 'dual-quaternion';
  readonly bonesVisible: boolean;
  readonly xray: boolean;
  readonly boneStyle: 'octahedral' | 'stick';
  readonly wireframe: boolean;
  readonly flatShading: boolean;
  readonly grid: boolean;
  /** A parallel projection (numpad 5; the numpad views switch to it). */
  readonly orthographic: boolean;
  /** How thick bones are drawn, times their usual width (the view bar's slider). */
  readonly boneSize: number;
  /** Onion skin: ghosts of the model at frames before and after the playhead (viewport/onionSkin.ts). */
  readonly onionSkin: OnionSkinOptions;
  /** Motion paths of the selected bones over the clip (viewport/motionPaths.ts). */
  readonly motionPaths: boolean;
}

export interface OnionSkinOptions {
  readonly enabled: boolean;
  /** Ghosts before and after the playhead. */
  readonly before: number;
  readonly after: number;
  /** Frames between ghosts. */
  readonly step: number;
  /** Ghost bones instead of meshes (cheaper on big meshes). */
  readonly bonesOnly: boolean;
  /** CSS hex colours of the ghosts before and after the playhead. */
  readonly beforeColor: string;
  readonly afterColor: string;
}

export const DEFAULT_ONION_SKIN: OnionSkinOptions = {
  enabled: false,
  before: 2,
  after: 2,
  step: 2,
  bonesOnly: false,
  beforeColor: '#ff6a3d',
  afterColor: '#3da9ff',
};

export interface Playback {
  /** Index into the document's clips, or null for none (rest pose plus hand-set pose). */
  readonly clip: number | null;
  readonly time: number;
  readonly playing: boolean;
}

export type Panel = 'about' | 'shortcuts' | 'export' | null;

export interface AutosaveState {
  /** `full`: the last write failed for want of storage; `elsewhere`: another tab edits and autosaves. */
  readonly state: 'none' | 'saved' | 'restored' | 'failed' | 'full' | 'elsewhere';
  /** When it was last written (for a restored session: before the reload), if known. */
  readonly at: number | null;
}

/** Why autosave writes fail (shown as an alert until a write succeeds again or it is dismissed); they are retried. */
export type AutosaveProblem = { readonly kind: 'full' } | { readonly kind: 'failed'; readonly message: string };

/** The stored session failed its check on start and was set aside (`key`: where, for its download). */
export interface DamagedSessionNotice {
  readonly problem: string;
  readonly key: string | null;
}

/**
 * Which tab edits: one tab at a time holds the autosave. `elsewhere`: another tab held it when this one opened;
 * `moved`: another tab took it over; `taking-over`: this tab is asking for it.
 */
export type EditingTab = 'here' | 'elsewhere' | 'moved' | 'taking-over';

/** A question that must be answered before something unsaved is lost (shown as a modal dialog). */
export interface Confirmation {
  readonly title: string;
  readonly message: string;
  /** The name of the button that goes ahead, e.g. "Discard changes". */
  readonly confirmLabel: string;
}

export interface UiSlice {
  readonly selection: readonly string[];
  /** The bone the properties panel shows; the last one clicked. */
  readonly active: string | null;
  /** Mesh instances selected in the outliner (Ctrl/Shift+click adds), the last clicked last: Transfer weights' pair. */
  readonly meshSelection: readonly number[];
  readonly mode: Mode;
  readonly view: ViewOptions;
  readonly playback: Playback;
  readonly panel: Panel;
  /** The error banner (role="alert"), e.g. a GltfError message. */
  readonly error: string | null;
  /** What to do about `error`, in plain words (shown under it). */
  readonly errorHint: string | null;
  /** Warnings from the last open (a texture left out, …), each with its hint; shown until dismissed. */
  readonly warnings: readonly string[];
  /** The last thing that happened, for the status bar. */
  readonly status: string;
  /** 0..1 while a file loads, null otherwise. */
  readonly progress: number | null;
  /** Counted up to ask the viewport to frame the selection (F) or everything (Home). */
  readonly frameRequest: { readonly kind: 'selected' | 'all'; readonly serial: number };
  readonly confirmation: Confirmation | null;
  /** The bone whose name is being edited in the outliner. */
  readonly renaming: string | null;
  /** The last autosave: none yet, written, restored on start, or failed; `at` is when (ms since epoch). */
  readonly autosave: AutosaveState;
  readonly autosaveProblem: AutosaveProblem | null;
  readonly damagedSession: DamagedSessionNotice | null;
  readonly editingTab: EditingTab;
  /** A new version of the app is installed and waits for the user to reload (offline/serviceWorker.ts). */
  readonly updateReady: boolean;
  /** The side panels shown (kept per device). */
  readonly panelLayout: PanelLayout;
  /** The site's storage is nearly full (offline/storage.ts): bytes used and the quota. */
  readonly storageWarning: { readonly usage: number; readonly quota: number } | null;
  /** Pose mode's Copy pose (Ctrl+C), for Paste pose and Paste flipped; null until something is copied. */
  readonly poseClipboard: PoseClipboard | null;

  select(bones: readonly string[], active?: string | null): void;
  toggleSelect(bone: string): void;
  selectMesh(instance: number, extend: boolean): void;
  selectAll(): void;
  setMode(mode: Mode): void;
  setView(patch: Partial<ViewOptions>): void;
  setPlayback(patch: Partial<Playback>): void;
  togglePlay(): void;
  openPanel(panel: Panel): void;
  showError(message: string | null, hint?: string | null): void;
  showWarnings(warnings: readonly string[]): void;
  setStatus(status: string): void;
  setProgress(progress: number | null): void;
  requestFrame(kind: 'selected' | 'all'): void;
  /** Shows the confirmation dialog; resolves true when the user goes ahead. */
  confirm(question: Confirmation): Promise<boolean>;
  answer(ok: boolean): void;
  setRenaming(bone: string | null): void;
  setAutosave(autosave: AutosaveState): void;
  setAutosaveProblem(problem: AutosaveProblem | null): void;
  setDamagedSession(notice: DamagedSessionNotice | null): void;
  setEditingTab(tab: EditingTab): void;
  setUpdateReady(ready: boolean): void;
  setPanelLayout(patch: Partial<PanelLayout>): void;
  setStorageWarning(warning: { readonly usage: number; readonly quota: number } | null): void;
  setPoseClipboard(clipboard: PoseClipboard | null): void;
}

// The pending confirmation's resolver: a function, so it stays out of the (plain-data) state.
let answerPending: ((ok: boolean) => void) | null = null;

export const createUiSlice: StateCreator<EditorStore, [], [], UiSlice> = (set, get) => ({
  selection: [],
  active: null,
  meshSelection: [],
  mode: 'object',
  view: {
    skinning: 'linear',
    bonesVisible: true,
    xray: true,
    boneStyle: 'octahedral',
    wireframe: false,
    flatShading: false,
    grid: true,
    orthographic: false,
    boneSize: 1,
    onionSkin: DEFAULT_ONION_SKIN,
    motionPaths: false,
  },
  playback: { clip: null, time: 0, playing: false },
  panel: null,
  error: null,
  errorHint: null,
  warnings: [],
  status: 'Ready',
  progress: null,
  frameRequest: { kind: 'all', serial: 0 },
  poseClipboard: null,
  setPoseClipboard: (poseClipboard) => set({ poseClipboard }),

  select: (bones, active = bones[bones.length - 1] ?? null) => set({ selection: [...bones], active }),
  selectMesh: (instance, extend) => {
    const kept = extend ? get().meshSelection.filter((i) => i !== instance) : [];
    set({ meshSelection: [...kept, instance] });
  },
  toggleSelect: (bone) => {
    const { selection } = get();
    const next = selection.includes(bone) ? selection.filter((b) => b !== bone) : [...selection, bone];
    set({ selection: next, active: next.includes(bone) ? bone : (next[next.length - 1] ?? null) });
  },
  selectAll: () => {
    const bones = get().edit.rig.skeleton.bones.map((b) => b.name);
    set({ selection: bones, active: get().active ?? bones[0] ?? null });
  },
  setMode: (mode) => {
    const { playback } = get();
    // Edit mode shows the rest pose: a clip playing on would only move the playhead over a still model.
    const stop = mode === 'edit' && playback.playing;
    set({
      mode,
      status: `${MODES.find((m) => m.id === mode)!.label} mode`,
      ...(stop ? { playback: { ...playback, playing: false } } : {}),
    });
  },
  setView: (patch) => set({ view: { ...get().view, ...patch } }),
  setPlayback: (patch) => set({ playback: { ...get().playback, ...patch } }),
  togglePlay: () => {
    const { playback, edit } = get();
    if (playback.clip === null && edit.rig.clips.length === 0) return;
    if (get().mode === 'edit' && !playback.playing) {
      set({ status: 'Edit mode shows the rest pose: choose Object or Pose mode to play the clip' });
      return;
    }
    set({ playback: { ...playback, clip: playback.clip ?? 0, playing: !playback.playing } });
  },
  openPanel: (panel) => set({ panel }),
  showError: (error, errorHint = null) => set({ error, errorHint: error === null ? null : errorHint }),
  showWarnings: (warnings) => set({ warnings: [...warnings] }),
  setStatus: (status) => set({ status }),
  setProgress: (progress) => set({ progress }),
  requestFrame: (kind) => set({ frameRequest: { kind, serial: get().frameRequest.serial + 1 } }),
  confirmation: null,
  renaming: null,
  confirm: (question) => {
    answerPending?.(false);
    set({ confirmation: question });
    return new Promise<boolean>((resolve) => (answerPending = resolve));
  },
  answer: (ok) => {
    const resolve = answerPending;
    answerPending = null;
    set({ confirmation: null });
    resolve?.(ok);
  },
  setRenaming: (renaming) => set({ renaming }),
  autosave: { state: 'none', at: null },
  setAutosave: (autosave) => set({ autosave }),
  autosaveProblem: null,
  setAutosaveProblem: (autosaveProblem) => set({ autosaveProblem }),
  damagedSession: null,
  setDamagedSession: (damagedSession) => set({ damagedSession }),
  editingTab: 'here',
  setEditingTab: (editingTab) => set({ editingTab }),
  updateReady: false,
  setUpdateReady: (updateReady) => set({ updateReady }),
  panelLayout: loadPanelLayout(),
  setPanelLayout: (patch) => {
    const panelLayout = { ...get().panelLayout, ...patch };
    savePanelLayout(panelLayout);
    set({ panelLayout });
  },
  storageWarning: null,
  setStorageWarning: (storageWarning) => set({ storageWarning }),
});
