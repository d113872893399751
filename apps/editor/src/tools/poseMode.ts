// Pose mode: as Object mode, plus G / R / S on the active bone (the Transforming tool), its gizmo (GizmoDrag) and IK
// handle drags (IkDrag: a press on a hand's or foot's handle; Alt held poses by FK instead).
import { ObjectMode } from './objectMode';
import { Transforming } from './transforming';
import { GizmoDrag, hoverGizmo, pressGizmo } from './gizmoDrag';
import { IkDrag, ikHandleAt } from './ikDrag';
import type { Handled, StateNode, ToolPointerEvent } from './stateNode';
import type { PoseDragKind } from '../viewport/poseDrag';
import type { ViewportSession } from './viewportSession';

export class PoseMode extends ObjectMode {
  override readonly id = 'pose';

  constructor(session: ViewportSession, parent: StateNode | null) {
    super(session, parent);
    this.adopt([Transforming, GizmoDrag, IkDrag]);
  }

  override onPointerDown(e: ToolPointerEvent): Handled {
    const handle = e.button === 0 && !e.alt ? ikHandleAt(this.session, e.x, e.y) : null;
    // An IK handle under the gizmo's middle (the gizmo on the chain's tip) is the drag meant: the gizmo keeps
    // its arrows and rings, the handle would otherwise be out of reach.
    if (pressGizmo(this, e, handle !== null)) return true;
    if (!handle) return super.onPointerDown(e);
    this.transition('ikDrag', { handle, event: e });
    return true;
  }

  override onPointerMove(e: ToolPointerEvent): Handled {
    return hoverGizmo(this.session, e);
  }

  override startTransform(kind: PoseDragKind): void {
    const s = this.store;
    if (!s.active) return s.setStatus('Select a bone first (click it in the outliner or the viewport)');
    const { runtime, rig } = this.session;
    if (!runtime || !rig || s.draft || runtime.layout.indexOf(s.active) < 0) return;
    this.transition('transforming', kind);
  }
}
