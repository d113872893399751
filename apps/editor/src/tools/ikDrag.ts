// Dragging an IK handle in Pose mode: a chain's tip (hand, foot) or its pole. From the press to the release the
// chain is solved on every pointer move toward the point under the cursor (on the plane through the handle
// facing the camera) and shown as the draft; the release commits one undo step, Esc restores exactly.
import { mat4, vec3 } from 'gl-matrix';
import type { Vec3 } from '@bonework/skeleton';
import { ikHandlesOf, ikPoleIn, ikPoseIn, type IkHandle } from '../ik/ikPose';
import type { EditState } from '../model/editState';
import type { EditorStore } from '../store/store';
import { ModalTool } from './modalTool';
import type { Handled, ToolKeyEvent, ToolPointerEvent } from './stateNode';
import type { ViewportSession } from './viewportSession';

export interface IkDragInfo {
  readonly handle: IkHandle;
  readonly event: ToolPointerEvent;
}

const inverse = mat4.create();

export class IkDrag extends ModalTool {
  readonly id = 'ikDrag';
  private pointerId = -1;
  private handle!: IkHandle;
  private base!: EditState;
  private label = '';
  /** The handle's offset from the point first grabbed, so that the handle does not jump to the cursor. */
  private grab: Vec3 = [0, 0, 0];

  protected begin(info: unknown): void {
    const { handle, event } = info as IkDragInfo;
    this.handle = handle;
    this.pointerId = event.pointerId;
    this.base = this.store.edit;
    this.label = handle.kind === 'tip' ? `IK "${handle.tip}"` : `IK pole of "${handle.tip}"`;
    const at = this.pointOnHandlePlane(event.x, event.y);
    this.grab = at ? (vec3.sub(vec3.create(), handle.position, at) as unknown as Vec3) : [0, 0, 0];
    this.session.input.capture(event.pointerId);
    this.store.setStatus(`${this.label}: drag; release to keep, Esc cancels`);
  }

  /** The world point under canvas point (x, y) on the plane through the handle facing the camera. */
  private pointOnHandlePlane(x: number, y: number): Vec3 | null {
    const { renderer } = this.session.deps;
    const { width, height } = this.session.deps.surface;
    if (!mat4.invert(inverse, renderer.camera.viewProjection)) return null;
    const ndc = [(2 * x) / Math.max(1, width) - 1, 1 - (2 * y) / Math.max(1, height)];
    const near = vec3.transformMat4(vec3.create(), [ndc[0], ndc[1], -1], inverse);
    const far = vec3.transformMat4(vec3.create(), [ndc[0], ndc[1], 1], inverse);
    const dir = vec3.sub(vec3.create(), far, near);
    const view = renderer.camera.view;
    const normal = vec3.fromValues(view[2], view[6], view[10]); // the camera's back axis in world
    const denom = vec3.dot(dir, normal);
    if (Math.abs(denom) < 1e-12) return null;
    const s = vec3.dot(vec3.sub(vec3.create(), this.handle.position, near), normal) / denom;
    const p = vec3.scaleAndAdd(vec3.create(), near, dir, s);
    return Number.isFinite(p[0] + p[1] + p[2]) ? [p[0], p[1], p[2]] : null;
  }

  private stateAt(x: number, y: number): EditState | null {
    const at = this.pointOnHandlePlane(x, y);
    if (!at) return null;
    const target = vec3.add(vec3.create(), at, this.grab);
    const { clip, time } = this.store.playback;
    return this.handle.kind === 'tip'
      ? ikPoseIn(this.base, clip, time, this.handle.tip, target)
      : ikPoleIn(this.base, clip, time, this.handle.tip, target);
  }

  override onPointerMove(e: ToolPointerEvent): Handled {
    if (e.pointerId !== this.pointerId) return false;
    const next = this.stateAt(e.x, e.y);
    if (next) this.store.setDraft(this.label, next);
    return true;
  }

  override onPointerDown(): Handled {
    return true; // another button during the drag does nothing
  }

  override onPointerUp(e: ToolPointerEvent): Handled {
    if (e.pointerId !== this.pointerId) return false;
    this.confirm();
    return true;
  }

  override onKeyDown(e: ToolKeyEvent): Handled {
    if (e.key === 'Enter') return true; // the release ends the drag
    return super.onKeyDown(e);
  }

  override onStoreChange(s: EditorStore): void {
    if (s.draft && s.draft.label !== this.label) this.end(); // replaced elsewhere (a file opened)
  }

  override onExit(): void {
    super.onExit();
    this.session.input.release(this.pointerId);
  }

  protected commit(): void {
    const s = this.store;
    if (s.draft?.label !== this.label) return; // pressed and released without a move: nothing changed
    s.commitDraft();
    // The chain's bones selected, its tip active: Insert keyframe keys the IK pose.
    const bones = chainSelection(s.edit, this.handle.tip);
    if (bones.length) s.select(bones);
  }

  protected restore(): void {
    const s = this.store;
    if (s.draft?.label !== this.label) return;
    s.cancelDraft();
    s.setStatus(`${this.label} cancelled`);
  }
}

/** The bones a chain turns, root first, then its tip (the selection after an IK drag, the tip last = active). */
export function chainSelection(state: EditState, tip: string): string[] {
  const chain = state.rig.ikChains?.find((c) => c.tip === tip);
  const bones = state.rig.skeleton.bones;
  let i = bones.findIndex((b) => b.name === tip);
  if (!chain || i < 0) return [];
  const names = [tip];
  for (let k = 0; k < chain.length && bones[i].parent >= 0; k++) {
    i = bones[i].parent;
    names.unshift(bones[i].name);
  }
  return names;
}

/** CSS pixels from a handle's centre that still grab it. */
export const IK_HANDLE_PICK_PIXELS = 9;

/** The IK handle drawn nearest canvas point (x, y), within a few pixels, or null. Poles win over tips on a tie. */
export function ikHandleAt(session: ViewportSession, x: number, y: number): IkHandle | null {
  const { rig, runtime } = session;
  if (!rig || !runtime) return null;
  let best: IkHandle | null = null;
  let bestDistance = IK_HANDLE_PICK_PIXELS;
  for (const handle of ikHandlesOf(rig, runtime)) {
    const [sx, sy] = session.toScreen(handle.position);
    const d = Math.hypot(sx - x, sy - y);
    if (d < bestDistance || (d === bestDistance && handle.kind === 'pole')) {
      best = handle;
      bestDistance = d;
    }
  }
  return best;
}
