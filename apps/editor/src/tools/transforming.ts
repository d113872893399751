// G / R / S in Pose mode: the mouse drives the active bone's pose (Blender's modal grab, rotate, scale).
import { mat4 } from 'gl-matrix';
import type { RigRuntime, Transform } from '@bonework/skeleton';
import { setBonePoseIn } from '../commands/poseCommands';
import type { EditState } from '../model/editState';
import { dragTransform, type PoseDragKind, type ViewBasis } from '../viewport/poseDrag';
import { DraftDrag } from './draftDrag';

const LABEL: Record<PoseDragKind, string> = { grab: 'Grab', rotate: 'Rotate', scale: 'Scale' };

/** A bone's local transform in the runtime's current pose. */
export function localOf(runtime: RigRuntime, i: number): Transform {
  const { translations: T, rotations: R, scales: S } = runtime.pose;
  return {
    translation: [T[3 * i], T[3 * i + 1], T[3 * i + 2]],
    rotation: [R[4 * i], R[4 * i + 1], R[4 * i + 2], R[4 * i + 3]],
    scale: [S[3 * i], S[3 * i + 1], S[3 * i + 2]],
  };
}

export class Transforming extends DraftDrag {
  readonly id = 'transforming';
  private kind: PoseDragKind = 'grab';
  private bone = '';
  private base!: EditState;
  private start!: Transform;
  private parentWorld!: ArrayLike<number>;
  private basis!: ViewBasis;

  /** `info`: the PoseDragKind; the mode has checked that the active bone is in the runtime. */
  protected begin(info: unknown): void {
    const runtime = this.session.runtime!;
    const s = this.store;
    this.kind = info as PoseDragKind;
    this.bone = s.active!;
    const i = runtime.layout.indexOf(this.bone);
    this.start = localOf(runtime, i);
    const parent = runtime.layout.parents[i];
    const world = runtime.pose.world;
    this.parentWorld = parent >= 0 ? world.slice(16 * parent, 16 * parent + 16) : mat4.create();
    const head = [world[16 * i + 12], world[16 * i + 13], world[16 * i + 14]];
    this.basis = { view: this.session.deps.renderer.camera.view, worldPerPixel: this.session.worldPerPixelAt(head) };
    this.base = s.edit;
    const label = LABEL[this.kind];
    this.startDraft(`${label} "${this.bone}"`, label, setBonePoseIn(this.base, this.bone, this.start));
  }

  protected stateAt(dx: number, dy: number): EditState {
    const t = dragTransform(this.kind, this.start, this.parentWorld, this.basis, dx, dy);
    return setBonePoseIn(this.base, this.bone, t);
  }
}
