// Orbiting: a drag with the left or middle button turns the camera about the selection (else its target), with the right button or
// Shift+middle it pans; the wheel zooms (the root). A left press released within a few pixels is a click: the
// mode's onClick gets it (select, add a bone).
import type { ModeState } from './modeState';
import { StateNode, type Handled, type ToolPointerEvent } from './stateNode';

/** CSS pixels a press may move and still count as a click. */
export const CLICK_SLOP = 4;

export class Orbiting extends StateNode {
  readonly id = 'orbiting';
  private pointerId = -1;
  private button = 0;
  private pan = false;
  private start = { x: 0, y: 0 };
  private last = { x: 0, y: 0 };
  private pivot: [number, number, number] | null = null;

  override onEnter(info: unknown): void {
    const e = info as ToolPointerEvent;
    this.pointerId = e.pointerId;
    this.button = e.button;
    this.pan = e.button === 2 || (e.button === 1 && e.shift);
    this.start = { x: e.x, y: e.y };
    this.last = { x: e.clientX, y: e.clientY };
    this.pivot = this.session.selectionCentre(); // the view turns around the selection
    this.session.input.capture(e.pointerId);
  }

  override onExit(): void {
    this.session.input.release(this.pointerId);
  }

  override onPointerMove(e: ToolPointerEvent): Handled {
    if (e.pointerId !== this.pointerId) return false;
    const dx = e.clientX - this.last.x;
    const dy = e.clientY - this.last.y;
    this.last = { x: e.clientX, y: e.clientY };
    const camera = this.session.deps.renderer.camera;
    if (this.pan) camera.pan(dx, dy, this.session.deps.surface.height);
    else {
      const { session } = this;
      if (session.autoPerspective && (dx || dy)) {
        session.autoPerspective = false; // orbiting out of a numpad view: back to perspective, as in Blender
        session.deps.store.getState().setView({ orthographic: false });
      }
      camera.orbit(dx, dy, this.pivot ?? undefined);
    }
    this.session.schedule();
    return false; // the pointer's position is tracked by others too (the brush circle)
  }

  override onPointerUp(e: ToolPointerEvent): Handled {
    if (e.pointerId !== this.pointerId) return false;
    const click =
      this.button === 0 && e.button === 0 && Math.hypot(e.x - this.start.x, e.y - this.start.y) <= CLICK_SLOP;
    const mode = this.parent as ModeState;
    this.back();
    if (click) mode.onClick?.(e);
    return true;
  }
}
