// Weight painting as commands: a stroke, a tool or an inspector edit replaces one primitive's SkinWeights
// with new arrays (packages/skeleton caches skins by array identity, so weights are never edited in place
// in a committed document). History keeps the state before, so undo swaps the old arrays back.
import {
  edits,
  buildAdjacency,
  buildPaintMirror,
  cleanWeights,
  mirrorWeights,
  smoothAll,
  limitTotal,
  normalizeAll,
  paintableFromSkin,
  recordEdit,
  setVertexWeight,
  type JointLocks,
  type PaintableWeights,
  type SkinWeights,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';

/** Which weights are painted: a primitive of a mesh, through a skinned instance (whose skin names the joints). */
export interface PaintTarget {
  readonly instance: number;
  readonly mesh: number;
  readonly primitive: number;
}

/** `state` with the primitive's skin weights replaced (the meshes and primitives on the path are copied). */
export function setSkinWeightsIn(state: EditState, mesh: number, primitive: number, skin: SkinWeights): EditState {
  const rig = state.rig;
  const old = rig.meshes[mesh]?.primitives[primitive];
  if (!old) throw new RangeError(`no primitive ${primitive} of mesh ${mesh}`);
  if (old.skin === skin) return state;
  const primitives = rig.meshes[mesh].primitives.map((p, i) => (i === primitive ? { ...p, skin } : p));
  const meshes = rig.meshes.map((m, i) => (i === mesh ? { ...m, primitives } : m));
  return { ...state, rig: { ...rig, meshes } };
}

/** The weights a stroke ended with (`endStroke(...).after`) as one undo step. */
export function paintStrokeCommand(target: PaintTarget, after: SkinWeights, label = 'Paint stroke'): Command {
  return { label, apply: (state) => setSkinWeightsIn(state, target.mesh, target.primitive, after) };
}

/** The skin's joint index of a bone for the target's instance, or -1. */
export function jointOf(state: EditState, target: PaintTarget, bone: string): number {
  const skin = state.rig.skins[state.rig.instances[target.instance]?.skin ?? -1];
  return skin ? skin.joints.indexOf(bone) : -1;
}

/** Per-joint locks of the target's skin from locked bone names (null when none is locked). */
export function locksOf(state: EditState, target: PaintTarget, locked: ReadonlySet<string>): JointLocks {
  const skin = state.rig.skins[state.rig.instances[target.instance]?.skin ?? -1];
  if (!skin || locked.size === 0) return null;
  return Uint8Array.from(skin.joints, (name) => (locked.has(name) ? 1 : 0));
}

/**
 * The working form of a skin under the document's influence limit, and the skin it writes into (widened to 8
 * slots when the limit is 8): painting never makes a vertex exceed the limit, and a limit of 8 has room.
 */
export function paintableUnderLimit(
  state: EditState,
  skin: SkinWeights,
): { readonly weights: PaintableWeights; readonly current: SkinWeights } {
  const limit = edits.influenceLimitOf(state.rig);
  return { weights: paintableFromSkin(skin, limit), current: edits.widenWeights(skin, limit) };
}

/** An in-place edit of the working weights, recorded as an undo step that keeps untouched vertices byte-identical. */
export function weightEditCommand(
  target: PaintTarget,
  label: string,
  edit: (weights: PaintableWeights, state: EditState) => void,
): Command {
  return {
    label,
    apply: (state) => {
      const current = state.rig.meshes[target.mesh]?.primitives[target.primitive]?.skin;
      if (!current) return state;
      const under = paintableUnderLimit(state, current);
      const { after } = recordEdit(under.weights, (w) => edit(w, state), under.current);
      return setSkinWeightsIn(state, target.mesh, target.primitive, after);
    },
  };
}

/** The vertex inspector: types one bone's weight on one vertex (the others rescale when auto-normalizing). */
export function setVertexWeightCommand(
  target: PaintTarget,
  vertex: number,
  bone: string,
  weight: number,
  options: { readonly locked?: ReadonlySet<string>; readonly autoNormalize?: boolean } = {},
): Command {
  return weightEditCommand(target, `Set weight of "${bone}" on vertex ${vertex}`, (w, state) => {
    const joint = jointOf(state, target, bone);
    if (joint < 0) return;
    setVertexWeight(
      w,
      vertex,
      joint,
      Math.min(1, Math.max(0, weight)),
      locksOf(state, target, options.locked ?? new Set()),
      options.autoNormalize ?? true,
    );
  });
}

export const normalizeAllCommand = (target: PaintTarget, locked: ReadonlySet<string>): Command =>
  weightEditCommand(target, 'Normalize all', (w, state) => void normalizeAll(w, locksOf(state, target, locked)));

export const limitTotalCommand = (target: PaintTarget, count: number, locked: ReadonlySet<string>): Command =>
  weightEditCommand(
    target,
    `Limit total to ${count}`,
    (w, state) => void limitTotal(w, count, locksOf(state, target, locked)),
  );

export const cleanWeightsCommand = (target: PaintTarget, threshold: number, locked: ReadonlySet<string>): Command =>
  weightEditCommand(
    target,
    `Clean weights below ${threshold}`,
    (w, state) => void cleanWeights(w, threshold, locksOf(state, target, locked)),
  );

/** One Jacobi smoothing pass over the whole primitive (neighbours welded by position). */
export const smoothAllCommand = (target: PaintTarget, locked: ReadonlySet<string>, factor = 0.5): Command =>
  weightEditCommand(target, 'Smooth all', (w, state) => {
    const prim = state.rig.meshes[target.mesh].primitives[target.primitive];
    smoothAll(w, buildAdjacency(prim.positions, prim.indices), 1, factor, locksOf(state, target, locked));
  });

/** Copies the left side's (+x) weights onto the right side's twins, with each bone replaced by its twin. */
export const mirrorWeightsCommand = (target: PaintTarget): Command =>
  weightEditCommand(target, 'Mirror weights left → right', (w, state) => {
    const prim = state.rig.meshes[target.mesh].primitives[target.primitive];
    const joints = state.rig.skins[state.rig.instances[target.instance].skin].joints;
    mirrorWeights(w, prim.positions, buildPaintMirror(prim.positions, joints), 'left-to-right');
  });
