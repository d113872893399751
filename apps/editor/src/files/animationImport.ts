// "Import animations…" and the clip Library: another file's clips (.glb, .gltf, .bvh, .fbx), or a starter
// library's (public/clips/humanoid.json, or quadruped.json for a four-legged rig as bodyPlan reads it; fetched
// when first opened), retargeted onto the open document's skeleton. Choosing a source finds the bone map; the dialog shows the clips and the map, which can be edited
// pair by pair, saved and loaded as the JSON `rig retarget --map FILE` reads. While the dialog is open the
// first chosen clip plays on the user's rig as a draft (nothing is recorded); Apply appends the chosen clips,
// retargeted, as one undo step. A source that cannot be read or mapped shows the error banner, changes nothing.
import { createStore, useStore } from 'zustand';
import {
  bodyPlan,
  findBoneMap,
  parseClipLibrary,
  readBoneMap,
  type BodyPlan,
  type BoneMap,
  type BoneMapReport,
} from '@bonework/skeleton';
import { retargetClipsCommand, retargetClipsIn } from '../commands/retargetCommands';
import { editorStore } from '../store/store';
import type { Playback } from '../store/uiSlice';
import { pickClip } from '../timeline/actions';
import { readFiles, readMotion, type Motion } from './gltfFiles';

/** What the Import animations… input accepts. */
export const MOTION_FILE_TYPES = '.glb,.gltf,.bvh,.fbx,.bin,.png,.jpg,.jpeg,.webp,model/gltf-binary,model/gltf+json';

/** The starter libraries, relative to the page (any sub-path works), by the body plan they are keyed on. */
export const LIBRARY_URLS: Readonly<Record<BodyPlan, string>> = {
  humanoid: 'clips/humanoid.json',
  quadruped: 'clips/quadruped.json',
};

export interface PendingImport {
  readonly motion: Motion;
  /** Where the clips come from: a file the user chose, or the starter library. */
  readonly kind: 'file' | 'library';
  /** Which starter library (the rig's body plan), or null for a file. */
  readonly library: BodyPlan | null;
  /** The map found automatically, for showing how each pair was found. */
  readonly report: BoneMapReport;
  /** The map to apply: target bone → source bone (the report's, as edited). */
  readonly map: BoneMap;
  /** Per source clip, whether Apply adds it; the first chosen one is previewed. */
  readonly chosen: readonly boolean[];
  readonly inPlace: boolean;
  readonly plantFeet: boolean;
  /** The playback to go back to when the dialog closes (the preview plays a clip of its own). */
  readonly playback: Playback;
  /** Why nothing is previewed (no clip chosen, no bone mapped), or null while the preview plays. */
  readonly previewProblem: string | null;
}

export const animationImportStore = createStore<{ pending: PendingImport | null }>(() => ({ pending: null }));

export function usePendingImport(): PendingImport | null {
  return useStore(animationImportStore, (s) => s.pending);
}

function fail(cause: string): false {
  editorStore.getState().showError(cause);
  editorStore.getState().setStatus('Animations not imported');
  return false;
}

/** Reads the chosen files and opens the dialog with their clips and bone map (or shows why it cannot). */
export async function chooseAnimationFiles(files: readonly File[]): Promise<boolean> {
  if (files.length === 0) return false;
  const shown = files.find((f) => /\.(bvh|fbx|glb|gltf)$/i.test(f.name))?.name ?? files[0].name;
  if (editorStore.getState().edit.rig.skeleton.bones.length === 0)
    return fail(`Cannot import animations from ${shown}: the document has no skeleton (add a template or open a rig)`);
  editorStore.getState().setStatus(`Reading animations from ${shown}…`);
  let motion: Motion;
  try {
    motion = await readMotion(await readFiles(files, () => {}));
  } catch (error) {
    return fail(`Cannot import animations from ${shown}: ${(error as Error).message}`);
  }
  return openImport(motion, 'file', null, () => true);
}

/**
 * Opens the starter library for the rig's body plan (two legs or four) in the dialog, the Walk chosen.
 * `load` fetches a library's text from its URL.
 */
export async function openClipLibrary(load: (url: string) => Promise<string> = fetchLibrary): Promise<boolean> {
  const { skeleton } = editorStore.getState().edit.rig;
  if (skeleton.bones.length === 0)
    return fail('The clip library needs a skeleton: add the humanoid template or open a rig first');
  editorStore.getState().setStatus('Loading the clip library…');
  const plan = bodyPlan(skeleton);
  let motion: Motion;
  try {
    const library = parseClipLibrary(await load(LIBRARY_URLS[plan]));
    const name = plan === 'quadruped' ? 'the quadruped starter library' : 'the starter library';
    motion = { name, skeleton: library.skeleton, clips: library.clips, warnings: [] };
  } catch (error) {
    return fail(`Cannot load the clip library: ${(error as Error).message}`);
  }
  const walk = Math.max(
    0,
    motion.clips.findIndex((c) => c.name === 'Walk'),
  );
  return openImport(motion, 'library', plan, (i) => i === walk);
}

async function fetchLibrary(url: string): Promise<string> {
  const response = await fetch(new URL(url, document.baseURI));
  if (!response.ok) throw new Error(`HTTP ${response.status} for ${url}`);
  return response.text();
}

