import { describe, expect, it } from 'vitest';
import { createClip, insertKey } from '@bonework/skeleton';
import { advancePlayback, EMPTY_CLIP_SPAN, onlyClipsChanged, playRange, snapToFrame } from '../src/timeline/playback';
import { makeRig } from './fixtures';

const clip = createClip('C', [
  {
    target: 'Hip',
    path: 'scale',
    interpolation: 'LINEAR',
    times: Float32Array.from([0, 2]),
    values: Float32Array.from([1, 1, 1, 2, 2, 2]),
  },
]);

describe('playback', () => {
  it('plays the range: 0 to the clip end by default, the set range otherwise', () => {
    expect(playRange(clip, { range: null })).toEqual({ start: 0, end: 2 });
    expect(playRange(createClip('Empty', []), { range: null })).toEqual({ start: 0, end: EMPTY_CLIP_SPAN });
    expect(playRange(clip, { range: { start: 0.5, end: 1 } })).toEqual({ start: 0.5, end: 1 });
  });

  it('wraps to the start with loop on, stops at the end with it off', () => {
    const loop = { range: { start: 0.5, end: 1.5 }, loop: true };
    expect(advancePlayback(clip, 1, 0.25, loop)).toEqual({ time: 1.25, playing: true });
    expect(advancePlayback(clip, 1.4, 0.2, loop).time).toBeCloseTo(0.6, 9);
    expect(advancePlayback(clip, 0, 0.1, loop)).toEqual({ time: 0.5, playing: true }); // before the range: its start
    expect(advancePlayback(clip, 1.9, 0.2, { range: null, loop: false })).toEqual({ time: 2, playing: false });
  });

  it('snaps to frames', () => {
    expect(snapToFrame(0.51, 24)).toBeCloseTo(0.5, 12);
    expect(snapToFrame(0.51, 30)).toBeCloseTo(0.5, 12);
  });

  it('tells a key edit (only clips changed) from other edits, so the viewport keeps its GPU copy', () => {
    const rig = makeRig();
    const keyed = {
      ...rig,
      clips: [insertKey(rig.clips[0], { target: 'Hip', path: 'scale', time: 0.5, value: [1, 2, 1] })],
    };
    expect(onlyClipsChanged(rig, keyed)).toBe(true);
    expect(onlyClipsChanged(rig, { ...keyed, meshes: [...rig.meshes] })).toBe(false);
    expect(onlyClipsChanged(null, rig)).toBe(false);
    expect(onlyClipsChanged(rig, rig)).toBe(false);
  });
});

describe('timeline actions (the app store)', async () => {
  const { editorStore } = await import('../src/store/store');
  const actions = await import('../src/timeline/actions');
  const { timelineStore } = await import('../src/timeline/timelineStore');
  const s = () => editorStore.getState();

  it('jumps between keys, steps frames, keys into a new clip when none is active', () => {
    s().load(makeRig(), null, null);
    actions.pickClip(0);
    actions.jumpToKey(1);
    expect(s().playback.time).toBe(1);
    actions.jumpToKey(1);
    expect(s().playback.time).toBe(1); // no key after the last
    actions.stepFrame(-1);
    expect(s().playback.time).toBeCloseTo(23 / 24, 9);
    actions.pickClip(null);
    s().select(['Leg']);
    actions.insertKeyframe('scale');
    expect(s().playback.clip).toBe(1);
    expect(s().edit.rig.clips[1].tracks.map((t) => `${t.target}.${t.path}`)).toEqual(['Leg.scale']);
  });

  it('moves the selected keys (never before 0 s) and keeps them selected; paste selects the pasted keys', () => {
    s().load(makeRig(), null, null);
    actions.pickClip(0);
    actions.selectKeys([{ target: 'Spine', path: 'rotation', time: 1 }], false);
    actions.selectKeys([{ target: 'Head', path: 'rotation', time: 1 }], true);
    actions.moveSelectedKeys(-5); // clamped: the keys at 1 s land on 0 s, replacing those there
    expect(Array.from(s().edit.rig.clips[0].tracks[0].times)).toEqual([0]);
    expect(timelineStore.getState().selectedKeys.map((k) => k.time)).toEqual([0, 0]);
    s().undo();
    actions.selectKeys([{ target: 'Spine', path: 'rotation', time: 1 }], false);
    actions.copySelectedKeys();
    actions.setTime(2);
    actions.pasteCopiedKeys();
    expect(Array.from(s().edit.rig.clips[0].tracks[0].times)).toEqual([0, 1, 2]);
    expect(timelineStore.getState().selectedKeys).toEqual([{ target: 'Spine', path: 'rotation', time: 2 }]);
    actions.deleteSelectedKeys();
    expect(Array.from(s().edit.rig.clips[0].tracks[0].times)).toEqual([0, 1]);
  });
});
