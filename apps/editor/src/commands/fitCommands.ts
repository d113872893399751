// The automatic skeleton fit (packages/skeleton's fit/) as editor plumbing: what the fit worker is sent, what
// it does with it (pure, so it runs in Node too), and the command that adds the fitted bones as one undo step.
import {
  edits,
  fitSkeleton,
  fitSurfaces,
  jointsOutside,
  type FitKind,
  type FitOptions,
  type FitSurface,
  type RigDocument,
  type SkeletonFit,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';

/** The fit's template options the editor offers, and the markers placed (plain data: they cross to the worker). */
export type FitChoices = Pick<FitOptions, 'fingers' | 'toes' | 'spine' | 'markers'>;

export interface FitRequest {
  readonly kind: FitKind;
  /** Every primitive of the document at rest, in world space. */
  readonly surfaces: readonly FitSurface[];
  readonly options?: FitChoices;
}

export type FitReply =
  | { readonly type: 'progress'; readonly done: number }
  | { readonly type: 'done'; readonly fit: SkeletonFit; readonly outside: readonly string[] }
  | { readonly type: 'error'; readonly message: string };

export const FIT_LABELS: Record<FitKind, string> = { humanoid: 'Fit humanoid', quadruped: 'Fit quadruped' };

export function fitRequestOf(rig: RigDocument, kind: FitKind, options: FitChoices = {}): FitRequest {
  return { kind, surfaces: fitSurfaces(rig), options };
}

/** Joints the fit guessed rather than saw (confidence under a half): the ones to check or mark by hand. */
export function lowConfidence(fit: SkeletonFit): string[] {
  return fit.joints.filter((j) => j.confidence < 0.5).map((j) => j.name);
}

/** What the fit worker does with one request: the fit and its joints outside the mesh, or why it failed. */
export function handleFit(request: FitRequest, onProgress: (done: number) => void = () => {}): FitReply {
  try {
    const fit = fitSkeleton(request.surfaces, request.kind, { ...request.options, onProgress });
    return { type: 'done', fit, outside: jointsOutside(request.surfaces, fit.joints) };
  } catch (error) {
    return { type: 'error', message: error instanceof Error ? error.message : String(error) };
  }
}

export function applyFitIn(state: EditState, fit: SkeletonFit): EditState {
  return { ...state, rig: edits.applyFit(state.rig, fit) };
}

export const fitCommand = (fit: SkeletonFit): Command => ({
  label: FIT_LABELS[fit.kind],
  apply: (s) => applyFitIn(s, fit),
});
