// Weight transfer (packages/skeleton's transferWeights) off the main thread: the nearest-point search and the
// inpainting take seconds on a big mesh. One request per worker; cancelling terminates it.
/// <reference lib="webworker" />
import { transferWeights } from '@bonework/skeleton';
import type { BindReply, TransferRequest } from './bindProtocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const reply = (message: BindReply, transfer: Transferable[] = []) => scope.postMessage(message, transfer);

scope.onmessage = (event: MessageEvent<TransferRequest>) => {
  try {
    const { source, target, bind } = event.data.plan;
    const { weights } = transferWeights(source, target, {
      influences: bind.influences, // the document's limit
      onProgress: (done, total) => reply({ type: 'progress', bone: done, count: total }),
    });
    reply({ type: 'done', weights }, [weights.joints.buffer, weights.weights.buffer]);
  } catch (error) {
    reply({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
};
