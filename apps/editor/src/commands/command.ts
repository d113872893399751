// A command is one undoable edit: a pure function from one EditState to the next.
// History keeps the states before and after (see store/history.ts), so commands need no inverse.
import type { EditState } from '../model/editState';

export interface Command {
  /** Shown in the Undo/Redo tooltips and the status bar, e.g. `Rename "Hip" to "Pelvis"`. */
  readonly label: string;
  apply(state: EditState): EditState;
}

export type CommandErrorCode =
  | 'root-joint' // a root bone that deforms a mesh cannot be deleted: its vertices would follow nothing
  | 'carries-mesh'; // a bone that carries a mesh cannot be deleted: the mesh would lose its place

/** An edit that the document refuses; the message is shown to the user as is. */
export class CommandError extends Error {
  override readonly name = 'CommandError';
  constructor(
    readonly code: CommandErrorCode,
    message: string,
  ) {
    super(message);
  }
}
