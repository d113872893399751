// Markers mode of the automatic fit, as Mixamo asks for them: the user places chin, wrists, elbows, knees and
// groin on the mesh in the front view, then Fit humanoid places those joints exactly there. Markers and the
// last fit's confidence are UI state: never in the document, its history or the autosave.
import { createStore, useStore } from 'zustand';
import type { FitMarkers, SkeletonFit, Vec3 } from '@bonework/skeleton';

export type MarkerKey = keyof FitMarkers;

/** Mixamo's order: the head first, then down the body. */
export const MARKERS: readonly { readonly key: MarkerKey; readonly label: string; readonly joint: string }[] = [
  { key: 'chin', label: 'Chin', joint: 'Head' },
  { key: 'wristL', label: 'Left wrist', joint: 'Hand.L' },
  { key: 'wristR', label: 'Right wrist', joint: 'Hand.R' },
  { key: 'elbowL', label: 'Left elbow', joint: 'LowerArm.L' },
  { key: 'elbowR', label: 'Right elbow', joint: 'LowerArm.R' },
  { key: 'kneeL', label: 'Left knee', joint: 'LowerLeg.L' },
  { key: 'kneeR', label: 'Right knee', joint: 'LowerLeg.R' },
  { key: 'groin', label: 'Groin', joint: 'Hips' },
];

/** Below this the fit guessed a joint from proportions rather than seeing it (see fitSkeleton's confidence). */
export const LOW_CONFIDENCE = 0.5;

export interface JointConfidence {
  readonly name: string;
  readonly confidence: number;
}

interface MarkersState {
  /** Markers mode is on: clicks on the mesh place markers instead of bones. */
  open: boolean;
  /** The marker the next click on the mesh places (null: none). */
  placing: MarkerKey | null;
  markers: FitMarkers;
  /** The last fit's joints and how sure it was of each (null before a fit). */
  confidence: readonly JointConfidence[] | null;
  openMarkers(): void;
  closeMarkers(): void;
  setPlacing(key: MarkerKey | null): void;
  /** Puts `key` at `at`; a click placing a marker then moves on to the next one not yet placed. */
  place(key: MarkerKey, at: Vec3, advance?: boolean): void;
  remove(key: MarkerKey): void;
  fitted(fit: SkeletonFit | null): void;
}

const firstUnplaced = (markers: FitMarkers, after?: MarkerKey): MarkerKey | null => {
  const start = after ? MARKERS.findIndex((m) => m.key === after) + 1 : 0;
  return MARKERS.slice(start).find((m) => !markers[m.key])?.key ?? null;
};

export const markersStore = createStore<MarkersState>()((set, get) => ({
  open: false,
  placing: null,
  markers: {},
  confidence: null,
  openMarkers: () => set({ open: true, placing: get().placing ?? firstUnplaced(get().markers) }),
  closeMarkers: () => set({ open: false, placing: null }),
  setPlacing: (placing) => set({ placing }),
  place: (key, at, advance = false) => {
    const markers = { ...get().markers, [key]: at };
    set({ markers, placing: advance ? firstUnplaced(markers, key) : get().placing });
  },
  remove: (key) => {
    const markers = { ...get().markers };
    delete markers[key];
    set({ markers });
  },
  fitted: (fit) =>
    set({ confidence: fit ? fit.joints.map((j) => ({ name: j.name, confidence: j.confidence })) : null }),
}));

export function useMarkers<T>(selector: (s: MarkersState) => T): T {
  return useStore(markersStore, selector);
}

/** Whether any marker is placed (Fit then uses them). */
export function hasMarkers(markers: FitMarkers): boolean {
  return MARKERS.some((m) => markers[m.key] !== undefined);
}
