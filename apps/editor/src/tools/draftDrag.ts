// A modal drag that edits the document (G/R/S, joint moves): every mouse move over the viewport sets the store's
// draft from the offset since the drag began; confirming commits the draft as one undo step, cancelling drops it.
// The mouse leaving the viewport on its way to a panel does not move anything, so what is shown is never a
// far-away value. A draft ended or replaced elsewhere (a file opened) just ends the drag.
import type { EditState } from '../model/editState';
import type { EditorStore } from '../store/store';
import { ModalTool } from './modalTool';
import type { Handled, ToolPointerEvent } from './stateNode';

export abstract class DraftDrag extends ModalTool {
  /** The undo step's label (and the draft's). */
  protected title = '';
  /** Said in the status bar when cancelled: "<cancelName> cancelled". */
  protected cancelName = '';
  private origin = { x: 0, y: 0 };
  /** Whether the draft is shown yet (a store change while the tool prepares it is not the draft ending). */
  private drafting = false;

  override onEnter(info?: unknown): void {
    this.drafting = false;
    super.onEnter(info);
  }

  /** The document for a mouse offset of (dx, dy) CSS pixels since the drag began. */
  protected abstract stateAt(dx: number, dy: number): EditState;

  /** Shows the first draft and says how the drag ends. */
  protected startDraft(title: string, cancelName: string, first: EditState): void {
    this.title = title;
    this.cancelName = cancelName;
    const { clientX, clientY } = this.session.input.pointer;
    this.origin = { x: clientX, y: clientY };
    this.store.setDraft(title, first);
    this.drafting = true;
    this.store.setStatus(
      `${title}: move the mouse; click in the view or Enter to confirm, Esc or a click elsewhere cancels`,
    );
  }

  override onPointerMove(e: ToolPointerEvent): Handled {
    if (e.inside) this.store.setDraft(this.title, this.stateAt(e.clientX - this.origin.x, e.clientY - this.origin.y));
    return false;
  }

  override onPointerUp(): Handled {
    return true;
  }

  protected commit(): void {
    this.store.commitDraft();
  }

  protected restore(): void {
    const s = this.store;
    if (s.draft?.label !== this.title) return;
    s.cancelDraft();
    s.setStatus(`${this.cancelName} cancelled`);
  }

  override onStoreChange(s: EditorStore): void {
    if (this.drafting && s.draft?.label !== this.title) this.end();
  }
}
