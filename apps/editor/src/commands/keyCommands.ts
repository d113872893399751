// Key commands: insert, delete, move and paste keys and set their interpolation, each one undo step.
// Keys are edited through packages/skeleton's authoring functions; the document keeps glTF tracks.
import {
  TrackSampler,
  deleteKeys,
  insertKeys,
  moveKeys,
  pasteKeys,
  setKeyInterpolation,
  boneIndex,
  type Clip,
  type KeyClipboard,
  type KeyInterpolation,
  type KeyRef,
  type NewKey,
  type Transform,
  type TrackPath,
  type Vec3,
  type Quat,
} from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';
import { createClipIn } from './clipCommands';

/** What "Insert keyframe" keys: Blender's Location, Rotation, Scale, or all three. */
export type KeyChannels = 'location' | 'rotation' | 'scale' | 'all';

const PATHS_OF: Record<KeyChannels, readonly ('translation' | 'rotation' | 'scale')[]> = {
  location: ['translation'],
  rotation: ['rotation'],
  scale: ['scale'],
  all: ['translation', 'rotation', 'scale'],
};

const CHANNEL_LABEL: Record<KeyChannels, string> = {
  location: 'location',
  rotation: 'rotation',
  scale: 'scale',
  all: 'location, rotation and scale',
};

function sampleInto(clip: Clip, target: string, path: TrackPath, time: number, fallback: readonly number[]): number[] {
  const track = clip.tracks.find((t) => t.target === target && t.path === path);
  if (!track) return [...fallback];
  const sampler = new TrackSampler(track);
  const out = new Float32Array(sampler.components);
  sampler.sample(time, out, 0);
  return Array.from(out);
}

/** The bone's local transform as the clip has it at `time` (rest where it does not animate the bone). */
export function clipPoseOf(state: EditState, clip: number | null, time: number, bone: string): Transform {
  const rest = state.rig.skeleton.bones[boneIndex(state.rig.skeleton, bone)]?.rest;
  if (!rest) throw new Error(`no bone "${bone}"`);
  const c = clip !== null ? state.rig.clips[clip] : undefined;
  if (!c) return rest;
  return {
    translation: sampleInto(c, bone, 'translation', time, rest.translation) as Vec3,
    rotation: sampleInto(c, bone, 'rotation', time, rest.rotation) as Quat,
    scale: sampleInto(c, bone, 'scale', time, rest.scale) as Vec3,
  };
}

/** The bone's local transform as the viewport shows it: the hand-set pose, else the clip at `time`, else rest. */
export function shownPoseOf(state: EditState, clip: number | null, time: number, bone: string): Transform {
  return state.pose[bone] ?? clipPoseOf(state, clip, time, bone);
}

const near = (a: readonly number[], b: readonly number[], sign = 1) =>
  a.every((x, i) => Math.abs(x - sign * b[i]) < 1e-5);

function sameTransform(a: Transform, b: Transform): boolean {
  const dot = a.rotation.reduce((d, x, i) => d + x * b.rotation[i], 0);
  return near(a.translation, b.translation) && near(a.rotation, b.rotation, dot < 0 ? -1 : 1) && near(a.scale, b.scale);
}

/**
 * Hand-set poses of `bones` that the clip now reproduces at `time` are dropped, so that the bone follows
 * its keys when the playhead moves (a pose that still differs, e.g. in a channel not keyed, stays).
 */
function dropKeyedPoses(state: EditState, clip: number, time: number, bones: readonly string[]): EditState {
  let pose: Record<string, Transform> | null = null;
  for (const bone of bones) {
    const hand = state.pose[bone];
    if (hand && sameTransform(hand, clipPoseOf(state, clip, time, bone))) {
      pose ??= { ...state.pose };
      delete pose[bone];
    }
  }
  return pose ? { ...state, pose } : state;
}

function replaceClip(state: EditState, index: number, clip: Clip): EditState {
  const clips = state.rig.clips.slice();
  clips[index] = clip;
  return { ...state, rig: { ...state.rig, clips } };
}

