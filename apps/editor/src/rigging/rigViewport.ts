// Edit mode in the viewport: click on the mesh to add or extrude a bone into the middle of the limb under
// the cursor, click a joint to select it, modal G/R on joints at rest, E to extrude, snap to centre.
// The viewport hands over its renderer and runtime (attachRigViewport); everything else lives here.
import { mat4, vec3 } from 'gl-matrix';
import type { Renderer } from '@bonework/renderer';
import { boneIndex, type RigRuntime, type Skeleton, type Transform, type Vec3 } from '@bonework/skeleton';
import {
  addBoneCommand,
  addBonesIn,
  meshBounds,
  moveJointCommand,
  plannedNames,
  restHead,
  setRestMirroredIn,
} from '../commands/rigCommands';
import { editorStore } from '../store/store';
import { startModalDrag } from '../viewport/modalDrag';
import { dragTransform, type PoseDragKind } from '../viewport/poseDrag';
import { minBoneLength, rigOptions } from './rigOptions';

interface ViewportParts {
  readonly renderer: Renderer;
  readonly canvas: HTMLCanvasElement;
  /** The runtime last drawn (at rest in Edit mode), or null before the first frame. */
  runtime(): RigRuntime | null;
}

let parts: ViewportParts | null = null;
const mouse = { x: 0, y: 0 };
const trackMouse = (e: PointerEvent) => {
  mouse.x = e.clientX;
  mouse.y = e.clientY;
};

export function attachRigViewport(next: ViewportParts | null): void {
  if (next && !parts) window.addEventListener('pointermove', trackMouse);
  if (!next && parts) window.removeEventListener('pointermove', trackMouse);
  parts = next;
}

/** The middle of the limb under a canvas point: halfway between where the view ray enters and leaves the mesh. */
export function limbCentreAt(x: number, y: number): Vec3 | null {
  const runtime = parts?.runtime();
  if (!parts || !runtime) return null;
  const hit = parts.renderer.pick(x, y, runtime);
  if (!hit) return null;
  const exit = hit.exitPoint ?? hit.point;
  return [(hit.point[0] + exit[0]) / 2, (hit.point[1] + exit[1]) / 2, (hit.point[2] + exit[2]) / 2];
}

function modelSize(): number {
  const b = meshBounds(editorStore.getState().edit.rig);
  return b ? Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]) : 1;
}

/** A bone that can take children: one that exists and carries no mesh. */
function extrudable(name: string | null): string | null {
  const { rig } = editorStore.getState().edit;
  if (!name || boneIndex(rig.skeleton, name) < 0 || rig.instances.some((i) => i.node === name)) return null;
  return name;
}

/** CSS pixels from a click to a joint, for picking joints rather than bone bodies. */
const JOINT_PICK_RADIUS = 12;

/** A world point in CSS pixels of the canvas. */
function toScreen(p: Vec3): [number, number] {
  const clip = vec3.transformMat4(vec3.create(), p, parts!.renderer.camera.viewProjection);
  return [((clip[0] + 1) / 2) * parts!.canvas.clientWidth, ((1 - clip[1]) / 2) * parts!.canvas.clientHeight];
}

/**
 * A click in Edit mode (CSS pixels on the canvas): a joint selects it; the mesh adds a bone there, as a
 * child of the active bone (extrude) or as a new root. Returns false outside Edit mode.
 */
export function editClick(x: number, y: number, shift: boolean): boolean {
  const s = editorStore.getState();
  const runtime = parts?.runtime();
  if (s.mode !== 'edit' || !parts || !runtime) return false;
  // Joints are picked near their head (the joint's own bone, not the parent whose segment ends there);
  // a click along a bone's body (a leaf's drawn tip is only a guess of where it ends) goes through to the
  // mesh, so a chain can be clicked out limb by limb.
  const bone = parts.renderer.pickJoint(x, y, runtime, JOINT_PICK_RADIUS);
  if (bone) {
    if (shift) s.toggleSelect(bone);
    else s.select([bone]);
    return true;
  }
  const head = limbCentreAt(x, y);
  if (!head) {
    s.select([]);
    // Bones go inside a mesh: with none, a click can place nothing, so say what to do.
    if (!s.edit.rig.meshes.length)
      s.setStatus('There is no mesh to put bones in: import a model (Import, or Samples…) or add a template');
    return true;
  }
  const parent = extrudable(s.active);
  const size = modelSize();
  if (parent && tooShort(s.edit.rig.skeleton, parent, head, size)) {
    s.setStatus(tooShortMessage(parent));
    return true;
  }
  const command = addBoneCommand(s.edit, { parent, head }, rigOptions(size));
  if (s.run(command)) editorStore.getState().select([command.name]);
  return true;
}

