// IK in the editor, as pure functions of the edit state: a chain solved toward a target (the handle drag), its
// pole moved, its tip pinned, and pins held after any pose change. Each writes ordinary hand-set local
// rotations into `state.pose`, so keying an IK pose is keying rotations (Insert keyframe, Auto key).
import {
  edits,
  IkRig,
  RigRuntime,
  rotationOfMatrix,
  type IkRigChain,
  type Quat,
  type RigDocument,
  type Transform,
  type Vec3,
} from '@bonework/skeleton';
import type { EditState, PoseEdits } from '../model/editState';

interface Posed {
  readonly runtime: RigRuntime;
  readonly ik: IkRig;
}

// One runtime for the last document: a drag asks for the same one on every pointer move.
let cache: { rig: RigDocument; runtime: RigRuntime; ik: IkRig } | null = null;

function rigFor(rig: RigDocument): Posed | null {
  if (cache?.rig !== rig) {
    try {
      const runtime = new RigRuntime(rig);
      cache = { rig, runtime, ik: new IkRig(runtime.layout, rig.ikChains ?? []) };
    } catch {
      return null; // a document that cannot be drawn cannot be posed either
    }
  }
  return cache;
}

/** The pose the viewport shows for `state` (clip at `time`, hand-set pose over it), world matrices current. */
export function posed(state: EditState, clip: number | null, time: number): Posed | null {
  const p = rigFor(state.rig);
  if (!p) return null;
  const { runtime } = p;
  try {
    runtime.evaluate(clip !== null && state.rig.clips[clip] ? clip : null, time);
  } catch {
    runtime.evaluate(null, time);
  }
  const { translations, rotations, scales } = runtime.pose;
  for (const [name, t] of Object.entries(state.pose)) {
    const i = runtime.layout.indexOf(name);
    if (i < 0) continue;
    translations.set(t.translation, 3 * i);
    rotations.set(t.rotation, 4 * i);
    scales.set(t.scale, 3 * i);
  }
  runtime.pose.computeWorld();
  return p;
}

function localOf(runtime: RigRuntime, i: number): Transform {
  const { translations: T, rotations: R, scales: S } = runtime.pose;
  return {
    translation: [T[3 * i], T[3 * i + 1], T[3 * i + 2]],
    rotation: [R[4 * i], R[4 * i + 1], R[4 * i + 2], R[4 * i + 3]],
    scale: [S[3 * i], S[3 * i + 1], S[3 * i + 2]],
  };
}

/** The hand-set pose with `bones` written from the runtime where they differ from what `before` shows. */
function writeBones(state: EditState, runtime: RigRuntime, bones: Iterable<number>, before: Float32Array): PoseEdits {
  let next: Record<string, Transform> | null = null;
  const R = runtime.pose.rotations;
  for (const b of bones) {
    const moved = [0, 1, 2, 3].some((k) => Math.abs(R[4 * b + k] - before[4 * b + k]) > 1e-7);
    if (!moved) continue;
    next ??= { ...state.pose };
    next[runtime.layout.names[b]] = localOf(runtime, b);
  }
  return next ?? state.pose;
}

function tipPin(runtime: RigRuntime, tip: number): { position: Vec3; rotation: Quat } {
  const w = runtime.pose.worldViews[tip];
  const r = new Float64Array(4);
  rotationOfMatrix(r, w);
  return { position: [w[12], w[13], w[14]], rotation: [r[0], r[1], r[2], r[3]] };
}

const chainOf = (p: Posed, tip: string): IkRigChain | null => p.ik.chainOf(tip);

/** The chain ending at `tip` solved so that its tip reaches `target` (world); a pinned tip's pin moves with it. */
export function ikPoseIn(
  state: EditState,
  clip: number | null,
  time: number,
  tip: string,
  target: ArrayLike<number>,
): EditState {
  const p = posed(state, clip, time);
  const chain = p && chainOf(p, tip);
  if (!p || !chain) return state;
  const before = p.runtime.pose.rotations.slice();
  p.ik.solve(p.runtime.pose, chain, target);
  const pose = writeBones(state, p.runtime, chain.bones, before);
  const rig = chain.spec.pin ? edits.setIkPin(state.rig, tip, tipPin(p.runtime, chain.tip)) : state.rig;
  return pose === state.pose && rig === state.rig ? state : { ...state, rig, pose };
}

