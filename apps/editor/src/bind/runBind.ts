// Runs one bind over every mesh of the document together and commits the result as one undo step.
// Automatic weights run in a Web Worker with progress per bone and can be cancelled; the fast binds run here.
// The automatic skeleton fit (runFit) runs the same way, in its own worker, with the same progress bar and Cancel.
import type { FitKind, SkinWeights } from '@bonework/skeleton';
import {
  applyBindGroupIn,
  bindableInstances,
  BIND_LABELS,
  bindGroupOf,
  quickWeights,
  type BindGroup,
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
import { transferCommand, transferLabel, transferPlanOf } from '../commands/transferCommands';
import type { EditState } from '../model/editState';
import { editorStore } from '../store/store';
import { rigOptionsStore } from '../rigging/rigOptions';
import type { BindReply, BindRequest, TransferRequest, WeightsMethod } from './bindProtocol';
import { bindStore } from './bindState';
import { markersStore } from '../fit/markersState';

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

/** Automatic weights of one target in a fresh worker; `onBone(k, count)` after its k-th of `count` steps. */
function automaticInWorker(
  target: BindTarget,
  method: WeightsMethod,
  onBone: (done: number, count: number) => void,
): { result: Promise<SkinWeights>; cancel(): void } {
  const request: BindRequest = { target, method };
  const job = inWorker<BindReply, Extract<BindReply, { type: 'done' }>>(
    () => new Worker(new URL('./bindWorker.ts', import.meta.url), { type: 'module' }),
    request,
    (m) => {
      if (m.type === 'progress') onBone(m.bone + 1, m.count);
    },
  );
  return { result: job.result.then((m) => m.weights), cancel: job.cancel };
}

/**
 * Fits the template of `kind` to the document's meshes in a worker and adds its bones and IK chains as one undo
 * step; a fit that fails shows why and leaves the document as it was. Resolves true when the fit was committed.
 * `replaceLastFit`: when the last undo step is a fit of the same kind, the new fit takes its place (markers mode).
 */
export async function runFit(kind: FitKind, options: FitChoices = {}, replaceLastFit = false): Promise<boolean> {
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
  // Fitting again with markers replaces the fit just made: the fit stays one undo step.
  if (replaceLastFit && editorStore.getState().history.past.at(-1)?.label === FIT_LABELS[kind])
    editorStore.getState().undo();
  const committed = editorStore.getState().run(fitCommand(reply.fit));
  if (committed) markersStore.getState().fitted(reply.fit);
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

/**
 * Binds every mesh of the document with `kind`, all together (one solid, one set of distances: a separate jacket
 * binds with the body under it); resolves true when the bind was committed, as one undo step.
 */
export async function runBind(kind: BindKind): Promise<boolean> {
  const store = editorStore.getState();
  if (cancelRunning || store.draft) return false;
  const start = store.edit;
  let group: BindGroup;
  try {
    const instances = bindableInstances(start.rig);
    if (instances.length === 0) throw new Error('There is no mesh to bind');
    group = bindGroupOf(start.rig, instances);
  } catch (error) {
    store.showError((error as Error).message);
    return false;
  }
  let weights: SkinWeights;
  if (kind !== 'automatic') weights = quickWeights(group.target, kind);
  else {
    const method = rigOptionsStore.getState().weightsMethod;
    // The automatic choice may run both binds, so its worker counts each bone twice (see computeChosenWeights);
    // the bar still counts bones, a step per bone, halves for each of the two passes.
    const passes = method === 'automatic' ? 2 : 1;
    const bones = group.target.input.bones.length;
    const meshes = group.members.length;
    bindStore.setState({ progress: { done: 0, total: bones } });
    editorStore
      .getState()
      .setStatus(meshes > 1 ? `Binding ${meshes} meshes together, ${bones} bones…` : `Binding ${bones} bones…`);
    try {
      const job = automaticInWorker(group.target, method, (k) =>
        bindStore.setState({ progress: { done: k / passes, total: bones } }),
      );
      cancelRunning = job.cancel;
      weights = await job.result;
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
    apply: (state: EditState) => applyBindGroupIn(state, group, weights),
  });
}

/**
 * Gives mesh instance `target` the weights of the bound instance `source` (weight transfer, in a worker with
 * progress and Cancel) as one undo step; bad input shows why and leaves the document as it was. Resolves true
 * when the transfer was committed.
 */
export async function runTransfer(source: number, target: number): Promise<boolean> {
  const store = editorStore.getState();
  if (cancelRunning || store.draft) return false;
  const rig = store.edit.rig;
  let plan: TransferRequest['plan'];
  try {
    plan = transferPlanOf(rig, source, target);
  } catch (error) {
    store.showError(`Transfer weights: ${(error as Error).message}`);
    return false;
  }
  const label = transferLabel(rig, source, target);
  bindStore.setState({ progress: { done: 0, total: 1, task: 'transfer' } });
  store.setStatus(`${label}…`);
  let weights: SkinWeights;
  try {
    const request: TransferRequest = { plan };
    const job = inWorker<BindReply, Extract<BindReply, { type: 'done' }>>(
      () => new Worker(new URL('./transferWorker.ts', import.meta.url), { type: 'module' }),
      request,
      (m) => {
        if (m.type === 'progress')
          bindStore.setState({ progress: { done: m.bone + 1, total: m.count, task: 'transfer' } });
      },
    );
    cancelRunning = job.cancel;
    weights = (await job.result).weights;
  } catch (error) {
    if (error instanceof BindCancelled) editorStore.getState().setStatus('Transfer cancelled');
    else {
      editorStore.getState().showError(`Transfer weights failed: ${(error as Error).message}`);
      editorStore.getState().setStatus('Transfer failed: the document is as it was');
    }
    return false;
  } finally {
    cancelRunning = null;
    bindStore.setState({ progress: null });
  }
  return editorStore.getState().run(transferCommand(plan, weights, label));
}
