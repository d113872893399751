// What the history records: the rig document plus the pose the user set by hand.
// Both are immutable plain data, so a snapshot is a pointer and undo is a pointer swap
// (structural sharing: an edit copies only the objects on the path to what changed).
import type { RigDocument, RuntimeLayer, Transform } from '@bonework/skeleton';

/** Local pose transforms set by hand in Pose mode, by bone name; bones not listed stay at rest or follow the clip. */
export type PoseEdits = Readonly<Record<string, Transform>>;

export interface EditState {
  readonly rig: RigDocument;
  readonly pose: PoseEdits;
  /**
   * Clip layers played over the active clip (timeline/layers.ts). Kept here, not in the rig: glTF has no layers
   * (export writes plain clips), yet they are the user's work, so they are undone and autosaved with it.
   */
  readonly layers?: readonly RuntimeLayer[];
}

export function editStateOf(rig: RigDocument): EditState {
  return { rig, pose: {} };
}

/** An empty document, for "New". */
export { emptyRigDocument as emptyDocument } from '@bonework/skeleton';
