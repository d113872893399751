// The transform gizmo on the active bone: where it is (the bone's head, in the chosen orientation), which handle a
// canvas point is over, and the drag on a handle (GizmoDrag) — press, move, release is one undo step; Esc or a
// right click cancels exactly; a drag that changes nothing records nothing. Pose mode moves, turns and scales the
// pose bone (the same command as G/R/S), Edit mode moves and turns the joint at rest (the same as G/R there).
import { mat4, vec3 } from 'gl-matrix';
import {
  axisIndex,
  axisOnCanvas,
  hitGizmo,
  layoutGizmo,
  planeAxes,
  ringAngle,
  scaleFactor,
  trackballRotation,
  translationAlong,
  translationInPlane,
  type GizmoHandle,
  type GizmoLayout,
  type GizmoSpec,
  type GizmoView,
  type Vec3Like,
} from '@bonework/renderer';
import { boneIndex, type Transform, type Vec3 } from '@bonework/skeleton';
import { setBonePoseIn } from '../commands/poseCommands';
import { restHead, setRestMirroredIn, type RigEditOptions } from '../commands/rigCommands';
import type { EditState } from '../model/editState';
import { extrudable, modelSize, restWorldOf, tooShort } from '../rigging/rigViewport';
import { rigOptions } from '../rigging/rigOptions';
import { gizmoOptions, type GizmoOrientation } from '../viewport/gizmoOptions';
import { DraftDrag } from './draftDrag';
import type { StateNode, Handled, ToolPointerEvent } from './stateNode';
import { localOf } from './transforming';
import { applyGrab, applyRotate } from './transformMath';
import type { ViewportSession } from './viewportSession';

type Axes = [Vec3Like, Vec3Like, Vec3Like];

/** The bone the gizmo is on, with its world matrix and its parent's (identity for a root). */
interface Target {
  readonly bone: string;
  readonly edit: boolean;
  readonly world: ArrayLike<number>;
  readonly parentWorld: mat4;
}

function target(session: ViewportSession): Target | null {
  const s = session.deps.store.getState();
  const { runtime } = session;
  const edit = s.mode === 'edit';
  if (!runtime || !s.active || (s.mode !== 'pose' && !edit)) return null;
  if (edit) {
    // At rest, from the document (the runtime shows the rest pose too, but may be a frame behind).
    if (!extrudable(s, s.active)) return null;
    const sk = s.draft?.state.rig.skeleton ?? s.edit.rig.skeleton;
    const i = boneIndex(sk, s.active);
    if (i < 0) return null;
    const parent = sk.bones[i].parent;
    return {
      bone: s.active,
      edit,
      world: restWorldOf(sk, i),
      parentWorld: parent >= 0 ? restWorldOf(sk, parent) : mat4.create(),
    };
  }
  const i = runtime.layout.indexOf(s.active);
  if (i < 0) return null;
  const w = runtime.pose.world;
  const parent = runtime.layout.parents[i];
  const parentWorld = parent >= 0 ? mat4.clone(w.subarray(16 * parent, 16 * parent + 16)) : mat4.create();
  return { bone: s.active, edit, world: w.slice(16 * i, 16 * i + 16), parentWorld };
}

/** The unit columns of a matrix's linear part. */
function columns(m: ArrayLike<number>): Axes {
  return [0, 1, 2].map((c) => {
    const v = [m[4 * c], m[4 * c + 1], m[4 * c + 2]];
    const length = Math.hypot(v[0], v[1], v[2]) || 1;
    return [v[0] / length, v[1] / length, v[2] / length];
  }) as unknown as Axes;
}

