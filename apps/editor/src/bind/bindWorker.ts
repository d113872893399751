// The automatic bind (bone heat and/or geodesic voxels, packages/skeleton's bind pipeline) off the main thread, so the editor stays
// responsive. One request per worker; cancelling terminates the worker (the solver is synchronous in here).
/// <reference lib="webworker" />
import { edits } from '@bonework/skeleton';
import type { BindReply, BindRequest } from './bindProtocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const reply = (message: BindReply, transfer: Transferable[] = []) => scope.postMessage(message, transfer);

scope.onmessage = (event: MessageEvent<BindRequest>) => {
  try {
    const weights = edits.bindWeights(event.data.target, event.data.method, {
      onProgress: (bone, count) => reply({ type: 'progress', bone, count }),
    });
    reply({ type: 'done', weights }, [weights.joints.buffer, weights.weights.buffer]);
  } catch (error) {
    reply({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
};
