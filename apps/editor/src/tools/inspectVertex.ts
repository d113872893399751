// Alt+click in Weight Paint mode: the vertex nearest the hit goes to the vertex inspector (its weights, editable
// in the Paint panel). An instant tool: it acts on entering and hands back to the mode.
import { targetOf } from '../paint/paintViewport';
import { StateNode, type ToolPointerEvent } from './stateNode';

export class InspectVertex extends StateNode {
  readonly id = 'inspectVertex';

  override onEnter(info: unknown): void {
    this.back();
    const { x, y } = info as ToolPointerEvent;
    const { runtime } = this.session;
    const hit = runtime ? this.session.deps.picker.pick(x, y, runtime) : null;
    const target = hit ? targetOf(this.session, hit.instance, hit.primitive) : null;
    this.session.deps.paint.getState().set({ inspected: hit && target ? { target, vertex: hit.nearestVertex } : null });
    if (hit && target) this.store.setStatus(`Inspecting vertex ${hit.nearestVertex}`);
  }
}
