// The inside of a heat-solve worker: keeps the problems it was sent and solves the bones asked for. The
// worker's entry file (one per environment: apps/editor/src/bind/heatSolveWorker.ts, and
// packages/gltf-io/src/workers/nodeHeatWorker.ts for Node) only wires messages to this.
import { HeatBoneSolver } from './automatic';
import type { HeatReply, HeatRequest } from './heatProtocol';

/** A message handler: each request gives at most one reply (and its transferable buffers). */
export function createHeatWorkerHandler(): (
  request: HeatRequest,
) => { reply: HeatReply; transfer: ArrayBuffer[] } | null {
  const solvers = new Map<number, HeatBoneSolver>();
  return (request) => {
    if (request.type === 'load') {
      solvers.set(request.id, new HeatBoneSolver(request.systems));
      return null;
    }
    if (request.type === 'unload') {
      solvers.delete(request.id);
      return null;
    }
    try {
      const solver = solvers.get(request.id);
      if (!solver) throw new Error(`problem ${request.id} was not loaded`);
      const solution = solver.solve(request.bone);
      return {
        reply: { type: 'solved', id: request.id, solution },
        transfer: [solution.vertices.buffer as ArrayBuffer, solution.values.buffer as ArrayBuffer],
      };
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      return { reply: { type: 'error', id: request.id, bone: request.bone, message }, transfer: [] };
    }
  };
}
