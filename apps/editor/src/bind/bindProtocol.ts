// Messages between the editor and the bind worker. Plain data and typed arrays only (structured clone).
import type { BindTarget, SkinWeights } from '@bonework/skeleton';

export interface BindRequest {
  readonly target: BindTarget;
}

export type BindReply =
  | { readonly type: 'progress'; readonly bone: number; readonly count: number }
  | { readonly type: 'done'; readonly weights: SkinWeights }
  | { readonly type: 'error'; readonly message: string };
