// The browser's heat-solve pool: Web Workers (heatSolveWorker.ts) behind packages/skeleton's HeatSolvePool,
// one per core (navigator.hardwareConcurrency). Made where the bind runs (the bind worker may start workers
// of its own), and closed with it: cancelling a bind terminates its pool.
import { defaultHeatPoolSize, HeatSolvePool, type HeatReply, type HeatWorker } from '@bonework/skeleton';

/** A Web Worker as the pool sees it; `start` makes the Worker (so Vite bundles the module it names). */
export function webHeatWorker(start: () => Worker): HeatWorker {
  const worker = start();
  return {
    post: (message) => worker.postMessage(message),
    listen(onReply, onFailure) {
      worker.onmessage = (event: MessageEvent<HeatReply>) => onReply(event.data);
      worker.onerror = (event) => {
        event.preventDefault?.();
        onFailure(event.message || 'the heat worker stopped (out of memory?)');
      };
    },
    terminate: () => worker.terminate(),
  };
}

const startHeatWorker = () =>
  new Worker(new URL('./heatSolveWorker.ts', import.meta.url), { type: 'module', name: 'heat' });

/** A pool of `size` heat workers (default: one per core). */
export function createHeatPool(size = defaultHeatPoolSize()): HeatSolvePool {
  return new HeatSolvePool(() => webHeatWorker(startHeatWorker), size);
}
