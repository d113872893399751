// Bone heat on every core: the per-bone systems of a bind (prepareHeatSystems) are solved by a pool of
// workers, one bone per worker at a time, from one queue that several binds (several meshes) share, so a
// small mesh's bones fill the gaps of a large one. The pool only solves what it is given; preparing the
// systems and finishing the weights stay with the caller (computeAutomaticWeightsInPool), so that the
// result is exactly the single-threaded bind's (the same solutions, offered in the same bone order).
// Environment-neutral: the caller's `spawn` makes a Web Worker or a worker_threads Worker (HeatWorker).
import type { SkinWeights } from '../mesh/mesh.types';
import { prepareHeatSystems, type BoneSolution, type HeatSystems } from './automatic';
import { CancelledError } from './errors';
import type { HeatReply, HeatWorker } from './heatProtocol';
import type { AutomaticWeightsOptions, BindInput, CancelSignal } from './weights.types';

export interface HeatSolveOptions {
  /** Called as bones finish: (finished - 1, boneCount), so the last call is (boneCount - 1, boneCount). */
  onProgress?(boneIndex: number, boneCount: number): void;
  /** Polled as bones finish; when set, the solve rejects with a {@link CancelledError}. */
  signal?: CancelSignal;
}

interface Problem {
  readonly id: number;
  readonly systems: HeatSystems;
  readonly solutions: (BoneSolution | undefined)[];
  readonly options: HeatSolveOptions;
  finished: number;
  settled: boolean;
  resolve(solutions: BoneSolution[]): void;
  reject(error: Error): void;
}

interface Slot {
  readonly worker: HeatWorker;
  readonly loaded: Set<number>;
  task: { problem: Problem; bone: number } | null;
}

/** The worker count for this machine: navigator.hardwareConcurrency where there is one, else 1. */
export function defaultHeatPoolSize(): number {
  const cores = (globalThis as { navigator?: { hardwareConcurrency?: number } }).navigator?.hardwareConcurrency;
  return Math.max(1, Math.floor(cores ?? 1));
}

export class HeatSolvePool {
  private readonly slots: Slot[] = [];
  private readonly queue: { problem: Problem; bone: number }[] = [];
  private nextId = 1;
  private closed = false;

  /** Up to `size` workers, spawned as work arrives. */
  constructor(
    private readonly spawn: () => HeatWorker,
    readonly size: number = defaultHeatPoolSize(),
  ) {
    if (!(size >= 1)) throw new RangeError(`a heat pool needs at least one worker (got ${size})`);
  }

  /** Every bone's solution of `systems`, in bone order. */
  solve(systems: HeatSystems, options: HeatSolveOptions = {}): Promise<BoneSolution[]> {
    if (this.closed) return Promise.reject(new Error('the heat pool is closed'));
    return new Promise((resolve, reject) => {
      const problem: Problem = {
        id: this.nextId++,
        systems,
        solutions: new Array<BoneSolution | undefined>(systems.boneCount),
        options,
        finished: 0,
        settled: false,
        resolve,
        reject,
      };
      if (systems.boneCount === 0) return resolve([]);
      for (let bone = 0; bone < systems.boneCount; bone++) this.queue.push({ problem, bone });
      this.dispatch();
    });
  }

  /** Terminates every worker; solves still running reject. */
  close(): void {
    this.closed = true;
    for (const slot of this.slots) {
      slot.worker.terminate();
      if (slot.task) this.fail(slot.task.problem, new Error('the heat pool was closed'));
    }
    for (const { problem } of this.queue) this.fail(problem, new Error('the heat pool was closed'));
    this.queue.length = 0;
    this.slots.length = 0;
  }

  private dispatch(): void {
    while (this.queue.length > 0) {
      let slot = this.slots.find((s) => s.task === null);
      if (!slot && this.slots.length < this.size) slot = this.addSlot();
      if (!slot) return;
      const task = this.queue.shift()!;
      if (task.problem.settled) continue;
      if (!slot.loaded.has(task.problem.id)) {
        slot.worker.post({ type: 'load', id: task.problem.id, systems: task.problem.systems });
        slot.loaded.add(task.problem.id);
      }
      slot.task = task;
      slot.worker.post({ type: 'solve', id: task.problem.id, bone: task.bone });
    }
  }

  private addSlot(): Slot {
    const slot: Slot = { worker: this.spawn(), loaded: new Set(), task: null };
    slot.worker.listen(
      (reply) => this.onReply(slot, reply),
      (message) => this.onFailure(slot, message),
    );
    this.slots.push(slot);
    return slot;
  }

  private onReply(slot: Slot, reply: HeatReply): void {
    const task = slot.task;
    slot.task = null;
    if (task && !task.problem.settled) {
      const problem = task.problem;
      if (reply.type === 'error') this.fail(problem, new Error(`bone ${reply.bone}: ${reply.message}`));
      else if (problem.options.signal?.aborted) this.fail(problem, new CancelledError(problem.finished));
      else {
        problem.solutions[reply.solution.bone] = reply.solution;
        problem.finished++;
        problem.options.onProgress?.(problem.finished - 1, problem.systems.boneCount);
        if (problem.finished === problem.systems.boneCount)
          this.settle(problem, () => problem.resolve(problem.solutions as BoneSolution[]));
      }
    }
    this.dispatch();
  }

  /** A worker died: what it was solving fails, and it is replaced by a fresh one when needed. */
  private onFailure(slot: Slot, message: string): void {
    const index = this.slots.indexOf(slot);
    if (index < 0) return; // already closed or replaced (a terminated worker reports its exit)
    slot.worker.terminate();
    this.slots.splice(index, 1);
    if (slot.task) this.fail(slot.task.problem, new Error(`a heat worker failed: ${message}`));
    this.dispatch();
  }

  private fail(problem: Problem, error: Error): void {
    this.settle(problem, () => problem.reject(error));
  }

  private settle(problem: Problem, done: () => void): void {
    if (problem.settled) return;
    problem.settled = true;
    for (const slot of this.slots) {
      if (slot.loaded.delete(problem.id)) slot.worker.post({ type: 'unload', id: problem.id });
    }
    done();
  }
}

/**
 * computeAutomaticWeights with the bones solved in `pool`: the same weights, bit for bit. Several calls may
 * run at once (one per mesh); their bones share the pool's queue.
 */
export async function computeAutomaticWeightsInPool(
  given: BindInput,
  pool: HeatSolvePool,
  options: AutomaticWeightsOptions = {},
): Promise<SkinWeights> {
  const { systems, finish } = prepareHeatSystems(given, options);
  if (options.signal?.aborted) throw new CancelledError(0);
  const solutions = await pool.solve(systems, { onProgress: options.onProgress, signal: options.signal });
  return finish(solutions);
}
