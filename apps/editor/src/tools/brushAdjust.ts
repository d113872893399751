// F / Shift+F in Weight Paint mode: moving the mouse sets the brush radius / strength; it ends as every modal
// tool does (ModalTool): a click in the view or Enter keeps the value, Esc, a click elsewhere, Tab or a mode switch
// puts it back. Settings are not in the document, so there is no undo step either way.
import { clampRadius, clampUnit } from '../paint/paintSettings';
import { ModalTool } from './modalTool';
import type { Handled, ToolPointerEvent } from './stateNode';

export type BrushSetting = 'radius' | 'strength';

export class BrushAdjust extends ModalTool {
  readonly id = 'brushAdjust';
  private kind: BrushSetting = 'radius';
  private startX = 0;
  private startValue = 0;

  protected begin(info: unknown): void {
    this.kind = info as BrushSetting;
    const p = this.session.deps.paint.getState();
    this.startX = this.session.input.pointer.clientX;
    this.startValue = this.kind === 'radius' ? p.radiusPx : p.strength;
    this.store.setStatus(
      this.kind === 'strength'
        ? 'Brush strength: move the mouse; click or Enter to confirm, Esc to cancel'
        : 'Brush radius: move the mouse; click or Enter to confirm, Esc to cancel',
    );
  }

  override onPointerMove(e: ToolPointerEvent): Handled {
    const dx = e.clientX - this.startX;
    const p = this.session.deps.paint.getState();
    if (this.kind === 'radius') p.set({ radiusPx: clampRadius(this.startValue + dx) });
    else p.set({ strength: Math.round(clampUnit(this.startValue + dx / 200) * 100) / 100 });
    return false;
  }

  override onPointerUp(): Handled {
    return true;
  }

  protected commit(): void {}

  protected restore(): void {
    const p = this.session.deps.paint.getState();
    p.set(this.kind === 'radius' ? { radiusPx: this.startValue } : { strength: this.startValue });
  }
}
