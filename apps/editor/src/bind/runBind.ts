// Runs a bind for every mesh of the document and commits the result as one undo step.
// Automatic weights run in a Web Worker with progress per bone and can be cancelled; the fast binds run here.
// The automatic skeleton fit (runFit) runs the same way, in its own worker, with the same progress bar and Cancel.
import type { FitKind, SkinWeights } from '@bonework/skeleton';
import {
  applyBindIn,
  bindableInstances,
  BIND_LABELS,
  bindTargetOf,
  quickWeights,
  type BindKind,
  type BindTarget,
} from '../commands/bindCommands';
import {
  fitCommand,
  fitRequestOf,
  FIT_LABELS,
  lowConfidence,
  type FitChoices,
  type FitReply,
} from '../commands/fitCommands';
import type { EditState } from '../model/editState';
import { editorStore } from '../store/store';
import type { BindReply, BindRequest } from './bindProtocol';
import { bindStore } from './bindState';

let cancelRunning: (() => void) | null = null;

/** Stops the automatic bind in progress; the document stays as it was. */
export function cancelBind(): void {
  cancelRunning?.();
}

class BindCancelled extends Error {
  override readonly name = 'BindCancelled';
}

/**
 * One request in a fresh worker (`create` names the worker's module, so Vite bundles it); every reply but the
 * last goes to `onProgress`, the last resolves (`done`) or rejects (`error`).
 */
function inWorker<Reply extends { readonly type: string }, Done extends Reply>(
  create: () => Worker,
  request: unknown,
  onProgress: (m: Reply) => void,
): { result: Promise<Done>; cancel(): void } {
  const worker = create();
  let reject: (e: Error) => void = () => undefined;
  const result = new Promise<Done>((resolve, fail) => {
    reject = fail;
    worker.onmessage = (event: MessageEvent<Reply>) => {
      const m = event.data;
      if (m.type === 'progress') onProgress(m);
      else {
        worker.terminate();
        if (m.type === 'done') resolve(m as Done);
        else fail(new Error((m as unknown as { message: string }).message));
      }
    };
    worker.onerror = (event) => {
      worker.terminate();
      fail(new Error(event.message || 'the worker failed'));
    };
  });
  worker.postMessage(request);
  return {
    result,
    cancel: () => {
      worker.terminate();
      reject(new BindCancelled('cancelled'));
    },
  };
}

/** Automatic weights of one target in a fresh worker; `onBone` after every bone solved. */
function automaticInWorker(target: BindTarget, onBone: () => void): { result: Promise<SkinWeights>; cancel(): void } {
  const request: BindRequest = { target };
  const job = inWorker<BindReply, Extract<BindReply, { type: 'done' }>>(
    () => new Worker(new URL('./bindWorker.ts', import.meta.url), { type: 'module' }),
    request,
    onBone,
  );
  return { result: job.result.then((m) => m.weights), cancel: job.cancel };
}

/**
 * Fits the template of `kind` to the document's meshes in a worker and adds its bones and IK chains as one undo
 * step; a fit that fails shows why and leaves the document as it was. Resolves true when the fit was committed.
 */
export async function runFit(kind: FitKind, options: FitChoices = {}): Promise<boolean> {
  const store = editorStore.getState();
  if (cancelRunning || store.draft) return false;
  const request = fitRequestOf(store.edit.rig, kind, options);
  bindStore.setState({ progress: { done: 0, total: 100, task: 'fit' } });
  store.setStatus(`${FIT_LABELS[kind]}…`);
  let reply: Extract<FitReply, { type: 'done' }>;
  try {
    const job = inWorker<FitReply, Extract<FitReply, { type: 'done' }>>(
      () => new Worker(new URL('./fitWorker.ts', import.meta.url), { type: 'module' }),
      request,
      (m) => {
        if (m.type === 'progress')
          bindStore.setState({ progress: { done: Math.round(100 * m.done), total: 100, task: 'fit' } });
      },
    );
    cancelRunning = job.cancel;
    reply = await job.result;
  } catch (error) {
    if (error instanceof BindCancelled) editorStore.getState().setStatus('Fit cancelled');
    else {
      editorStore.getState().showError(`${FIT_LABELS[kind]} failed: ${(error as Error).message}`);
      editorStore.getState().setStatus('Fit failed: the document is as it was');
    }
    return false;
  } finally {
    cancelRunning = null;
    bindStore.setState({ progress: null });
  }
  const committed = editorStore.getState().run(fitCommand(reply.fit));
  const low = lowConfidence(reply.fit);
  const warnings = [
    ...(reply.outside.length > 0
      ? [`${reply.outside.length} fitted joint(s) outside the mesh: ${reply.outside.join(', ')}`]
      : []),
    ...(low.length > 0 ? [`${low.length} joint(s) placed by proportion, not seen in the mesh: ${low.join(', ')}`] : []),
  ];
  if (committed && warnings.length > 0) editorStore.getState().showWarnings(warnings);
  return committed;
}

/** Binds every mesh of the document with `kind`; resolves true when the bind was committed. */
export async function runBind(kind: BindKind): Promise<boolean> {
  const store = editorStore.getState();
  if (cancelRunning || store.draft) return false;
  const start = store.edit;
  let targets: BindTarget[];
  try {
    const instances = bindableInstances(start.rig);
    if (instances.length === 0) throw new Error('There is no mesh to bind');
    targets = instances.map((i) => bindTargetOf(start.rig, i));
  } catch (error) {
    store.showError((error as Error).message);
    return false;
  }
  const weights: SkinWeights[] = [];
  if (kind !== 'automatic') {
    for (const t of targets) weights.push(quickWeights(t, kind));
  } else {
    const total = targets.reduce((n, t) => n + t.input.bones.length, 0);
    let done = 0;
    bindStore.setState({ progress: { done, total } });
    editorStore.getState().setStatus(`Binding ${total} bones…`);
    try {
      for (const t of targets) {
        const job = automaticInWorker(t, () => bindStore.setState({ progress: { done: ++done, total } }));
        cancelRunning = job.cancel;
        weights.push(await job.result);
      }
    } catch (error) {
      if (error instanceof BindCancelled) editorStore.getState().setStatus('Bind cancelled');
      else {
        editorStore.getState().showError(`Automatic weights failed: ${(error as Error).message}`);
        editorStore.getState().setStatus('Bind failed: the document is as it was'); // not "Binding … bones" forever
      }
      return false;
    } finally {
      cancelRunning = null;
      bindStore.setState({ progress: null });
    }
  }
  return editorStore.getState().run({
    label: BIND_LABELS[kind],
    apply: (state: EditState) => targets.reduce((s, t, k) => applyBindIn(s, t, weights[k]), state),
  });
}
