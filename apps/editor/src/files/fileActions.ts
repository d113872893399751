// File actions of the toolbar and the drop target: open, new, revert, export, and the first start.
// Anything that would drop unsaved changes asks first.
import { emptyDocument } from '../model/editState';
import { documentNameOf, type FileSet, type NamedBytes } from '../model/fileSet';
import { editorStore } from '../store/store';
import { loadSession } from './autosave';
import { showDamagedSession } from './damagedSession';
import { warningTexts } from './messages';
import { ImportCancelled, importInWorker } from './importInWorker';
import type { ImportStage } from './importProtocol';
import {
  exportFiles,
  importErrorMessage,
  noModelAmong,
  otherModelFiles,
  readFiles,
  type ExportFormat,
  type OpenedModel,
} from './gltfFiles';
import { downloadBlob } from './download';

const store = editorStore;

/** The sample opened on first start (public/models/Fox.glb), relative to the page so any sub-path works. */
export const SAMPLE_URL = 'models/Fox.glb';

async function confirmDiscard(action: string): Promise<boolean> {
  const s = store.getState();
  if (!s.isDirty()) return true;
  return s.confirm({
    title: 'Discard unsaved changes?',
    message: `"${s.edit.rig.name}" has changes that were not exported. ${action} will discard them.`,
    confirmLabel: 'Discard changes',
  });
}

/** The open in progress: a newer one cancels it (the last file chosen is the one that opens). */
let runningImport: { cancel(): void } | null = null;

const STAGE_PROGRESS: Record<ImportStage, { progress: number; doing: string }> = {
  loading: { progress: 0.55, doing: 'starting the reader' },
  reading: { progress: 0.65, doing: 'checking and reading the file' },
  sending: { progress: 0.9, doing: 'building the scene' },
};

/** Imports a file set in the import worker, the progress bar following its stages. */
async function importWithProgress(set: FileSet): Promise<OpenedModel> {
  runningImport?.cancel();
  const job = importInWorker(set, (stage) => {
    if (runningImport !== job) return;
    store.getState().setProgress(STAGE_PROGRESS[stage].progress);
    store.getState().setStatus(`Opening ${set.name}… (${STAGE_PROGRESS[stage].doing})`);
  });
  runningImport = job;
  try {
    return await job.result;
  } finally {
    if (runningImport === job) runningImport = null;
  }
}

/** Opens a file set; on a bad file the banner shows gltf-io's message and the open document stays. */
async function openSet(set: FileSet): Promise<boolean> {
  const s = store.getState();
  s.setProgress(0.5);
  s.setStatus(`Opening ${set.name}…`);
  try {
    const result = await importWithProgress(set);
    performance.mark('bonework:imported');
    // A task of its own for building the scene: receiving a huge model is one already.
    await new Promise<void>((resolve) => setTimeout(resolve, 0));
    store.getState().load(result.document, result.source, set);
    store.getState().showWarnings(warningTexts(result.warnings));
    const others = otherModelFiles(set);
    store
      .getState()
      .setStatus(
        `Opened ${set.name}` +
          (result.warnings.length
            ? ` with ${result.warnings.length} warning${result.warnings.length > 1 ? 's' : ''} (shown above)`
            : '') +
          (others.length ? `; ${others.join(', ')} not opened (one model at a time)` : ''),
      );
    store.getState().requestFrame('all');
    store.getState().setProgress(null);
    return true;
  } catch (error) {
    if (error instanceof ImportCancelled) return false; // a newer open took over, with its own progress
    store.getState().setProgress(null);
    await showOpenError(error, set.files.find((f) => /\.(glb|gltf|fbx)$/i.test(f.name))?.name ?? set.name);
    return false;
  }
}

async function showOpenError(error: unknown, main: string): Promise<void> {
  const { cause, hint } = await importErrorMessage(error, main);
  store.getState().showError(cause, hint);
  store.getState().setStatus(`Could not open ${main}`);
}

/** The samples shipped in public/models, by what they show. */
export const SAMPLES = {
  fox: { label: 'Rigged sample (Fox)', url: SAMPLE_URL, name: 'Fox', file: 'Fox.glb' },
  unrigged: {
    label: 'Unrigged sample',
    url: 'models/unrigged-humanoid.glb',
    name: 'unrigged-humanoid',
    file: 'unrigged-humanoid.glb',
  },
  apose: {
    label: 'Unrigged sample in A-pose',
    url: 'models/unrigged-humanoid-apose.glb',
    name: 'unrigged-humanoid-apose',
    file: 'unrigged-humanoid-apose.glb',
  },
  layered: {
    label: 'Layered sample (body, jacket, eyes)',
    url: 'models/layered-humanoid.glb',
    name: 'layered-humanoid',
    file: 'layered-humanoid.glb',
  },
} as const;

