// A click with the Sample tool in Weight Paint mode: the active bone's weight at the vertex nearest the hit (what
// the heat map shows there) becomes the brush weight. An instant tool: it acts on entering and hands back.
import { jointOf } from '../commands/paintCommands';
import { clampUnit } from '../paint/paintSettings';
import { targetOf } from '../paint/paintViewport';
import { StateNode, type ToolPointerEvent } from './stateNode';

export class SampleWeight extends StateNode {
  readonly id = 'sampleWeight';

  override onEnter(info: unknown): void {
    this.back();
    const { x, y } = info as ToolPointerEvent;
    const { runtime } = this.session;
    const s = this.store;
    const hit = runtime ? this.session.deps.picker.pick(x, y, runtime) : null;
    const target = hit ? targetOf(this.session, hit.instance, hit.primitive) : null;
    if (!hit || !target || !s.active) return;
    const joint = jointOf(s.edit, target, s.active);
    const skin = s.edit.rig.meshes[target.mesh].primitives[target.primitive].skin!;
    if (joint < 0) return;
    const o = hit.nearestVertex * skin.influences;
    let weight = 0;
    for (let k = 0; k < skin.influences; k++) if (skin.joints[o + k] === joint) weight += skin.weights[o + k];
    this.session.deps.paint.getState().set({ weight: clampUnit(weight) });
    s.setStatus(`Sampled weight ${weight.toFixed(3)} of "${s.active}"`);
  }
}
