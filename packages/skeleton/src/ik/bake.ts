// Bake IK: the pinned chains solved on every frame of a clip's range and written as ordinary rotation keys,
// so that a pinned foot stays planted through a hips animation in any engine (glTF keys rotations, not IK).
import type { Clip } from '../animation/clip.types';
import { insertKeys, type NewKey } from '../animation/authoring';
import type { RigDocument } from '../document';
import { RigRuntime } from '../runtime';
import { IkRig } from './ikRig';

export interface BakeIkOptions {
  /** First and last time (seconds) keyed; both are keyed, with a key every 1/fps between. */
  readonly from: number;
  readonly to: number;
  readonly fps: number;
  /** The chains to bake, by tip; default every pinned chain posed by IK. */
  readonly tips?: readonly string[];
}

/** Where the bake refuses (a range or rate that is not a number, nothing pinned): the message says why. */
export class BakeIkError extends Error {
  override readonly name = 'BakeIkError';
}

const MAX_KEYS_PER_BONE = 100_000;

/** Clip `clip` of `doc` with a rotation key per frame of [from, to] for every bone of the baked chains and their tips. */
export function bakeIk(doc: RigDocument, clip: number, options: BakeIkOptions): Clip {
  const source = doc.clips[clip];
  if (!source) throw new BakeIkError(`There is no clip ${clip} to bake into`);
  const { from, to, fps } = options;
  if (!Number.isFinite(from) || !Number.isFinite(to) || !(to >= from) || from < 0)
    throw new BakeIkError(`Bake IK needs a range from ≥ 0 to ≥ from, not ${from}–${to} s`);
  if (!Number.isFinite(fps) || !(fps > 0)) throw new BakeIkError(`Bake IK needs a frame rate above 0, not ${fps}`);
  const frames = Math.floor((to - from) * fps + 1e-6) + 1;
  if (frames > MAX_KEYS_PER_BONE)
    throw new BakeIkError(`Bake IK of ${frames} frames is more than ${MAX_KEYS_PER_BONE}`);
  const runtime = new RigRuntime(doc);
  const wanted = options.tips ? new Set(options.tips) : null;
  const specs = (doc.ikChains ?? []).filter((c) => c.pin && c.ik && (!wanted || wanted.has(c.tip)));
  if (specs.length === 0) throw new BakeIkError('Nothing to bake: pin a hand or foot of an IK chain first');
  const ik = new IkRig(runtime.layout, specs);
  const bones = [...new Set(ik.chains.flatMap((c) => [...c.bones, c.tip]))];
  const R = runtime.pose.rotations;
  const keys: NewKey[] = [];
  for (let f = 0; f < frames; f++) {
    const time = f === frames - 1 ? to : from + f / fps;
    runtime.evaluate(clip, time);
    ik.solvePins(runtime.pose);
    for (const b of bones)
      keys.push({
        target: runtime.layout.names[b],
        path: 'rotation',
        time,
        value: [R[4 * b], R[4 * b + 1], R[4 * b + 2], R[4 * b + 3]],
        interpolation: 'linear',
      });
  }
  return insertKeys(source, keys);
}
