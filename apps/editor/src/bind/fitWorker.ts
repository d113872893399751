// The automatic skeleton fit off the main thread, as bindWorker.ts runs the automatic weights: one request per
// worker; cancelling terminates it.
/// <reference lib="webworker" />
import { handleFit, type FitReply, type FitRequest } from '../commands/fitCommands';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const reply = (message: FitReply) => scope.postMessage(message);

scope.onmessage = (event: MessageEvent<FitRequest>) => {
  reply(handleFit(event.data, (done) => reply({ type: 'progress', done })));
};
