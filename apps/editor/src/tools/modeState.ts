// What every mode's state shares: left or middle drag orbits the camera, right or Shift+middle drag pans
// (the Orbiting tool), a click without dragging is the mode's `onClick`, and G/R/S say where they work.
import type { PoseDragKind } from '../viewport/poseDrag';
import { StateNode, type Handled, type ToolPointerEvent } from './stateNode';

export abstract class ModeState extends StateNode {
  /** A left click that did not drag the camera (CSS pixels of slop). */
  onClick?(e: ToolPointerEvent): void;

  override onPointerDown(e: ToolPointerEvent): Handled {
    if (e.button > 2 || !this.children.has('orbiting')) return false;
    this.transition('orbiting', e);
    return true;
  }

  /** G, R or S pressed (E: extrude then grab): by default they work in Pose mode only. */
  startTransform(kind: PoseDragKind, extrude: boolean): void {
    void kind;
    void extrude;
    this.store.setStatus('Grab, rotate and scale work in Pose mode: choose the Pose tab');
  }
}
