// The viewport's single input tracker: where the pointer is, whether it is over the viewport, which buttons and
// modifiers are down, and which pointer the viewport has captured. Tools read it instead of keeping their own.
import type { Surface } from './deps';
import type { ToolKeyEvent, ToolPointerEvent } from './stateNode';

export class InputTracker {
  /** The last pointer position, in client (page) and canvas CSS pixels. */
  readonly pointer = { clientX: 0, clientY: 0, x: 0, y: 0 };
  /** Whether the pointer is over the viewport. */
  over = false;
  readonly buttons = new Set<number>();
  readonly modifiers = { shift: false, ctrl: false, alt: false };
  /** The pointer captured by the viewport (an orbit, a stroke), or null. */
  captured: number | null = null;

  private readonly listeners = new Set<() => void>();

  constructor(private readonly surface: Surface) {}

  /** Calls `listener` after every pointer move, press, release, enter and leave; returns the unsubscribe. */
  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Tells the listeners (the session calls it once the tools have had the event). */
  changed(): void {
    for (const listener of this.listeners) listener();
  }

  /** Updates the tracker from a pointer event; `pressed` says whether a button went down or up. */
  track(e: ToolPointerEvent, pressed?: boolean): void {
    Object.assign(this.pointer, { clientX: e.clientX, clientY: e.clientY, x: e.x, y: e.y });
    this.trackModifiers(e);
    if (pressed === true) this.buttons.add(e.button);
    if (pressed === false) this.buttons.delete(e.button);
  }

  trackModifiers(e: ToolPointerEvent | ToolKeyEvent): void {
    Object.assign(this.modifiers, { shift: e.shift, ctrl: e.ctrl, alt: e.alt });
  }

  capture(pointerId: number): void {
    this.captured = pointerId;
    this.surface.capturePointer(pointerId);
  }

  release(pointerId: number): void {
    if (this.captured === pointerId) this.captured = null;
    this.surface.releasePointer(pointerId);
  }
}
