// A click in Edit mode: on a joint it selects the joint (Shift toggles it); on the mesh it adds a bone in the
// middle of the limb under the cursor, as a child of the active bone (extrude) or as a new root. With X-mirror a
// joint a few pixels off the centre line snaps onto it and gets no twin. An instant tool: it acts on entering and
// hands back to Edit mode.
import { addBoneCommand } from '../commands/rigCommands';
import {
  extrudable,
  JOINT_PICK_RADIUS,
  limbCentreAt,
  modelSize,
  snapToMirrorPlane,
  tooShort,
  tooShortMessage,
} from '../rigging/rigViewport';
import { rigOptions } from '../rigging/rigOptions';
import { StateNode, type ToolPointerEvent } from './stateNode';

export class AddBone extends StateNode {
  readonly id = 'addBone';

  override onEnter(info: unknown): void {
    this.back();
    this.click(info as ToolPointerEvent);
  }

  private click({ x, y, shift }: ToolPointerEvent): void {
    const s = this.store;
    const runtime = this.session.runtime;
    if (!runtime) return;
    // Joints are picked near their head (the joint's own bone, not the parent whose segment ends there); a click
    // along a bone's body (a leaf's drawn tip is only a guess of where it ends) goes through to the mesh, so a
    // chain can be clicked out limb by limb.
    const bone = this.session.deps.picker.pickJoint(x, y, runtime, JOINT_PICK_RADIUS);
    if (bone) {
      if (shift) s.toggleSelect(bone);
      else s.select([bone]);
      return;
    }
    const centre = limbCentreAt(this.session, x, y);
    if (!centre) {
      s.select([]);
      // Bones go inside a mesh: with none, a click can place nothing, so say what to do.
      if (!s.edit.rig.meshes.length)
        s.setStatus('There is no mesh to put bones in: import a model (Import, or Samples…) or add a template');
      return;
    }
    const size = modelSize(s.edit.rig);
    const options = rigOptions(size);
    const head = snapToMirrorPlane(this.session, centre, options.mirror);
    const parent = extrudable(s, s.active);
    if (parent && tooShort(s.edit.rig.skeleton, parent, head, size)) return s.setStatus(tooShortMessage(parent));
    const command = addBoneCommand(s.edit, { parent, head }, options);
    if (s.run(command)) this.store.select([command.name]);
  }
}
