// A paint stroke: from a left press to its release. The first hit on a skinned mesh fixes the primitive, the
// skinned positions of the current pose become the paint surface, and the draft shows the document with the
// stroke's `live` arrays; each move dabs at the picked point and re-uploads the changed range; the release
// commits `after` as one "Paint stroke" undo step. Esc, Tab or a mode switch drop the stroke: nothing is recorded.
import { vec3 } from 'gl-matrix';
import {
  beginStroke,
  dab,
  endStroke,
  frontFacingMask,
  type PaintStroke as Stroke,
  type PaintSurface,
  type RigRuntime,
} from '@bonework/skeleton';
import {
  jointOf,
  locksOf,
  paintableUnderLimit,
  paintStrokeCommand,
  setSkinWeightsIn,
  type PaintTarget,
} from '../commands/paintCommands';
import type { EditorStore } from '../store/store';
import { brushAt, mirrorFor, surfaceFor, targetOf, unboundMessage, type BrushInput } from '../paint/paintViewport';
import { ModalTool } from './modalTool';
import type { Handled, ToolKeyEvent, ToolPointerEvent } from './stateNode';

const LABEL = 'Paint stroke';

const inputOf = (e: ToolPointerEvent): BrushInput => ({
  invert: e.ctrl,
  pressure: e.pressure ?? 1,
  eraser: e.eraser ?? false,
});

interface Active {
  readonly target: PaintTarget;
  /**
   * The runtime of the pose the stroke began on. The stroke's draft makes the viewport build a new runtime, and
   * the picker rebuilds its BVH for a new runtime (0.5–3 s at 100k vertices): picking on this one keeps it, and
   * hits the very surface the stroke paints on.
   */
  readonly runtime: RigRuntime;
  readonly stroke: Stroke;
  readonly surface: PaintSurface;
}

export class PaintStroke extends ModalTool {
  readonly id = 'paintStroke';
  private pointerId = -1;
  private stroke: Active | null = null;
  /** Ctrl (⌘) held: Add and Subtract swap; a pen's pressure and eraser end, as of the last event. */
  private input: BrushInput = { invert: false, pressure: 1, eraser: false };
  private warnedUnbound = false;

  protected begin(info: unknown): void {
    const e = info as ToolPointerEvent;
    this.pointerId = e.pointerId;
    this.stroke = null;
    this.warnedUnbound = false;
    this.input = inputOf(e);
    this.session.input.capture(e.pointerId);
    this.strokeAt(e.x, e.y);
  }

  /** Dabs at a canvas point; a press that started off the mesh begins its stroke at the first hit. */
  private strokeAt(x: number, y: number): void {
    const runtime = this.stroke?.runtime ?? this.session.runtime;
    const { picker, renderer } = this.session.deps;
    if (!runtime) return;
    const hit = picker.pick(x, y, runtime);
    if (!hit) return;
    if (!this.stroke) {
      const target = targetOf(this.session, hit.instance, hit.primitive);
      if (!target) return this.warnUnbound(hit.instance);
      this.stroke = this.startOn(target);
      if (!this.stroke) return this.end();
    }
    const active = this.stroke;
    if (hit.instance !== active.target.instance || hit.primitive !== active.target.primitive) return;
    const { first, end } = dab(
      active.stroke,
      active.surface,
      brushAt(this.session, hit.distance, this.input),
      hit.point,
    );
    if (end <= first) return;
    const shown = this.store.draft?.state.rig;
    renderer.updateSkinWeights(active.target.mesh, active.target.primitive, first, end - first, shown);
    this.session.schedule();
  }

  /** A stroke on a mesh that has no weights yet says so (once per stroke) instead of doing nothing. */
  private warnUnbound(instance: number): void {
    if (this.warnedUnbound) return;
    this.warnedUnbound = true;
    const rig = this.store.edit.rig;
    this.store.setStatus(unboundMessage(rig.meshes[rig.instances[instance]?.mesh]?.name || 'This mesh'));
  }

  private startOn(target: PaintTarget): Active | null {
    const s = this.store;
    const { runtime } = this.session;
    const bone = s.active;
    if (!runtime || !bone) return null;
    const joint = jointOf(s.edit, target, bone);
    if (joint < 0) {
      s.setStatus(`"${bone}" does not deform this mesh: choose one of its bones`);
      return null;
    }
    const primitive = s.edit.rig.meshes[target.mesh].primitives[target.primitive];
    const skin = primitive.skin!;
    const p = this.session.deps.paint.getState();
    const posed = new Float32Array(primitive.positions.length);
    const normals = primitive.normals ? new Float32Array(primitive.normals.length) : null;
    const method = s.view.skinning === 'linear' ? 'linear' : 'dualQuaternion';
    runtime.skinPrimitive(target.instance, target.primitive, posed, normals, method);
    const surface = surfaceFor(primitive, posed);
    const skinJoints = s.edit.rig.skins[s.edit.rig.instances[target.instance].skin].joints;
    const eye = this.session.deps.renderer.camera.viewpoint(vec3.create()); // far back in orthographic
    const under = paintableUnderLimit(s.edit, skin);
    const stroke = beginStroke(
      under.weights,
      {
        joint,
        locks: locksOf(s.edit, target, new Set(p.locked)),
        autoNormalize: p.autoNormalize,
        mirror: p.xMirror ? mirrorFor(primitive.positions, skinJoints) : null,
        filter: p.frontFacesOnly && normals ? frontFacingMask(posed, normals, eye) : null,
      },
      under.current,
    );
    s.setDraft(LABEL, setSkinWeightsIn(s.edit, target.mesh, target.primitive, stroke.live));
    return { target, stroke, surface, runtime };
  }

  override onPointerMove(e: ToolPointerEvent): Handled {
    if (e.pointerId !== this.pointerId) return false;
    this.input = inputOf(e);
    this.strokeAt(e.x, e.y);
    return false;
  }

  override onPointerDown(): Handled {
    return true; // another button during a stroke does nothing
  }

  override onPointerUp(e: ToolPointerEvent): Handled {
    if (e.pointerId !== this.pointerId) return false;
    this.confirm();
    return true;
  }

  override onKeyDown(e: ToolKeyEvent): Handled {
    if (e.key === 'Enter') return false; // the release ends a stroke
    return super.onKeyDown(e);
  }

  override onStoreChange(s: EditorStore): void {
    if (this.stroke && s.draft?.label !== LABEL) this.end();
  }

  override onExit(): void {
    super.onExit();
    this.stroke = null;
    this.session.input.release(this.pointerId);
  }

  protected commit(): void {
    const active = this.stroke;
    if (!active) return;
    this.stroke = null;
    const result = endStroke(active.stroke);
    const s = this.store;
    s.cancelDraft();
    if (result.end > result.first) s.run(paintStrokeCommand(active.target, result.after));
  }

  protected restore(): void {
    if (!this.stroke) return;
    this.stroke = null;
    if (this.store.draft?.label === LABEL) this.store.cancelDraft();
    this.store.setStatus('Paint stroke cancelled');
  }
}
