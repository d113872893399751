// Object mode: a click selects the bone or the mesh under the cursor (Shift+click adds or removes it); dragging
// orbits the camera.
import { ModeState } from './modeState';
import { Orbiting } from './orbiting';
import type { StateNode, ToolPointerEvent } from './stateNode';
import type { ViewportSession } from './viewportSession';

export class ObjectMode extends ModeState {
  readonly id: string = 'object';

  constructor(session: ViewportSession, parent: StateNode | null) {
    super(session, parent);
    this.adopt([Orbiting]);
  }

  override onClick(e: ToolPointerEvent): void {
    selectAt(this.session, e);
  }
}

/** Selects the bone under a canvas point, else the mesh (by its node), else nothing. */
export function selectAt(session: ViewportSession, e: ToolPointerEvent): void {
  const { runtime, rig } = session;
  if (!runtime || !rig) return;
  const s = session.deps.store.getState();
  const { picker } = session.deps;
  const bone = picker.pickBone(e.x, e.y, runtime);
  const hit = bone ? null : picker.pick(e.x, e.y, runtime);
  const name = bone ?? (hit ? rig.instances[hit.instance].node : null);
  if (name && e.shift) s.toggleSelect(name);
  else s.select(name ? [name] : []);
}
