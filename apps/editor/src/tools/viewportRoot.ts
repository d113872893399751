// The root of the tool tree: one child state per editor mode. It handles what every mode shares (the wheel zooms).
import { EditMode } from './editMode';
import { ObjectMode } from './objectMode';
import { PaintMode } from './paintMode';
import { PoseMode } from './poseMode';
import { StateNode, type Handled, type ToolWheelEvent } from './stateNode';
import type { ViewportSession } from './viewportSession';

/** The mode tools; the ids are the store's modes. A new mode is one file and one line here. */
const MODES = [ObjectMode, PoseMode, EditMode, PaintMode];

export class ViewportRoot extends StateNode {
  readonly id = 'root';

  constructor(session: ViewportSession, parent: StateNode | null) {
    super(session, parent);
    this.adopt(MODES);
  }

  override onWheel(e: ToolWheelEvent): Handled {
    this.session.deps.renderer.camera.zoom(Math.exp(e.deltaY * 0.001));
    this.session.schedule();
    return true;
  }
}
