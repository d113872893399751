// Blender's modal G / R / S, for any bone transform (a pose in Pose mode, a rest in Edit mode): grab follows the
// mouse in the view plane, rotate turns by the angle the mouse sweeps around the pivot (the bone's head on screen),
// scale by the distance to the pivot over the distance at the start. X / Y / Z constrain to the world axis, again
// to the bone's own, a third time to none; typed numbers set the value (degrees, units, a factor); Shift makes the
// mouse count a tenth; Ctrl snaps (5°, 0.1 units, 0.1). The header line is the status bar. Confirming an edit that
// changes nothing records no undo step. The math is transformMath.ts (the gizmo shares it).
import { mat4, vec3 } from 'gl-matrix';
import type { Transform, Vec3 } from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import { DraftDrag } from './draftDrag';
import type { Handled, ToolKeyEvent, ToolPointerEvent } from './stateNode';
import {
  AXIS_NAMES,
  NO_TYPED_VALUE,
  PRECISION,
  SNAP,
  amountAlongAxis,
  applyGrab,
  applyLocalRotate,
  applyRotate,
  applyScale,
  isTyping,
  nextConstraint,
  sameTransform,
  scaleFactor,
  showTyped,
  snap,
  sweptAngle,
  typeKey,
  typedNumber,
  type Axis,
  type Constraint,
  type TransformKind,
  type TypedValue,
} from './transformMath';

/** What a transform works on, from the subclass's begin(). */
export interface TransformSubject {
  readonly kind: TransformKind;
  /** The bone's local transform when the drag began. */
  readonly start: Transform;
  /** The parent's world matrix (identity for a root) in the pose shown. */
  readonly parentWorld: ArrayLike<number>;
  /** The bone's head in world space: the pivot. */
  readonly pivot: Vec3;
  readonly title: string;
  readonly cancelName: string;
  /** The document shown first (the start, plus whatever the tool added, e.g. an extruded bone). */
  readonly first: EditState;
  /** Whether confirming records a step even when the transform is unchanged (an extruded bone). */
  readonly changesAnyway?: boolean;
}

const KIND_WORD: Record<TransformKind, string> = { grab: 'D', rotate: 'Rot', scale: 'Scale' };

export abstract class ModalTransform extends DraftDrag {
  protected kind: TransformKind = 'grab';
  protected start!: Transform;
  private parentWorld!: ArrayLike<number>;
  private pivotWorld!: Vec3;
  private changesAnyway = false;
  /** The pivot and the mouse, in canvas CSS pixels: where it began, where it is (Shift slows it), where it was. */
  private pivot: [number, number] = [0, 0];
  private startCursor: [number, number] = [0, 0];
  private cursor: [number, number] = [0, 0];
  private lastRaw: [number, number] = [0, 0];
  /** When the transform began (performance.now's clock, as pointer events' `time`). */
  private beganAt = 0;
  /** Radians swept around the pivot so far (whole turns count). */
  private swept = 0;
  private snapping = false;
  private constraint: Constraint | null = null;
  private typed: TypedValue = NO_TYPED_VALUE;
  private worldPerPixel = 0;
  private view!: ArrayLike<number>;
  /** The value as the status bar shows it, from the last transformNow(). */
  private shown = '';

  /** The document with the bone's local transform set to `t`. */
  protected abstract stateFor(t: Transform): EditState;

  /** Call from begin(): shows the first draft and starts following the mouse. */
  protected beginTransform(subject: TransformSubject): void {
    const { session } = this;
    this.kind = subject.kind;
    this.start = subject.start;
    this.parentWorld = subject.parentWorld;
    this.pivotWorld = subject.pivot;
    this.changesAnyway = subject.changesAnyway ?? false;
    this.view = session.deps.renderer.camera.view;
    this.worldPerPixel = session.worldPerPixelAt(subject.pivot);
    this.pivot = session.toScreen(subject.pivot);
    const { x, y } = session.input.pointer;
    this.beganAt = performance.now();
    this.startCursor = [x, y];
    this.cursor = [x, y];
    this.lastRaw = [x, y];
    this.swept = 0;
    this.snapping = false;
    this.constraint = null;
    this.typed = NO_TYPED_VALUE;
    this.startDraft(subject.title, subject.cancelName, subject.first);
    this.showStatus();
  }