/** The pole of the chain at `tip` moved to `world`; the chain turns toward it with its tip where it was. */
export function ikPoleIn(
  state: EditState,
  clip: number | null,
  time: number,
  tip: string,
  world: ArrayLike<number>,
): EditState {
  const p = posed(state, clip, time);
  const chain = p && chainOf(p, tip);
  if (!p || !chain || chain.spec.kind !== 'two-bone') return state;
  const pole = p.ik.poleLocal(p.runtime.pose, chain, world);
  if (!pole) return state;
  const w = p.runtime.pose.worldViews[chain.tip];
  const target = [w[12], w[13], w[14]];
  return ikPoseIn({ ...state, rig: edits.setIkPole(state.rig, tip, pole) }, clip, time, tip, target);
}

/** Pins the chain's tip where it is shown now (position and rotation), or with false frees it. */
export function ikPinIn(state: EditState, clip: number | null, time: number, tip: string, pinned: boolean): EditState {
  if (!pinned) return { ...state, rig: edits.setIkPin(state.rig, tip, null) };
  const p = posed(state, clip, time);
  const chain = p && chainOf(p, tip);
  if (!p || !chain) return state;
  return { ...state, rig: edits.setIkPin(state.rig, tip, tipPin(p.runtime, chain.tip)) };
}

/**
 * After a pose change (`before` → `after`), every pinned IK chain puts its tip back on its pin: what the user
 * moved (the hips, the chest) moves, the pinned hand or foot stays. Unchanged pose or no pin: `after` itself.
 */
export function withPinsHeld(before: EditState, after: EditState, clip: number | null, time: number): EditState {
  if (after.pose === before.pose) return after;
  const pinned = (after.rig.ikChains ?? []).some((c) => c.pin && c.ik);
  if (!pinned) return after;
  const p = posed(after, clip, time);
  if (!p) return after;
  const rotations = p.runtime.pose.rotations.slice();
  p.ik.solvePins(p.runtime.pose);
  const bones = p.ik.chains.filter((c) => c.spec.pin && c.spec.ik).flatMap((c) => [...c.bones, c.tip]);
  const pose = writeBones(after, p.runtime, bones, rotations);
  return pose === after.pose ? after : { ...after, pose };
}

export interface IkHandle {
  readonly tip: string;
  readonly kind: 'tip' | 'pole';
  readonly position: Vec3;
  readonly pinned: boolean;
}

/** The handles of the chains posed by IK, in the runtime's current pose (world matrices current). */
export function ikHandlesOf(rig: RigDocument, runtime: RigRuntime): IkHandle[] {
  const chains = rig.ikChains ?? [];
  if (chains.length === 0) return [];
  const ik = ikRigOf(rig, runtime);
  const handles: IkHandle[] = [];
  const pole = [0, 0, 0];
  for (const chain of ik.chains) {
    if (!chain.spec.ik) continue;
    const w = runtime.pose.worldViews[chain.tip];
    handles.push({ tip: chain.spec.tip, kind: 'tip', position: [w[12], w[13], w[14]], pinned: !!chain.spec.pin });
    if (ik.poleWorld(pole, runtime.pose, chain))
      handles.push({ tip: chain.spec.tip, kind: 'pole', position: [pole[0], pole[1], pole[2]], pinned: false });
  }
  return handles;
}

const rigs = new WeakMap<object, IkRig>();

/** The IkRig of a document's chains on a runtime's layout (one per chain list and layout). */
function ikRigOf(rig: RigDocument, runtime: RigRuntime): IkRig {
  const key = rig.ikChains ?? [];
  let ik = rigs.get(key);
  if (!ik || ik.layout !== runtime.layout) {
    ik = new IkRig(runtime.layout, key);
    rigs.set(key, ik);
  }
  return ik;
}
