// Starts a Node heat-solve worker: worker threads do not inherit the tsx loader of the process that spawns
// them, so this plain-JS entry registers it in the thread first, then loads the TypeScript entry.
import { register } from 'tsx/esm/api';

register();
await import('./nodeHeatWorker.ts');
