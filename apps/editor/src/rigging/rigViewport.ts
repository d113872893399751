// Edit mode's questions of the viewport, shared by its tools (tools/addBone.ts, tools/movingJoint.ts) and the
// Rig tools panel: the middle of the limb under a point, the model's size, which bones can take children, the
// shortest bone, X-mirror's centre line, and Snap to centre.
import { mat4 } from 'gl-matrix';
import { boneIndex, restWorldMatrices, type RigDocument, type Skeleton, type Vec3 } from '@bonework/skeleton';
import { meshBounds, moveJointCommand, restHead } from '../commands/rigCommands';
import type { EditorStore } from '../store/store';
import type { ViewportSession } from '../tools/viewportSession';
import { viewportBridge } from '../viewport/viewportBridge';
import { minBoneLength, rigOptions } from './rigOptions';

/** CSS pixels from a click to a joint, for picking joints rather than bone bodies. */
export const JOINT_PICK_RADIUS = 12;

/**
 * With X-mirror, a joint placed within this many CSS pixels of the X = 0 plane (measured at the joint's depth)
 * snaps onto it and is one centre bone, as in Blender: a click a few pixels off the centre line is not a pair.
 */
export const MIRROR_SNAP_PIXELS = 8;

/** The middle of the limb under a canvas point: halfway between where the view ray enters and leaves the mesh. */
export function limbCentreAt(session: ViewportSession, x: number, y: number): Vec3 | null {
  const runtime = session.runtime;
  if (!runtime) return null;
  // Any face: the bone goes into the solid the ray crosses, also from inside it (zoomed in, back faces unseen).
  const hit = session.deps.picker.pick(x, y, runtime, 'both');
  if (!hit) return null;
  const exit = hit.exitPoint ?? hit.point;
  return [(hit.point[0] + exit[0]) / 2, (hit.point[1] + exit[1]) / 2, (hit.point[2] + exit[2]) / 2];
}

/** `head` put onto the mirror plane when X-mirror is on and it is within MIRROR_SNAP_PIXELS of it on screen. */
export function snapToMirrorPlane(session: ViewportSession, head: Vec3, mirror: boolean): Vec3 {
  if (!mirror || head[0] === 0) return head;
  const tolerance = MIRROR_SNAP_PIXELS * session.worldPerPixelAt(head);
  return Math.abs(head[0]) <= tolerance ? [0, head[1], head[2]] : head;
}

/** The model's size: the diagonal of its meshes' bounds (1 without meshes). */
export function modelSize(rig: RigDocument): number {
  const b = meshBounds(rig);
  return b ? Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]) : 1;
}

/** A bone that can take children: one that exists and carries no mesh. */
export function extrudable(s: EditorStore, name: string | null): string | null {
  const { rig } = s.edit;
  if (!name || boneIndex(rig.skeleton, name) < 0 || rig.instances.some((i) => i.node === name)) return null;
  return name;
}

/** Whether a joint at `head` under `parent` would make the parent a bone too short to bind or draw. */
export function tooShort(skeleton: Skeleton, parent: string, head: ArrayLike<number>, size: number): boolean {
  const from = restHead(skeleton, parent);
  return Math.hypot(head[0] - from[0], head[1] - from[1], head[2] - from[2]) < minBoneLength(size);
}

export const tooShortMessage = (parent: string) =>
  `Too close to the joint of "${parent}": a bone needs some length. Click further along the limb, or click the background to start a new chain`;

/** A bone's world rest matrix. */
export function restWorldOf(sk: Skeleton, i: number): mat4 {
  return mat4.clone(restWorldMatrices(sk).subarray(16 * i, 16 * i + 16)); // the skeleton's one rest pass
}

/** Moves the active joint to the middle of the mesh under it (seen from the camera). */
export function snapToCentre(session: ViewportSession | null = viewportBridge.session): boolean {
  const s = session?.deps.store.getState();
  const name = s ? extrudable(s, s.active) : null;
  if (!session || !s || !name) {
    (s ?? viewportBridge.store()).setStatus('Select a bone to snap');
    return false;
  }
  const [x, y] = session.toScreen(restHead(s.edit.rig.skeleton, name));
  const centre = limbCentreAt(session, x, y);
  if (!centre) {
    s.setStatus(`No mesh under "${name}" to snap to`);
    return false;
  }
  return s.run(moveJointCommand(name, centre, rigOptions(modelSize(s.edit.rig)), `Snap "${name}" to centre`));
}
