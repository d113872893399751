// A HeatSolvePool over Node's worker_threads (the `rig` CLI and the benches), one worker per core by
// default. Node-only: not exported from index.ts. The worker runs TypeScript through tsx (see its .boot.mjs).
import { cpus } from 'node:os';
import { Worker } from 'node:worker_threads';
import { HeatSolvePool, type HeatReply, type HeatWorker } from '@bonework/skeleton';

const ENTRY = new URL('./nodeHeatWorker.boot.mjs', import.meta.url);

function spawnNodeHeatWorker(): HeatWorker {
  const worker = new Worker(ENTRY);
  return {
    post: (message) => worker.postMessage(message),
    listen(onReply, onFailure) {
      worker.on('message', (reply: HeatReply) => onReply(reply));
      worker.on('error', (error) => onFailure(error.message));
      worker.on('exit', (code) => code !== 0 && onFailure(`exited with code ${code}`));
    },
    terminate: () => void worker.terminate(),
  };
}

/** A pool of `size` worker threads (default: one per core, os.cpus). Close it when done. */
export function createNodeHeatPool(size = Math.max(1, cpus().length)): HeatSolvePool {
  return new HeatSolvePool(spawnNodeHeatWorker, size);
}
