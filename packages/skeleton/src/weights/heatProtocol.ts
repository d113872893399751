// Messages between a HeatSolvePool and its workers: plain data and typed arrays only (structured clone),
// so the same protocol runs over Web Workers and Node's worker_threads.
import type { BoneSolution, HeatSystems } from './automatic';

export type HeatRequest =
  /** Keep `systems` as problem `id` (a worker may hold several: several meshes bind at once). */
  | { readonly type: 'load'; readonly id: number; readonly systems: HeatSystems }
  | { readonly type: 'solve'; readonly id: number; readonly bone: number }
  | { readonly type: 'unload'; readonly id: number };

export type HeatReply =
  | { readonly type: 'solved'; readonly id: number; readonly solution: BoneSolution }
  | { readonly type: 'error'; readonly id: number; readonly bone: number; readonly message: string };

/** The little a pool needs of a worker; Web Workers and worker_threads are adapted to it by the caller. */
export interface HeatWorker {
  post(message: HeatRequest): void;
  /** Sets the one listener for the worker's replies, and for its failure (a crash, an uncaught error). */
  listen(onReply: (reply: HeatReply) => void, onFailure: (message: string) => void): void;
  terminate(): void;
}
