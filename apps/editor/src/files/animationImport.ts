// "Import animations…": another file's clips (.glb, .gltf, .bvh, .fbx), retargeted onto the open document's skeleton.
// Choosing a file reads it and finds the bone map; the dialog shows the clips and the map for checking, and
// Apply appends the retargeted clips as one undo step. A file that cannot be read or mapped shows the error
// banner and changes nothing.
import { createStore, useStore } from 'zustand';
import { findBoneMap, type BoneMapReport } from '@bonework/skeleton';
import { retargetClipsCommand } from '../commands/retargetCommands';
import { editorStore } from '../store/store';
import { pickClip } from '../timeline/actions';
import { readFiles, readMotion, type Motion } from './gltfFiles';

/** What the Import animations… input accepts. */
export const MOTION_FILE_TYPES = '.glb,.gltf,.bvh,.fbx,.bin,.png,.jpg,.jpeg,.webp,model/gltf-binary,model/gltf+json';

export interface PendingImport {
  readonly motion: Motion;
  readonly report: BoneMapReport;
  readonly inPlace: boolean;
  readonly plantFeet: boolean;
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
  const target = editorStore.getState().edit.rig.skeleton;
  if (target.bones.length === 0)
    return fail(`Cannot import animations from ${shown}: the document has no skeleton (add a template or open a rig)`);
  editorStore.getState().setStatus(`Reading animations from ${shown}…`);
  let motion: Motion;
  try {
    motion = await readMotion(await readFiles(files, () => {}));
  } catch (error) {
    return fail(`Cannot import animations from ${shown}: ${(error as Error).message}`);
  }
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
  animationImportStore.setState({ pending: { motion, report, inPlace: false, plantFeet: false } });
  editorStore.getState().setStatus(`${motion.name}: check the bone map, then Apply`);
  return true;
}

export function setImportOptions(patch: Partial<Pick<PendingImport, 'inPlace' | 'plantFeet'>>): void {
  const pending = animationImportStore.getState().pending;
  if (pending) animationImportStore.setState({ pending: { ...pending, ...patch } });
}

export function cancelAnimationImport(): void {
  animationImportStore.setState({ pending: null });
  editorStore.getState().setStatus('Import animations cancelled');
}

/** Appends the retargeted clips (one undo step), makes the first of them the timeline's clip (in Pose mode if in Edit). */
export function applyAnimationImport(): boolean {
  const pending = animationImportStore.getState().pending;
  if (!pending) return false;
  animationImportStore.setState({ pending: null });
  const { motion, report, inPlace, plantFeet } = pending;
  const s = editorStore.getState();
  const first = s.edit.rig.clips.length;
  const command = retargetClipsCommand(motion.skeleton, motion.clips, report.map, { inPlace, plantFeet });
  if (!s.run(command)) return false;
  pickClip(first);
  // Edit mode shows the rest pose: show the imported motion.
  if (editorStore.getState().mode === 'edit') editorStore.getState().setMode('pose');
  editorStore.getState().setStatus(`${command.label} from ${motion.name}: ${report.mapped.length} bones mapped`);
  return true;
}
