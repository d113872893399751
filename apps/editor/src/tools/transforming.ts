// G / R / S in Pose mode: Blender's modal grab, rotate and scale of the active bone's pose (see modalTransform.ts).
import { mat4 } from 'gl-matrix';
import type { RigRuntime, Transform } from '@bonework/skeleton';
import { setBonePoseIn } from '../commands/poseCommands';
import type { EditState } from '../model/editState';
import { ModalTransform } from './modalTransform';
import type { TransformKind } from './transformMath';

const LABEL: Record<TransformKind, string> = { grab: 'Grab', rotate: 'Rotate', scale: 'Scale' };

/** A bone's local transform in the runtime's current pose. */
export function localOf(runtime: RigRuntime, i: number): Transform {
  const { translations: T, rotations: R, scales: S } = runtime.pose;
  return {
    translation: [T[3 * i], T[3 * i + 1], T[3 * i + 2]],
    rotation: [R[4 * i], R[4 * i + 1], R[4 * i + 2], R[4 * i + 3]],
    scale: [S[3 * i], S[3 * i + 1], S[3 * i + 2]],
  };
}

export class Transforming extends ModalTransform {
  readonly id = 'transforming';
  private bone = '';
  private base!: EditState;

  /** `info`: the TransformKind; the mode has checked that the active bone is in the runtime. */
  protected begin(info: unknown): void {
    const runtime = this.session.runtime!;
    const s = this.store;
    const kind = info as TransformKind;
    this.bone = s.active!;
    const i = runtime.layout.indexOf(this.bone);
    const start = localOf(runtime, i);
    const parent = runtime.layout.parents[i];
    const world = runtime.pose.world;
    this.base = s.edit;
    const label = LABEL[kind];
    this.beginTransform({
      kind,
      start,
      parentWorld: parent >= 0 ? world.slice(16 * parent, 16 * parent + 16) : mat4.create(),
      pivot: [world[16 * i + 12], world[16 * i + 13], world[16 * i + 14]],
      title: `${label} "${this.bone}"`,
      cancelName: label,
      first: setBonePoseIn(this.base, this.bone, start),
    });
  }

  protected stateFor(t: Transform): EditState {
    return setBonePoseIn(this.base, this.bone, t);
  }
}
