// Edit mode: the rest pose. A click adds a bone or selects a joint (AddBone), G / R move and turn the active joint
// and E extrudes a child that follows the mouse (MovingJoint), the gizmo moves and turns it (GizmoDrag); dragging
// orbits the camera.
import type { PoseDragKind } from '../viewport/poseDrag';
import { extrudable } from '../rigging/rigViewport';
import { AddBone } from './addBone';
import { ModeState } from './modeState';
import { MovingJoint } from './movingJoint';
import { GizmoDrag, hoverGizmo, pressGizmo } from './gizmoDrag';
import { Orbiting } from './orbiting';
import type { Handled, StateNode, ToolPointerEvent } from './stateNode';
import type { ViewportSession } from './viewportSession';

export class EditMode extends ModeState {
  readonly id = 'edit';

  constructor(session: ViewportSession, parent: StateNode | null) {
    super(session, parent);
    this.adopt([Orbiting, AddBone, MovingJoint, GizmoDrag]);
  }

  override onPointerDown(e: ToolPointerEvent): Handled {
    return pressGizmo(this, e) || super.onPointerDown(e);
  }

  override onPointerMove(e: ToolPointerEvent): Handled {
    return hoverGizmo(this.session, e);
  }

  override onClick(e: ToolPointerEvent): void {
    this.transition('addBone', e);
  }

  override startTransform(kind: PoseDragKind, extrude: boolean): void {
    if (kind === 'scale')
      return this.store.setStatus(
        'Scale works in Pose mode: choose the Pose tab (in Edit mode G and R move and turn joints)',
      );
    const s = this.store;
    if (!this.session.runtime || s.draft) return;
    if (!s.active || !extrudable(s, s.active))
      return s.setStatus('Select a bone first (click a joint, or the outliner)');
    this.transition('movingJoint', { kind, extrude });
  }
}
