// Weight Paint mode: the left button belongs to the brush — a press starts a stroke (PaintStroke), Alt+click
// inspects a vertex (InspectVertex), Shift+click picks a bone, the Sample tool samples a weight (SampleWeight);
// F / Shift+F drag the brush radius / strength (BrushAdjust). The middle and right buttons orbit and pan. The
// brush circle follows the input tracker while the mouse is over the viewport.
import { NOTHING_BOUND } from '../paint/paintViewport';
import { BrushAdjust } from './brushAdjust';
import { InspectVertex } from './inspectVertex';
import { ModeState } from './modeState';
import { Orbiting } from './orbiting';
import { PaintStroke } from './paintStroke';
import { SampleWeight } from './sampleWeight';
import type { Handled, StateNode, ToolKeyEvent, ToolPointerEvent } from './stateNode';
import type { ViewportSession } from './viewportSession';

export class PaintMode extends ModeState {
  readonly id = 'weight-paint';
  private unsubscribe: (() => void)[] = [];

  constructor(session: ViewportSession, parent: StateNode | null) {
    super(session, parent);
    this.adopt([Orbiting, PaintStroke, BrushAdjust, InspectVertex, SampleWeight]);
  }

  override onEnter(): void {
    // Painting on a playing clip would paint a moving target.
    if (this.store.playback.playing) this.store.setPlayback({ playing: false });
    this.unsubscribe = [
      this.session.deps.paint.subscribe(this.placeCursor),
      this.session.input.subscribe(this.placeCursor),
    ];
    this.placeCursor();
  }

  override onExit(): void {
    for (const u of this.unsubscribe.splice(0)) u();
    this.session.deps.cursor.show(null);
  }

  /** The brush circle at the mouse, while it is over the viewport (not for the Sample tool). */
  placeCursor = (): void => {
    const { input, deps } = this.session;
    const p = deps.paint.getState();
    const show = this.active && input.over && p.tool !== 'sample';
    deps.cursor.show(show ? { x: input.pointer.clientX, y: input.pointer.clientY, radius: p.radiusPx } : null);
  };

  override onPointerDown(e: ToolPointerEvent): Handled {
    if (e.button !== 0) return super.onPointerDown(e);
    const s = this.store;
    const runtime = this.session.runtime;
    if (!runtime) return true;
    if (e.shift) {
      const bone = this.session.deps.picker.pickBone(e.x, e.y, runtime);
      if (bone) s.select([bone]);
      return true;
    }
    if (e.alt) return (this.transition('inspectVertex', e), true);
    if (this.session.deps.paint.getState().tool === 'sample') return (this.transition('sampleWeight', e), true);
    if (!s.edit.rig.skins.length) return (s.setStatus(NOTHING_BOUND), true);
    if (!s.active) return (s.setStatus('Choose a bone to paint (click it in the outliner, or Shift+click it)'), true);
    if (s.draft) return true;
    this.transition('paintStroke', e);
    return true;
  }

  override onKeyDown(e: ToolKeyEvent): Handled {
    if ((e.key !== 'f' && e.key !== 'F') || e.ctrl || e.alt) return false;
    this.transition('brushAdjust', e.shift ? 'strength' : 'radius');
    return true;
  }
}
