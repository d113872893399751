// Entry of a heat-solve worker in the browser: one of the pool that solves the bones' heat systems of
// Automatic weights (packages/skeleton's HeatSolvePool); it only wires messages to the skeleton's handler.
/// <reference lib="webworker" />
import { createHeatWorkerHandler, type HeatRequest } from '@bonework/skeleton';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const handle = createHeatWorkerHandler();
scope.onmessage = (event: MessageEvent<HeatRequest>) => {
  const answer = handle(event.data);
  if (answer) scope.postMessage(answer.reply, answer.transfer);
};