  protected stateAt(): EditState {
    return this.stateFor(this.transformNow());
  }

  /**
   * A finger or pen has no hover, so touching down does not confirm (the on-screen ✓ does): the mouse's stand-in
   * jumps to it with the value kept as it is, and the drag from there goes on with the transform.
   */
  override onPointerDown(e: ToolPointerEvent): Handled {
    if (e.pointerType !== 'touch' && e.pointerType !== 'pen') return super.onPointerDown(e);
    if (!e.inside) return super.onPointerDown(e);
    const touch: [number, number] = [e.x, e.y];
    if (this.kind === 'scale') {
      // Keep the factor: the start moves to where the touch's distance from the pivot means the same factor.
      const factor = scaleFactor(this.pivot, this.startCursor, this.cursor);
      const k = factor > 1e-6 ? 1 / factor : 1;
      this.startCursor = [
        this.pivot[0] + (touch[0] - this.pivot[0]) * k,
        this.pivot[1] + (touch[1] - this.pivot[1]) * k,
      ];
    } else {
      // Keep the offset (grab); a turn keeps its swept angle, which the jump does not add to.
      this.startCursor = [
        this.startCursor[0] + touch[0] - this.cursor[0],
        this.startCursor[1] + touch[1] - this.cursor[1],
      ];
    }
    this.cursor = touch;
    this.lastRaw = touch;
    return true;
  }

  override onPointerMove(e: ToolPointerEvent): Handled {
    if (!e.inside) return false;
    // A move made before the key was pressed but handed over after it (Chromium delivers moves once per frame,
    // a key at once): the pointer was there when the transform began. It is the start, not part of the drag.
    if (e.time !== undefined && e.time < this.beganAt) {
      this.startCursor = [e.x, e.y];
      this.cursor = [e.x, e.y];
      this.lastRaw = [e.x, e.y];
      return false;
    }
    const step = e.shift ? PRECISION : 1;
    const before = this.cursor;
    this.cursor = [before[0] + (e.x - this.lastRaw[0]) * step, before[1] + (e.y - this.lastRaw[1]) * step];
    this.lastRaw = [e.x, e.y];
    this.swept += sweptAngle(this.pivot, before, this.cursor);
    this.snapping = e.ctrl;
    this.refresh();
    return false;
  }

  override onKeyDown(e: ToolKeyEvent): Handled {
    if (e.key === 'Control') {
      this.snapping = true;
      this.refresh();
      return true;
    }
    if (!e.ctrl && !e.alt) {
      const axis = 'xyz'.indexOf(e.key.toLowerCase());
      if (axis >= 0 && e.key.length === 1) {
        this.constraint = nextConstraint(this.constraint, axis as Axis);
        this.refresh();
        return true;
      }
      const typed = typeKey(this.typed, e.key);
      if (typed) {
        this.typed = typed;
        this.refresh();
        return true;
      }
    }
    return super.onKeyDown(e);
  }

  protected override commit(): void {
    const s = this.store;
    if (!this.changesAnyway && s.draft?.label === this.title && sameTransform(this.transformNow(), this.start)) {
      s.cancelDraft();
      s.setStatus(`${this.cancelName}: nothing changed (no undo step)`);
      return;
    }
    super.commit();
  }

  private refresh(): void {
    this.store.setDraft(this.title, this.stateAt());
    this.showStatus();
  }

  /** The world axis the constraint means (the bone's own, turned into the world, for a local one). */
  private axisOf(c: Constraint): Vec3 {
    const out = vec3.create();
    if (c.space === 'global') {
      out[c.axis] = 1;
      return [out[0], out[1], out[2]];
    }
    const { translation: t, rotation: r, scale: s } = this.start;
    const local = mat4.fromRotationTranslationScale(mat4.create(), r, t, s);
    const world = mat4.multiply(local, this.parentWorld as mat4, local);
    vec3.set(out, world[4 * c.axis], world[4 * c.axis + 1], world[4 * c.axis + 2]);
    vec3.normalize(out, out);
    return [out[0], out[1], out[2]];
  }

