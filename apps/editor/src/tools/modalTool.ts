// The one rule for how a modal tool ends, shared by every modal tool (G/R/S, joint drags, the brush drag, a stroke).
// Confirm: a left click in the viewport or Enter. Cancel, with the value restored exactly and no undo step: Esc, a
// click with another button, and anything done outside the viewport — a click on a panel (the click still acts),
// Tab (the key still switches mode or moves the focus) or a mode switch (the tool is exited).
import { StateNode, type Handled, type ToolKeyEvent, type ToolPointerEvent } from './stateNode';

export abstract class ModalTool extends StateNode {
  override readonly modal = true;
  /** Set once the tool has confirmed, cancelled or been ended: later events and its exit do nothing more. */
  private done = true;

  override onEnter(info?: unknown): void {
    this.done = false;
    this.begin(info);
  }

  /** Starts the action (sets the draft or remembers the value to restore). */
  protected abstract begin(info: unknown): void;
  /** Puts the value back as it was before the tool began: no undo step. */
  protected abstract restore(): void;
  /** Keeps the result (one undo step where the document changed). */
  protected abstract commit(): void;
  /** A reason not to confirm yet (shown; the tool goes on), or null. */
  protected refuse(): string | null {
    return null;
  }

  confirm(): void {
    if (this.done) return;
    const reason = this.refuse();
    if (reason) return this.store.setStatus(`${reason} (Esc cancels)`);
    this.done = true;
    this.commit();
    this.back();
  }

  cancel(): void {
    if (this.done) return;
    this.done = true;
    this.restore();
    this.back();
  }

  /** Stops without touching anything (what the tool showed was replaced elsewhere, e.g. a file opened). */
  protected end(): void {
    this.done = true;
    this.back();
  }

  override onExit(): void {
    // Exited from outside (a mode switch, the viewport going away): that is a cancel.
    if (this.done) return;
    this.done = true;
    this.restore();
  }

  override onPointerDown(e: ToolPointerEvent): Handled {
    if (!e.inside) return this.cancel(); // not handled: the click goes on to the control
    if (e.button === 0) this.confirm();
    else this.cancel();
    return true;
  }

  override onKeyDown(e: ToolKeyEvent): Handled {
    if (e.key === 'Tab') return this.cancel(); // not handled: the key goes on
    if (e.key === 'Escape') return (this.cancel(), true);
    if (e.key === 'Enter') return (this.confirm(), true);
    return false;
  }
}
