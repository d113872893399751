import { describe, expect, it } from 'vitest';
import { keyedTrack, type Quat, type Transform } from '@bonework/skeleton';
import { setBonePoseCommand } from '../src/commands/poseCommands';
import {
  autoKeyIn,
  clipPoseOf,
  deleteKeysCommand,
  insertKeyframeCommand,
  moveKeysCommand,
  pasteKeysCommand,
  setInterpolationCommand,
  shownPoseOf,
} from '../src/commands/keyCommands';
import { createEditorStore } from '../src/store/store';
import { timelineStore } from '../src/timeline/timelineStore';
import { copyKeys } from '@bonework/skeleton';
import { makeRig } from './fixtures';

const turnZ = (deg: number): Quat => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];
const angleZ = (q: readonly number[]) => (2 * Math.atan2(q[2], q[3]) * 180) / Math.PI;

function opened() {
  const store = createEditorStore();
  store.getState().load(makeRig(), null, null);
  store.getState().setPlayback({ playing: false });
  return store;
}

function posed(base: Transform, deg: number): Transform {
  return { ...base, rotation: turnZ(deg) };
}

describe('insert keyframe', () => {
  it('keys the shown pose of the selected bones into the clip, one undo step, and the bone then follows its keys', () => {
    const store = opened();
    const s = () => store.getState();
    s().run(setBonePoseCommand('Leg', posed(s().edit.rig.skeleton.bones[5].rest, 0)));
    s().run(insertKeyframeCommand(0, 0, ['Leg'], 'rotation'));
    s().run(setBonePoseCommand('Leg', posed(s().edit.rig.skeleton.bones[5].rest, 90)));
    s().run(insertKeyframeCommand(0, 1, ['Leg'], 'rotation'));
    const clip = s().edit.rig.clips[0];
    const track = clip.tracks.find((t) => t.target === 'Leg' && t.path === 'rotation')!;
    expect(Array.from(track.times)).toEqual([0, 1]);
    // The hand-set pose matched the key, so it is gone: the bone shows the clip.
    expect(s().edit.pose.Leg).toBeUndefined();
    expect(angleZ(shownPoseOf(s().edit, 0, 0.5, 'Leg').rotation)).toBeCloseTo(45, 4);
    expect(
      s()
        .history.past.map((e) => e.label)
        .filter((l) => l.startsWith('Insert')),
    ).toEqual(['Insert rotation key for "Leg" at 0.00 s', 'Insert rotation key for "Leg" at 1.00 s']);
    s().undo();
    expect(s().edit.rig.clips[0].tracks.find((t) => t.target === 'Leg')!.times.length).toBe(1);
  });

  it('keys location, rotation and scale with "all"; a pose in a channel not keyed stays hand-set', () => {
    const store = opened();
    const s = () => store.getState();
    const rest = s().edit.rig.skeleton.bones[5].rest;
    s().run(setBonePoseCommand('Leg', { ...rest, translation: [1, 2, 3], rotation: turnZ(30) }));
    s().run(insertKeyframeCommand(0, 0.5, ['Leg'], 'rotation'));
    expect(s().edit.pose.Leg).toBeDefined(); // its location is not keyed
    s().run(insertKeyframeCommand(0, 0.5, ['Leg', 'Hip'], 'all'));
    const paths = s()
      .edit.rig.clips[0].tracks.filter((t) => t.target === 'Leg')
      .map((t) => t.path)
      .sort();
    expect(paths).toEqual(['rotation', 'scale', 'translation']);
    expect(s().edit.pose.Leg).toBeUndefined();
    expect(clipPoseOf(s().edit, 0, 0.5, 'Leg').translation).toEqual([1, 2, 3]);
  });

  it('without an active clip creates one', () => {
    const store = opened();
    const s = () => store.getState();
    s().run(insertKeyframeCommand(null, 0, ['Hip'], 'location'));
    expect(s().edit.rig.clips.map((c) => c.name)).toEqual(['Wave', 'Clip']);
    expect(s().edit.rig.clips[1].tracks[0].target).toBe('Hip');
  });
});

describe('key commands', () => {
  it('delete, move, paste and set interpolation are one undo step each', () => {
    const store = opened();
    const s = () => store.getState();
    const spine = () => s().edit.rig.clips[0].tracks[0];
    s().run(moveKeysCommand(0, [{ track: 0, key: 1 }], 0.5));
    expect(Array.from(spine().times)).toEqual([0, 1.5]);
    s().run(setInterpolationCommand(0, [{ track: 0, key: 0 }], 'bezier'));
    expect(spine().interpolation).toBe('CUBICSPLINE');
    const board = copyKeys(s().edit.rig.clips[0], [{ track: 0, key: 1 }]);
    s().run(pasteKeysCommand(0, board, 3));
    expect(Array.from(spine().times)).toEqual([0, 1.5, 3]);
    s().run(deleteKeysCommand(0, [{ track: 0, key: 0 }]));
    expect(Array.from(spine().times)).toEqual([1.5, 3]);
    expect(s().edit.rig.clips[0].duration).toBe(3);
    for (let i = 0; i < 4; i++) s().undo();
    expect(Array.from(spine().times)).toEqual([0, 1]);
    expect(spine().interpolation).toBe('LINEAR');
  });
});

describe('auto key', () => {
  it('keys the changed channels of changed bones at the playhead, in the same undo step', () => {
    const store = opened();
    const s = () => store.getState();
    timelineStore.getState().set({ autoKey: true });
    try {
      s().setPlayback({ clip: 0, time: 0.25 });
      const rest = s().edit.rig.skeleton.bones[2].rest; // Hip, not animated by Wave
      const steps = s().history.past.length;
      s().run(setBonePoseCommand('Hip', { ...rest, translation: [0, 0.7, 0] }));
      expect(s().history.past.length).toBe(steps + 1);
      const hip = s().edit.rig.clips[0].tracks.filter((t) => t.target === 'Hip');
      expect(hip.map((t) => t.path)).toEqual(['translation']);
      expect(keyedTrack(hip[0]).keys[0].time).toBe(0.25);
      expect(s().edit.pose.Hip).toBeUndefined();
      s().undo();
      expect(s().edit.rig.clips[0].tracks.some((t) => t.target === 'Hip')).toBe(false);
      // A draft committed (G/R/S) is keyed too.
      s().setDraft('Rotate "Head"', { ...s().edit, pose: { Head: posed(s().edit.rig.skeleton.bones[4].rest, 12) } });
      s().commitDraft();
      expect(
        s()
          .edit.rig.clips[0].tracks.filter((t) => t.target === 'Head')
          .map((t) => keyedTrack(t).keys.map((k) => k.time)),
      ).toEqual([[0, 0.25, 1]]);
    } finally {
      timelineStore.getState().set({ autoKey: false });
    }
  });

  it('does nothing when off or for edits that leave the pose alone', () => {
    const store = opened();
    const before = store.getState().edit;
    const after = { ...before, rig: { ...before.rig, name: 'x' } };
    expect(autoKeyIn(before, after, 0, 0)).toBe(after);
    store.getState().run(setBonePoseCommand('Hip', { ...before.rig.skeleton.bones[2].rest, translation: [0, 3, 0] }));
    expect(store.getState().edit.rig.clips[0].tracks).toHaveLength(2);
  });
});