  /** The camera's axis towards the viewer: a turn about it is counter-clockwise on screen. */
  private towardViewer(): Vec3 {
    const v = this.view;
    return [v[2], v[6], v[10]];
  }

  /** The bone's local transform for the mouse, the constraint and the typed value now. */
  private transformNow(): Transform {
    const typed = typedNumber(this.typed);
    const snapTo = (value: number, step: number) => (this.snapping && typed === null ? snap(value, step) : value);
    const c = this.constraint;
    const dx = this.cursor[0] - this.startCursor[0];
    const dy = this.cursor[1] - this.startCursor[1];
    if (this.kind === 'grab') {
      if (!c && typed === null) {
        const v = this.view,
          w = this.worldPerPixel;
        const offset = [0, 1, 2].map((k) => snapTo((v[4 * k] * dx - v[4 * k + 1] * dy) * w, SNAP.grab));
        this.shown = offset.map((o) => o.toFixed(3)).join(' ');
        return applyGrab(this.start, this.parentWorld, offset);
      }
      // A typed distance without an axis goes along X, as in Blender.
      const axis = this.axisOf(c ?? { axis: 0, space: 'global' });
      const amount = typed ?? snapTo(amountAlongAxis([dx, dy], this.perUnit(axis), this.worldPerPixel), SNAP.grab);
      this.shown = amount.toFixed(3);
      return applyGrab(
        this.start,
        this.parentWorld,
        axis.map((a) => a * amount),
      );
    }
    if (this.kind === 'rotate') {
      const axis = c ? this.axisOf(c) : this.towardViewer();
      // The mouse turns the bone the way it sweeps on screen: about an axis pointing away, the angle is negated.
      const facing = vec3.dot(axis, this.towardViewer()) < 0 ? -1 : 1;
      const angle = typed !== null ? (typed * Math.PI) / 180 : snapTo(this.swept * facing, SNAP.rotate);
      this.shown = `${((angle * 180) / Math.PI).toFixed(1)}°`;
      if (c?.space === 'local') return applyLocalRotate(this.start, c.axis, angle);
      return applyRotate(this.start, this.parentWorld, axis, angle);
    }
    const factor = typed ?? snapTo(scaleFactor(this.pivot, this.startCursor, this.cursor), SNAP.scale);
    this.shown = factor.toFixed(3);
    return applyScale(this.start, factor, c ? c.axis : null);
  }

  /** Pixels on screen per world unit along `axis` at the pivot. */
  private perUnit(axis: Vec3): [number, number] {
    const length = this.worldPerPixel * 100;
    const p = this.pivotWorld;
    const [x, y] = this.session.toScreen([p[0] + axis[0] * length, p[1] + axis[1] * length, p[2] + axis[2] * length]);
    return [(x - this.pivot[0]) / length, (y - this.pivot[1]) / length];
  }

  /** Blender's header, in the status bar: the value (typed in brackets), the axis, and how to go on. */
  private showStatus(): void {
    this.transformNow();
    const typing = isTyping(this.typed);
    const value = typing ? `[${showTyped(this.typed)}]${this.kind === 'rotate' ? '°' : ''}` : this.shown;
    const along = axisText(this.kind, this.constraint, typing);
    this.store.setStatus(
      `${this.title} — ${KIND_WORD[this.kind]}: ${value}${along}${this.snapping ? ' (snap)' : ''} · ` +
        'X/Y/Z axis (twice: local), type a value, Ctrl snaps, Shift precise · click or Enter confirms, Esc cancels',
    );
  }
}

/** Which axis the header names: the constraint's, X for a typed move, the view axis for a free turn. */
function axisText(kind: TransformKind, c: Constraint | null, typing: boolean): string {
  if (kind === 'scale') return c ? ` along the bone's ${AXIS_NAMES[c.axis]}` : '';
  if (c) return ` ${kind === 'rotate' ? 'about' : 'along'} ${c.space} ${AXIS_NAMES[c.axis]}`;
  if (kind === 'rotate') return ' about the view axis';
  return typing ? ' along global X' : '';
}
