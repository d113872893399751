// Messages between the editor and the bind worker. Plain data and typed arrays only (structured clone).
import type { BindTarget, SkinWeights, TransferPlan } from '@bonework/skeleton';

/** The methods of Automatic weights (see edits.bindWeights): heat with voxels where it bleeds, or either alone. */
export type WeightsMethod = 'automatic' | 'heat' | 'voxel';

export interface BindRequest {
  readonly target: BindTarget;
  readonly method: WeightsMethod;
}

/** A weight transfer (bind/transferWorker.ts); its replies are BindReply's, progress counting joints. */
export interface TransferRequest {
  readonly plan: TransferPlan;
}

export type BindReply =
  | { readonly type: 'progress'; readonly bone: number; readonly count: number }
  | { readonly type: 'done'; readonly weights: SkinWeights }
  | { readonly type: 'error'; readonly message: string };
