// What the history records: the rig document plus the pose the user set by hand.
// Both are immutable plain data, so a snapshot is a pointer and undo is a pointer swap
// (structural sharing: an edit copies only the objects on the path to what changed).
import type { RigDocument, Transform } from '@bonework/skeleton';

/** Local pose transforms set by hand in Pose mode, by bone name; bones not listed stay at rest or follow the clip. */
export type PoseEdits = Readonly<Record<string, Transform>>;

export interface EditState {
  readonly rig: RigDocument;
  readonly pose: PoseEdits;
}

export function editStateOf(rig: RigDocument): EditState {
  return { rig, pose: {} };
}

/** An empty document, for "New". */
export { emptyRigDocument as emptyDocument } from '@bonework/skeleton';
