// G / R on the active joint in Edit mode (at rest; the mesh keeps its shape), and E: a child extruded one bone
// length further along, in the same draft, then moved. With X-mirror the twin follows. A joint dropped onto its
// parent's joint is refused: the parent would be a bone of no length.
import { mat4, vec3 } from 'gl-matrix';
import { boneIndex, type Transform, type Vec3 } from '@bonework/skeleton';
import { addBonesIn, plannedNames, restHead, setRestMirroredIn, type RigEditOptions } from '../commands/rigCommands';
import type { EditState } from '../model/editState';
import { extrudable, modelSize, restWorldOf, tooShort } from '../rigging/rigViewport';
import { rigOptions } from '../rigging/rigOptions';
import type { PoseDragKind } from '../viewport/poseDrag';
import { ModalTransform } from './modalTransform';

export class MovingJoint extends ModalTransform {
  readonly id = 'movingJoint';
  private bone = '';
  private parentName: string | null = null;
  private base!: EditState;
  private options!: RigEditOptions;

  protected begin(info: unknown): void {
    const { kind, extrude } = info as { kind: PoseDragKind; extrude: boolean };
    const s = this.store;
    let base = s.edit;
    let bone = s.active!; // Edit mode checked that it can move
    const size = modelSize(base.rig);
    this.options = rigOptions(size);
    let title = `${kind === 'grab' ? 'Move' : 'Rotate'} "${bone}"`;
    if (extrude) {
      // The new joint starts one bone length further along the active bone, then follows the mouse.
      const sk = base.rig.skeleton;
      const head = restHead(sk, bone);
      const parent = sk.bones[boneIndex(sk, bone)].parent;
      const from =
        parent >= 0 ? restHead(sk, sk.bones[parent].name) : ([head[0], head[1] - 0.1 * size, head[2]] as Vec3);
      const step = vec3.sub(vec3.create(), head, from);
      if (vec3.length(step) < 1e-6) vec3.set(step, 0, 0.1 * size, 0);
      const spec = { parent: bone, head: [head[0] + step[0], head[1] + step[1], head[2] + step[2]] as Vec3 };
      const { name } = plannedNames(sk, spec, this.options);
      base = addBonesIn(base, spec, this.options);
      title = `Extrude "${name}" from "${bone}"`;
      bone = name;
      s.select([name]);
    }
    const sk = base.rig.skeleton;
    const i = boneIndex(sk, bone);
    const parentIndex = sk.bones[i].parent;
    const world = restWorldOf(sk, i);
    this.bone = bone;
    this.base = base;
    this.parentName = parentIndex >= 0 ? extrudable(this.store, sk.bones[parentIndex].name) : null;
    this.beginTransform({
      kind,
      start: sk.bones[i].rest,
      parentWorld: parentIndex >= 0 ? restWorldOf(sk, parentIndex) : mat4.create(),
      pivot: [world[12], world[13], world[14]],
      title,
      cancelName: title,
      first: base,
      changesAnyway: extrude,
    });
  }

  protected stateFor(t: Transform): EditState {
    return setRestMirroredIn(this.base, this.bone, t, this.options);
  }

  protected override refuse(): string | null {
    const { bone, parentName } = this;
    const shown = this.store.draft?.state.rig.skeleton;
    if (this.kind !== 'grab' || !parentName || !shown || boneIndex(shown, bone) < 0) return null;
    if (!tooShort(shown, parentName, restHead(shown, bone), modelSize(this.store.edit.rig))) return null;
    return `"${bone}" is on the joint of "${parentName}": move it further away, so that "${parentName}" keeps some length`;
  }
}