function axesOf(t: Target, orientation: GizmoOrientation): Axes {
  if (orientation === 'local') return columns(t.world);
  if (orientation === 'parent') return columns(t.parentWorld);
  return [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
}

/** The gizmo to draw now, or null (switched off, no active bone, or scale in Edit mode, which has none). */
export function gizmoSpecOf(session: ViewportSession): GizmoSpec | null {
  const { mode, orientation, hover } = gizmoOptions.getState();
  if (mode === 'off') return null;
  const t = target(session);
  if (!t || (t.edit && mode === 'scale')) return null;
  return { mode, origin: [t.world[12], t.world[13], t.world[14]], axes: axesOf(t, orientation), hover };
}

function viewOf(session: ViewportSession): GizmoView {
  const { camera } = session.deps.renderer;
  const { width, height } = session.deps.surface;
  return {
    view: mat4.clone(camera.view),
    viewProjection: mat4.clone(camera.viewProjection),
    inverseViewProjection: mat4.clone(camera.inverseViewProjection),
    width,
    height,
  };
}

/** The handle under canvas point (x, y), with the layout it was found in. */
function handleAt(session: ViewportSession, x: number, y: number): { handle: GizmoHandle; layout: GizmoLayout } | null {
  const spec = gizmoSpecOf(session);
  if (!spec) return null;
  const view = viewOf(session);
  const layout = layoutGizmo(spec, view);
  const handle = layout && hitGizmo(layout, view, x, y);
  return handle ? { handle, layout: layout } : null;
}

/** A mode's hover: highlights the handle under the pointer. Never handles the event. */
export function hoverGizmo(session: ViewportSession, e: ToolPointerEvent): Handled {
  gizmoOptions.getState().setHover(e.inside ? (handleAt(session, e.x, e.y)?.handle ?? null) : null);
  return false;
}

/** The handles in the gizmo's middle, over the bone's head: free move, uniform scale, the trackball. */
const CENTRE_HANDLES: ReadonlySet<GizmoHandle> = new Set(['view', 'trackball']);

/**
 * A mode's left press on a gizmo handle starts the drag (true), else it is not the gizmo's (false). With
 * `yieldCentre` the middle handles are left to what lies under them (an IK handle on the same bone).
 */
export function pressGizmo(mode: StateNode, e: ToolPointerEvent, yieldCentre = false): boolean {
  if (e.button !== 0 || !mode.children.has('gizmoDrag') || mode.session.deps.store.getState().draft) return false;
  const hit = handleAt(mode.session, e.x, e.y);
  if (!hit || (yieldCentre && CENTRE_HANDLES.has(hit.handle))) return false;
  mode.transition('gizmoDrag', { ...hit, e });
  return true;
}

const LABEL = { move: 'Move', rotate: 'Rotate', scale: 'Scale' } as const;

export class GizmoDrag extends DraftDrag {
  readonly id = 'gizmoDrag';
  private handle: GizmoHandle = 'x';
  private g!: GizmoLayout;
  private view!: GizmoView;
  private from: [number, number] = [0, 0];
  private target!: Target;
  private base!: EditState;
  private start!: Transform;
  private options: RigEditOptions | null = null;
  /** The ring's angle so far, summed move by move so a sweep past half a turn goes on. */
  private angle = 0;
  private last: [number, number] = [0, 0];
  private pointerId = -1;

  protected begin(info: unknown): void {
    const { handle, layout, e } = info as { handle: GizmoHandle; layout: GizmoLayout; e: ToolPointerEvent };
    const t = target(this.session)!; // the press found a handle on it
    const s = this.store;
    this.handle = handle;
    this.g = layout;
    this.view = viewOf(this.session);
    this.from = [e.x, e.y];
    this.last = this.from;
    this.angle = 0;
    this.target = t;
    this.base = s.edit;
    this.pointerId = e.pointerId;
    if (t.edit) {
      const sk = this.base.rig.skeleton;
      this.start = sk.bones[boneIndex(sk, t.bone)].rest;
      this.options = rigOptions(modelSize(this.base.rig));
    } else {
      this.start = localOf(this.session.runtime!, this.session.runtime!.layout.indexOf(t.bone));
      this.options = null;
    }
    gizmoOptions.getState().setHover(handle);
    this.session.input.capture(e.pointerId);
    const title = `${LABEL[layout.mode]} "${t.bone}"`;
    this.startDraft(title, LABEL[layout.mode], this.base);
    this.store.setStatus(`${title}: drag; release to confirm, Esc or a right click cancels`);
  }

  /** The bone's transform for the pointer at `to`. */
  private transformAt(to: [number, number]): Transform {
    const { g, view, handle, start } = this;
    if (g.mode === 'move') {
      const delta =
        handle === 'x' || handle === 'y' || handle === 'z'
          ? translationAlong(view, g.origin, g.axes[axisIndex(handle)], this.from, to)
          : translationInPlane(
              view,
              g.origin,
              handle === 'view' ? g.toViewer : g.axes[planeAxes(handle as 'xy')[2]],
              this.from,
              to,
            );
      return applyGrab(start, this.target.parentWorld, delta);
    }
    if (g.mode === 'rotate') {
      let axis: Vec3Like;
      let angle: number;
      if (handle === 'trackball') {
        ({ axis, angle } = trackballRotation(g, to[0] - this.from[0], to[1] - this.from[1]));
      } else {
        axis = handle === 'view' ? g.toViewer : g.axes[axisIndex(handle as 'x')];
        this.angle += ringAngle(g, axis, this.last, to);
        this.last = to;
        angle = this.angle;
      }
      return applyRotate(start, this.target.parentWorld, axis, angle);
    }
    // Scale: the centre scales uniformly; an axis handle scales the bone's own axis nearest to it.
    const k: number = handle === 'view' ? -1 : axisIndex(handle as 'x');
    const segment = k >= 0 ? axisOnCanvas(g, view, k) : null;
    const direction = segment ? unit(segment[1][0] - g.centre[0], segment[1][1] - g.centre[1]) : null;
    const f = scaleFactor(g.centre, this.from, to, direction);
    if (f === 1) return start;
    const own = columns(this.target.world);
    const j = k < 0 ? -1 : nearestAxis(own, g.axes[k as 0 | 1 | 2]);
    return { ...start, scale: start.scale.map((s, i) => (j < 0 || i === j ? s * f : s)) as Vec3 };
  }

  private applied(t: Transform): EditState {
    return this.options
      ? setRestMirroredIn(this.base, this.target.bone, t, this.options)
      : setBonePoseIn(this.base, this.target.bone, t);
  }

  /** Set by each move: whether the bone is where it started (then confirming records nothing). */
  private unchanged = true;

  protected stateAt(dx: number, dy: number): EditState {
    const t = this.transformAt([this.from[0] + dx, this.from[1] + dy]);
    this.unchanged = sameTransform(t, this.start);
    return this.unchanged ? this.base : this.applied(t);
  }

  override onEnter(info?: unknown): void {
    this.unchanged = true;
    super.onEnter(info);
  }

  override onPointerUp(e?: ToolPointerEvent): Handled {
    if (e && e.pointerId === this.pointerId && e.button === 0) this.confirm();
    return true;
  }

  /** As G in Edit mode: a joint dropped onto its parent's joint would leave the parent a bone of no length. */
  protected override refuse(): string | null {
    const shown = this.store.draft?.state.rig.skeleton;
    if (!this.options || this.g.mode !== 'move' || !shown) return null;
    const i = boneIndex(shown, this.target.bone);
    const parent = i >= 0 ? shown.bones[shown.bones[i].parent]?.name : undefined;
    if (!parent || !tooShort(shown, parent, restHead(shown, this.target.bone), modelSize(this.base.rig))) return null;
    return `"${this.target.bone}" is on the joint of "${parent}": move it further away, so that "${parent}" keeps some length`;
  }

  protected override commit(): void {
    if (this.unchanged) this.store.cancelDraft();
    else super.commit();
  }

  override onExit(): void {
    super.onExit();
    this.session.input.release(this.pointerId);
    gizmoOptions.getState().setHover(null);
  }
}

function unit(x: number, y: number): [number, number] | null {
  const length = Math.hypot(x, y);
  return length > 1e-9 ? [x / length, y / length] : null;
}

function nearestAxis(axes: Axes, d: Vec3Like): number {
  let best = 0;
  for (let i = 1; i < 3; i++) if (Math.abs(vec3.dot(axes[i], d)) > Math.abs(vec3.dot(axes[best], d))) best = i;
  return best;
}

function sameTransform(a: Transform, b: Transform): boolean {
  const same = (x: ArrayLike<number>, y: ArrayLike<number>) =>
    Array.prototype.every.call(x, (v: number, i) => v === y[i]);
  return same(a.translation, b.translation) && same(a.rotation, b.rotation) && same(a.scale, b.scale);
}