/** "Open sample": fetches a shipped sample and opens it like a file. */
export async function openSample(kind: keyof typeof SAMPLES): Promise<boolean> {
  const sample = SAMPLES[kind];
  if (!(await confirmDiscard('Opening a sample'))) return false;
  try {
    const response = await fetch(new URL(sample.url, document.baseURI));
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    const bytes = new Uint8Array(await response.arrayBuffer());
    return openSet({ name: sample.name, files: [{ name: sample.file, bytes }] });
  } catch (error) {
    store.getState().showError(`Could not load the sample ${sample.file}: ${(error as Error).message}`);
    return false;
  }
}

/** "Import" / "Open…" / drop: a .glb, a .gltf with its .bin and images, or an .fbx. */
export async function openFiles(files: readonly File[]): Promise<boolean> {
  if (files.length === 0) return false;
  // Files with no model in them open nothing, so there are no changes to discard: say so without asking.
  const names = files.map((f) => f.name);
  const noModel = noModelAmong(names);
  if (noModel) {
    await showOpenError(noModel, documentNameOf(names));
    return false;
  }
  if (!(await confirmDiscard('Opening another file'))) return false;
  store.getState().setProgress(0);
  let set: FileSet;
  try {
    set = await readFiles(files, (f) => store.getState().setProgress(0.5 * f));
  } catch (error) {
    store.getState().setProgress(null);
    store.getState().showError(`Could not read the files: ${(error as Error).message}`);
    return false;
  }
  return openSet(set);
}

export async function newDocument(): Promise<void> {
  if (!(await confirmDiscard('Starting a new document'))) return;
  store.getState().load(emptyDocument(), null, null);
  store.getState().setStatus('New document');
  store.getState().requestFrame('all'); // not the last model's camera, far from the empty grid
}

export async function revertToSaved(): Promise<void> {
  const origin = store.getState().lastOpened;
  if (!origin) {
    store.getState().setStatus('Nothing to revert to: the document was not opened from a file');
    return;
  }
  if (!(await confirmDiscard('Reverting'))) return;
  await openSet(origin);
}

/**
 * Exports and downloads the document, for a preset when one is given (the Export dialog). Resolves to the
 * refusal's message when the export is refused (then nothing is downloaded), else to null.
 */
export async function exportDocument(
  format: ExportFormat,
  preset: Parameters<typeof exportFiles>[3] = {},
  report: 'banner' | 'return' = 'banner',
): Promise<string | null> {
  const s = store.getState();
  try {
    const { files, warnings } = await exportFiles(s.edit.rig, s.source, format, preset);
    for (const file of files) download(file);
    store.getState().markSaved();
    store
      .getState()
      .setStatus(`Exported ${files.map((f) => f.name).join(', ')}` + (warnings.length ? ` (${warnings[0]})` : ''));
    return null;
  } catch (error) {
    const message = `Export failed: ${error instanceof Error ? error.message : String(error)}`;
    if (report === 'banner') store.getState().showError(message);
    return message;
  }
}

function download(file: NamedBytes): void {
  const type = file.name.endsWith('.glb')
    ? 'model/gltf-binary'
    : file.name.endsWith('.gltf')
      ? 'model/gltf+json'
      : 'application/octet-stream';
  downloadBlob(file.name, file.bytes as Uint8Array<ArrayBuffer>, type);
}

/** First start opens the sample; a reload (or a crash) restores the autosaved session instead. */
export async function startSession(): Promise<void> {
  // The sample loads while IndexedDB is asked (most starts that need the sample are first starts); gltf-io loads
  // in the import worker, and on the page only when an export or an error message needs it.
  const sample = fetchSample();
  sample.catch(() => undefined);
  const { session: saved, damaged } = await loadSession();
  performance.mark('bonework:session-checked');
  if (damaged) showDamagedSession(damaged); // set aside: the app starts with the sample and says why
  if (saved) {
    let source = null;
    if (saved.origin) {
      try {
        source = (await importInWorker(saved.origin).result).source;
      } catch {
        source = null; // export then writes the document without the file's extras
      }
    }
    store
      .getState()
      .load(saved.edit, source, saved.origin, { unsaved: saved.dirty, lastOpened: saved.lastOpened ?? saved.origin });
    store.getState().setAutosave({ state: 'restored', at: saved.savedAt ?? null });
    store.getState().setStatus(`Restored ${saved.edit.rig.name} from autosave`);
    store.getState().requestFrame('all'); // the first frame framed the empty document drawn before
    return;
  }
  store.getState().setProgress(0);
  try {
    const bytes = await sample;
    performance.mark('bonework:sample-fetched');
    await openSet({ name: 'Fox', files: [{ name: 'Fox.glb', bytes }] });
  } catch (error) {
    store.getState().setProgress(null);
    store.getState().showError(`Could not load the sample model: ${(error as Error).message}`);
  }
}

async function fetchSample(): Promise<Uint8Array> {
  const response = await fetch(new URL(SAMPLE_URL, document.baseURI));
  if (!response.ok) throw new Error(`HTTP ${response.status}`);
  return new Uint8Array(await response.arrayBuffer());
}
