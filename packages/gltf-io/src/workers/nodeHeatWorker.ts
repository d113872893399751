// Entry of a Node heat-solve worker (worker_threads): wires its messages to packages/skeleton's handler.
import { parentPort } from 'node:worker_threads';
import { createHeatWorkerHandler, type HeatRequest } from '@bonework/skeleton';

const handle = createHeatWorkerHandler();
parentPort!.on('message', (request: HeatRequest) => {
  const answer = handle(request);
  if (answer) parentPort!.postMessage(answer.reply, answer.transfer);
});
