// Move a joint to a world point in Edit mode: the joint alone (its children stay, the bone above it gets
// longer or shorter) or with its whole subtree. The meshes keep their rest shape.
import { mat4, vec3 } from 'gl-matrix';
import type { RigDocument } from '../document';
import { getBone, restWorldMatrices } from '../rig/skeleton';
import type { Vec3 } from '../rig/transform';
import { setRest } from './setRest';

export interface MoveJointOptions {
  /** Move the whole subtree with the joint; default false: the children keep their world rest. */
  readonly withChildren?: boolean;
}

export function moveJoint(doc: RigDocument, name: string, head: Vec3, options: MoveJointOptions = {}): RigDocument {
  const bone = getBone(doc.skeleton, name);
  const parentWorld = mat4.create();
  if (bone.parent >= 0) {
    const world = restWorldMatrices(doc.skeleton);
    mat4.invert(parentWorld, world.subarray(16 * bone.parent, 16 * bone.parent + 16));
  }
  const local = vec3.transformMat4(vec3.create(), head, parentWorld);
  const rest = { ...bone.rest, translation: [local[0], local[1], local[2]] as Vec3 };
  return setRest(doc, name, rest, { rebind: true, keepChildren: !options.withChildren });
}