/** Whether a joint at `head` under `parent` would make the parent a bone too short to bind or draw. */
function tooShort(skeleton: Skeleton, parent: string, head: ArrayLike<number>, size: number): boolean {
  const from = restHead(skeleton, parent);
  return Math.hypot(head[0] - from[0], head[1] - from[1], head[2] - from[2]) < minBoneLength(size);
}

const tooShortMessage = (parent: string) =>
  `Too close to the joint of "${parent}": a bone needs some length. Click further along the limb, or click the background to start a new chain`;

/** G/R on the active joint at rest (Edit mode); `extruded` names a bone just added by E, in the same draft. */
export function startEditDrag(kind: PoseDragKind, extrude = false): void {
  const s = editorStore.getState();
  const runtime = parts?.runtime();
  if (!parts || !runtime || s.draft) return;
  if (!s.active || !extrudable(s.active)) return s.setStatus('Select a bone first (click a joint, or the outliner)');
  let base = s.edit;
  let bone = s.active;
  const options = rigOptions(modelSize());
  let title = `${kind === 'grab' ? 'Move' : kind === 'rotate' ? 'Rotate' : 'Scale'} "${bone}"`;
  if (extrude) {
    // The new joint starts one bone length further along the active bone, then follows the mouse.
    const sk = base.rig.skeleton;
    const head = restHead(sk, bone);
    const parent = sk.bones[boneIndex(sk, bone)].parent;
    const from =
      parent >= 0 ? restHead(sk, sk.bones[parent].name) : ([head[0], head[1] - 0.1 * modelSize(), head[2]] as Vec3);
    const step = vec3.sub(vec3.create(), head, from);
    if (vec3.length(step) < 1e-6) vec3.set(step, 0, 0.1 * modelSize(), 0);
    const spec = { parent: bone, head: [head[0] + step[0], head[1] + step[1], head[2] + step[2]] as Vec3 };
    const { name } = plannedNames(sk, spec, options);
    base = addBonesIn(base, spec, options);
    title = `Extrude "${name}" from "${bone}"`;
    bone = name;
    editorStore.getState().select([name]);
  }
  const sk = base.rig.skeleton;
  const i = boneIndex(sk, bone);
  const start: Transform = sk.bones[i].rest;
  const parentIndex = sk.bones[i].parent;
  const world = restWorldOf(sk, i);
  const parentWorld = parentIndex >= 0 ? restWorldOf(sk, parentIndex) : mat4.create();
  const cam = parts.renderer.camera;
  const depth = Math.max(1e-4, vec3.distance([world[12], world[13], world[14]], cam.eye));
  const basis = {
    view: cam.view,
    worldPerPixel: (2 * depth * Math.tan(cam.fov / 2)) / Math.max(1, parts.canvas.clientHeight),
  };
  editorStore.getState().setDraft(title, base);
  editorStore
    .getState()
    .setStatus(`${title}: move the mouse; click in the view or Enter to confirm, Esc or a click elsewhere cancels`);
  const parentName = parentIndex >= 0 ? extrudable(sk.bones[parentIndex].name) : null;
  // A joint dropped onto its parent's joint would leave the parent a bone of no length.
  const refuse = () => {
    const shown = editorStore.getState().draft?.state.rig.skeleton;
    if (kind !== 'grab' || !parentName || !shown || boneIndex(shown, bone) < 0) return null;
    if (!tooShort(shown, parentName, restHead(shown, bone), modelSize())) return null;
    return `"${bone}" is on the joint of "${parentName}": move it further away, so that "${parentName}" keeps some length`;
  };
  startModalDrag(
    title,
    parts.canvas,
    mouse,
    (dx, dy) => {
      const t = dragTransform(kind, start, parentWorld, basis, dx, dy);
      editorStore.getState().setDraft(title, setRestMirroredIn(base, bone, t, options));
    },
    refuse,
  );
}

function restWorldOf(sk: Parameters<typeof restHead>[0], i: number): mat4 {
  const m = mat4.create();
  for (let j = i; j >= 0; j = sk.bones[j].parent) {
    const r = sk.bones[j].rest;
    const local = mat4.fromRotationTranslationScale(mat4.create(), r.rotation, r.translation, r.scale);
    mat4.multiply(m, local, m);
  }
  return m;
}

/** Moves the active joint to the middle of the mesh under it (seen from the camera). */
export function snapToCentre(): boolean {
  const s = editorStore.getState();
  const name = extrudable(s.active);
  if (!parts || !name) {
    s.setStatus('Select a bone to snap');
    return false;
  }
  const [x, y] = toScreen(restHead(s.edit.rig.skeleton, name));
  const centre = limbCentreAt(x, y);
  if (!centre) {
    s.setStatus(`No mesh under "${name}" to snap to`);
    return false;
  }
  return s.run(moveJointCommand(name, centre, rigOptions(modelSize()), `Snap "${name}" to centre`));
}
