// Runs a bind for every mesh of the document and commits the result as one undo step.
// Automatic weights run in a Web Worker with progress per bone and can be cancelled; the fast binds run here.
import type { SkinWeights } from '@bonework/skeleton';
import {
  applyBindIn,
  bindableInstances,
  BIND_LABELS,
  bindTargetOf,
  quickWeights,
  type BindKind,
  type BindTarget,
} from '../commands/bindCommands';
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

/** Automatic weights of one target in a fresh worker; `onBone` after every bone solved. */
function automaticInWorker(target: BindTarget, onBone: () => void): { result: Promise<SkinWeights>; cancel(): void } {
  const worker = new Worker(new URL('./bindWorker.ts', import.meta.url), { type: 'module' });
  let reject: (e: Error) => void = () => undefined;
  const result = new Promise<SkinWeights>((resolve, fail) => {
    reject = fail;
    worker.onmessage = (event: MessageEvent<BindReply>) => {
      const m = event.data;
      if (m.type === 'progress') onBone();
      else {
        worker.terminate();
        if (m.type === 'done') resolve(m.weights);
        else fail(new Error(m.message));
      }
    };
    worker.onerror = (event) => {
      worker.terminate();
      fail(new Error(event.message || 'the bind worker failed'));
    };
  });
  const request: BindRequest = { target };
  worker.postMessage(request);
  return {
    result,
    cancel: () => {
      worker.terminate();
      reject(new BindCancelled('cancelled'));
    },
  };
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
