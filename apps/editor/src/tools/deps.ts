// What a viewport session is given: everything outside it is passed in, so the tools run in unit tests with a
// fake renderer, picker, surface and clock (apps/editor/test/tools/) and in the app with the real ones.
import type { MeshHit, OrbitCamera, PickSides, RigRuntimeLike, ViewState } from '@bonework/renderer';
import type { RigDocument } from '@bonework/skeleton';
import type { StoreApi } from 'zustand/vanilla';
import type { EditorStore } from '../store/store';
import type { paintSettings } from '../paint/paintSettings';

/** What the viewport asks of the scene under a canvas point (CSS pixels). */
export interface Picker {
  pick(x: number, y: number, runtime: RigRuntimeLike, sides?: PickSides): MeshHit | null;
  pickBone(x: number, y: number, runtime: RigRuntimeLike): string | null;
  /** The bone whose joint (head) is within `radius` CSS pixels. */
  pickJoint(x: number, y: number, runtime: RigRuntimeLike, radius?: number): string | null;
}

/** The part of packages/renderer's Renderer the session drives. */
export interface ViewRenderer {
  readonly camera: OrbitCamera;
  setDocument(doc: RigDocument): void;
  whenReady(): Promise<void>;
  render(runtime: RigRuntimeLike, view: ViewState): void;
  /** Frames the named bones (head to tail, as drawn), `pad` × their size around; false when none is drawn. */
  frameBones(names: readonly string[], runtime: RigRuntimeLike, pad?: number): boolean;
  updateSkinWeights(mesh: number, primitive: number, first?: number, count?: number, doc?: RigDocument): void;
}

/** The element the viewport draws on. */
export interface Surface {
  /** CSS pixels. */
  readonly width: number;
  readonly height: number;
  capturePointer(pointerId: number): void;
  releasePointer(pointerId: number): void;
  focus(): void;
  /** A frame was drawn (the app counts them for its tests and marks the first). */
  drawn(hasMeshes: boolean): void;
}

/** The brush circle of Weight Paint mode, in client (page) pixels; null hides it. */
export interface BrushCursor {
  show(circle: { readonly x: number; readonly y: number; readonly radius: number } | null): void;
}

/** Frames on demand (requestAnimationFrame in the app). */
export interface Clock {
  requestFrame(callback: (now: number) => void): number;
  cancelFrame(id: number): void;
}

export interface SessionDeps {
  readonly renderer: ViewRenderer;
  readonly picker: Picker;
  readonly surface: Surface;
  readonly clock: Clock;
  readonly cursor: BrushCursor;
  readonly store: StoreApi<EditorStore>;
  readonly paint: typeof paintSettings;
}
