// Weight Paint mode's settings: the brush, the options and the inspected vertex. UI state, never in the
// document or its history (the strokes they produce are).
import { createStore } from 'zustand/vanilla';
import { useStore } from 'zustand';
import type { BlendMode, Falloff, VertexSet } from '@bonework/skeleton';
import type { PaintTarget } from '../commands/paintCommands';

export type PaintTool = 'draw' | 'smooth' | 'sample';
/** What a pen's pressure scales: the brush's strength, its radius, or nothing. */
export type PenPressure = 'strength' | 'radius' | 'off';

export interface PaintSettings {
  readonly tool: PaintTool;
  readonly blend: BlendMode;
  /** Draw's weight: the target of Mix, the amount of Add and Subtract. */
  readonly weight: number;
  /** Screen pixels; converted to world units at the depth under the cursor. */
  readonly radiusPx: number;
  readonly strength: number;
  readonly falloff: Falloff;
  readonly penPressure: PenPressure;
  readonly frontFacesOnly: boolean;
  readonly autoNormalize: boolean;
  readonly xMirror: boolean;
  /** Paint on the rest pose instead of the pose shown at the playhead. */
  readonly restPose: boolean;
  /** Bones whose weights no stroke or tool may change. */
  readonly locked: readonly string[];
  /** The vertex the inspector shows (Alt+click), or null. */
  readonly inspected: { readonly target: PaintTarget; readonly vertex: number } | null;
  /** Vertices a weight report line selected (drawn as marks in Weight Paint mode), or null. */
  readonly selection: VertexSelection | null;
}

/** A weight report line's vertices, per skinned primitive, with the line that chose them. */
export interface VertexSelection {
  readonly label: string;
  readonly parts: VertexSet['parts'];
  readonly count: number;
}

export const DEFAULT_PAINT_SETTINGS: PaintSettings = {
  tool: 'draw',
  blend: 'mix',
  weight: 1,
  radiusPx: 40,
  strength: 0.5,
  falloff: 'smooth',
  penPressure: 'strength',
  frontFacesOnly: true,
  autoNormalize: true,
  xMirror: false,
  restPose: false,
  locked: [],
  inspected: null,
  selection: null,
};

export const paintSettings = createStore<
  PaintSettings & { set(patch: Partial<PaintSettings>): void; toggleLock(bone: string): void }
>()((set, get) => ({
  ...DEFAULT_PAINT_SETTINGS,
  set: (patch) => set(patch),
  toggleLock: (bone) => {
    const locked = get().locked;
    set({ locked: locked.includes(bone) ? locked.filter((b) => b !== bone) : [...locked, bone] });
  },
}));

export function usePaintSettings<T>(
  selector: (s: PaintSettings & { set(patch: Partial<PaintSettings>): void; toggleLock(bone: string): void }) => T,
): T {
  return useStore(paintSettings, selector);
}

export const clampRadius = (px: number) => Math.min(500, Math.max(2, Math.round(px)));
export const clampUnit = (v: number) => Math.min(1, Math.max(0, v));