/** The keys to insert for bones from the shown pose. */
function keysFor(
  state: EditState,
  clip: number | null,
  time: number,
  bones: readonly string[],
  paths: readonly ('translation' | 'rotation' | 'scale')[],
): NewKey[] {
  return bones.flatMap((bone) => {
    const shown = shownPoseOf(state, clip, time, bone);
    return paths.map((path) => ({ target: bone, path, time, value: shown[path] }));
  });
}

/**
 * Keys `bones` at `time` from the pose currently shown, into clip `clip` (with null, into a new clip,
 * appended as the last one: the caller makes it the active clip).
 */
export function insertKeyframeIn(
  state: EditState,
  clip: number | null,
  time: number,
  bones: readonly string[],
  channels: KeyChannels,
  paths = PATHS_OF[channels],
): EditState {
  if (bones.length === 0) return state;
  let s = state;
  let index = clip;
  if (index === null || !s.rig.clips[index]) {
    s = createClipIn(s, 'Clip');
    index = s.rig.clips.length - 1;
  }
  const keys = keysFor(state, clip, time, bones, paths);
  s = replaceClip(s, index, insertKeys(s.rig.clips[index], keys));
  return dropKeyedPoses(s, index, time, bones);
}

export const insertKeyframeCommand = (
  clip: number | null,
  time: number,
  bones: readonly string[],
  channels: KeyChannels,
): Command => ({
  label: `Insert ${CHANNEL_LABEL[channels]} key${bones.length === 1 ? ` for "${bones[0]}"` : `s for ${bones.length} bones`} at ${time.toFixed(2)} s`,
  apply: (s) => insertKeyframeIn(s, clip, time, bones, channels),
});

/**
 * Auto key: after an edit that changed hand-set poses, keys the channels that changed (against what was
 * shown before) of those bones at `time`, in the same undo step. Edits of anything but the pose pass.
 */
export function autoKeyIn(before: EditState, after: EditState, clip: number | null, time: number): EditState {
  if (after.pose === before.pose || after.rig.skeleton !== before.rig.skeleton) return after;
  let state = after;
  let index = clip !== null && after.rig.clips[clip] ? clip : null;
  for (const [bone, hand] of Object.entries(after.pose)) {
    if (before.pose[bone] === hand) continue;
    const was = shownPoseOf(before, clip, time, bone);
    const paths = (['translation', 'rotation', 'scale'] as const).filter((p) => !near(was[p], hand[p]));
    if (paths.length === 0) continue;
    state = insertKeyframeIn(state, index, time, [bone], 'all', paths);
    index ??= state.rig.clips.length - 1; // the clip keying created
  }
  return state;
}

const keyWord = (refs: readonly KeyRef[]) => (refs.length === 1 ? 'key' : `${refs.length} keys`);

/** A command that edits one clip; an edit that returns the same clip changes nothing (and records no undo step). */
export function onClip(clip: number, label: string, edit: (c: Clip) => Clip): Command {
  return {
    label,
    apply: (s) => {
      const c = s.rig.clips[clip];
      if (!c) return s;
      const next = edit(c);
      return next === c ? s : replaceClip(s, clip, next);
    },
  };
}

export const deleteKeysCommand = (clip: number, refs: readonly KeyRef[]): Command =>
  onClip(clip, `Delete ${keyWord(refs)}`, (c) => (refs.length ? deleteKeys(c, refs) : c));

export const moveKeysCommand = (clip: number, refs: readonly KeyRef[], dt: number): Command =>
  onClip(clip, `Move ${keyWord(refs)} by ${dt >= 0 ? '+' : ''}${dt.toFixed(2)} s`, (c) => moveKeys(c, refs, dt));

export const pasteKeysCommand = (clip: number, board: KeyClipboard, time: number): Command =>
  onClip(clip, `Paste ${board.keys.length === 1 ? 'key' : `${board.keys.length} keys`} at ${time.toFixed(2)} s`, (c) =>
    board.keys.length ? pasteKeys(c, board, time) : c,
  );

export const setInterpolationCommand = (
  clip: number,
  refs: readonly KeyRef[],
  interpolation: KeyInterpolation,
): Command =>
  onClip(clip, `Set ${keyWord(refs)} to ${interpolation}`, (c) =>
    refs.length ? setKeyInterpolation(c, refs, interpolation) : c,
  );