function openImport(
  motion: Motion,
  kind: PendingImport['kind'],
  library: BodyPlan | null,
  chosen: (clip: number) => boolean,
): boolean {
  if (motion.clips.length === 0) return fail(`Cannot import animations from ${motion.name}: it has no animation clips`);
  let report: BoneMapReport;
  try {
    report = findBoneMap(motion.skeleton, editorStore.getState().edit.rig.skeleton);
  } catch (error) {
    return fail(`Cannot map the bones of ${motion.name}: ${(error as Error).message}`);
  }
  if (report.mapped.length === 0)
    return fail(
      `Cannot import animations from ${motion.name}: no bone of the document could be mapped to one of its bones (neither names nor shapes match)`,
    );
  const s = editorStore.getState();
  // Edit mode shows the rest pose: the preview needs Pose mode.
  if (s.mode === 'edit') s.setMode('pose');
  animationImportStore.setState({
    pending: {
      motion,
      kind,
      library,
      report,
      map: report.map,
      chosen: motion.clips.map((_, i) => chosen(i)),
      inPlace: false,
      plantFeet: false,
      playback: s.playback,
      previewProblem: null,
    },
  });
  preview();
  editorStore.getState().setStatus(`${motion.name}: check the bone map, then Apply`);
  return true;
}

/** Shows the first chosen clip, retargeted through the current map, playing on the document as a draft. */
function preview(): void {
  const pending = animationImportStore.getState().pending;
  if (!pending) return;
  const s = editorStore.getState();
  const first = pending.chosen.indexOf(true);
  const problem =
    first < 0 ? 'Choose a clip to preview it' : Object.keys(pending.map).length === 0 ? 'No bone is mapped' : null;
  let state = null;
  if (!problem) {
    try {
      state = retargetClipsIn(s.edit, pending.motion.skeleton, [pending.motion.clips[first]], pending.map, pending);
    } catch (error) {
      animationImportStore.setState({ pending: { ...pending, previewProblem: (error as Error).message } });
      s.cancelDraft();
      return;
    }
  }
  animationImportStore.setState({ pending: { ...pending, previewProblem: problem } });
  if (!state) {
    s.cancelDraft();
    s.setPlayback(pending.playback);
    return;
  }
  s.setDraft(`Preview ${pending.motion.clips[first].name}`, state);
  const clip = s.edit.rig.clips.length;
  const { playback } = editorStore.getState();
  editorStore.getState().setPlayback({ clip, playing: true, time: playback.clip === clip ? playback.time : 0 });
}

function update(patch: Partial<PendingImport>): void {
  const pending = animationImportStore.getState().pending;
  if (!pending) return;
  animationImportStore.setState({ pending: { ...pending, ...patch } });
  preview();
}

export function setImportOptions(patch: Partial<Pick<PendingImport, 'inPlace' | 'plantFeet'>>): void {
  update(patch);
}

export function chooseClip(index: number, on: boolean): void {
  const pending = animationImportStore.getState().pending;
  if (!pending) return;
  update({ chosen: pending.chosen.map((c, i) => (i === index ? on : c)) });
}

/**
 * The target bone follows `source` (null: it keeps its rest pose relative to its parent). A source bone drives
 * one target bone: the pair it was in before is cleared.
 */
export function setBonePair(target: string, source: string | null): void {
  const pending = animationImportStore.getState().pending;
  if (!pending) return;
  const map: Record<string, string> = {};
  for (const [t, s] of Object.entries(pending.map)) if (t !== target && s !== source) map[t] = s;
  if (source !== null) map[target] = source;
  update({ map });
}

/** The map as JSON: {target bone: source bone}, the file `rig retarget --map FILE` reads. */
export function boneMapJson(map: BoneMap): string {
  return JSON.stringify(map, null, 2) + '\n';
}

/** Reads a saved map (as `rig retarget --map` does); a map that does not fit both skeletons changes nothing. */
export function loadBoneMap(text: string): boolean {
  const pending = animationImportStore.getState().pending;
  if (!pending) return false;
  let map: BoneMap;
  try {
    map = readBoneMap(JSON.parse(text), pending.motion.skeleton, editorStore.getState().edit.rig.skeleton);
  } catch (error) {
    editorStore.getState().showError(`Cannot load the bone map: ${(error as Error).message}`);
    return false;
  }
  update({ map });
  editorStore.getState().setStatus(`Bone map loaded: ${Object.keys(map).length} pairs`);
  return true;
}

function close(pending: PendingImport): void {
  animationImportStore.setState({ pending: null });
  const s = editorStore.getState();
  s.cancelDraft();
  s.setPlayback(pending.playback);
}

export function cancelAnimationImport(): void {
  const pending = animationImportStore.getState().pending;
  if (pending) close(pending);
  editorStore.getState().setStatus('Import animations cancelled');
}

/** Appends the chosen clips retargeted (one undo step) and makes the first of them the timeline's clip. */
export function applyAnimationImport(): boolean {
  const pending = animationImportStore.getState().pending;
  if (!pending) return false;
  const clips = pending.motion.clips.filter((_, i) => pending.chosen[i]);
  if (clips.length === 0) return fail('Choose at least one clip to import');
  close(pending);
  const { motion, map, inPlace, plantFeet } = pending;
  const s = editorStore.getState();
  const first = s.edit.rig.clips.length;
  const command = retargetClipsCommand(motion.skeleton, clips, map, { inPlace, plantFeet });
  if (!s.run(command)) return false;
  pickClip(first);
  editorStore.getState().setStatus(`${command.label} from ${motion.name}: ${Object.keys(map).length} bones mapped`);
  return true;
}
