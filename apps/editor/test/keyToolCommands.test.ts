// The key tools as editor commands: each one undo step, none when nothing changes, refusals change nothing;
// and the Key menu's actions (status bar report, the selected bones only).
import { describe, expect, it } from 'vitest';
import { TrackSampler, createClip, keyedTrack, type Clip, type Track } from '@bonework/skeleton';
import {
  bakeRangeCommand,
  cleanKeysCommand,
  editKeyCommand,
  loopMatchCommand,
  reverseKeysCommand,
  scaleKeysCommand,
  simplifyKeysCommand,
  snapKeysCommand,
} from '../src/commands/keyToolCommands';
import { createEditorStore, editorStore } from '../src/store/store';
import { simplifyKeys, snapKeys } from '../src/timeline/keyTools';
import { timelineStore } from '../src/timeline/timelineStore';
import { makeRig } from './fixtures';

const turnZ = (deg: number) => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];

/** Spine turns at constant speed, a key every 1/24 s; Head moves on a ramp with keys off the frames. */
function denseClip(): Clip {
  const times = Array.from({ length: 25 }, (_, k) => k / 24);
  const spine: Track = {
    target: 'Spine',
    path: 'rotation',
    interpolation: 'LINEAR',
    times: Float32Array.from(times),
    values: Float32Array.from(times.flatMap((t) => turnZ(60 * t))),
  };
  const head: Track = {
    target: 'Head',
    path: 'translation',
    interpolation: 'LINEAR',
    times: Float32Array.from([0.01, 0.52, 1]),
    values: Float32Array.from([0, 1, 0, 0, 1.5, 0, 0, 3, 0]),
  };
  return createClip('Dense', [spine, head]);
}

function opened(store = createEditorStore()) {
  store.getState().load({ ...makeRig(), clips: [denseClip()] }, null, null);
  store.getState().setPlayback({ playing: false, clip: 0, time: 0 });
  return store;
}

const keys = (clip: Clip) => clip.tracks.reduce((n, t) => n + t.times.length, 0);

describe('key tool commands', () => {
  it('simplify is one undo step that reports what remains; undo gives the clip back; a second run records nothing', () => {
    const store = opened();
    const s = () => store.getState();
    const original = s().edit.rig.clips[0];
    let remaining = -1;
    expect(s().run(simplifyKeysCommand(0, { rotation: 0.01 }, undefined, (r) => (remaining = r.keys)))).toBe(true);
    const simplified = s().edit.rig.clips[0];
    expect(keys(simplified)).toBe(remaining);
    expect(simplified.tracks[0].times.length).toBe(2); // a constant-speed turn needs its two ends only
    expect(s().history.past).toHaveLength(1);
    s().run(simplifyKeysCommand(0, { rotation: 0.01 }));
    expect(s().history.past).toHaveLength(1);
    s().undo();
    expect(s().edit.rig.clips[0]).toBe(original);
  });

  it('clean, snap, reverse, loop-match, bake and scale are one undo step each, and none when nothing changes', () => {
    const store = opened();
    const s = () => store.getState();
    const steps = () => s().history.past.length;
    const clip = () => s().edit.rig.clips[0];

    s().run(cleanKeysCommand(0)); // the turn's inner keys lie on the slerp of its ends
    expect(clip().tracks[0].times.length).toBe(2);
    expect(steps()).toBe(1);
    s().run(cleanKeysCommand(0));
    expect(steps()).toBe(1);

    s().run(snapKeysCommand(0, 24));
    expect(Array.from(clip().tracks[1].times)).toEqual([0, 0.5, 1].map(Math.fround));
    expect(steps()).toBe(2);
    s().run(snapKeysCommand(0, 24));
    expect(steps()).toBe(2);

    const before = clip();
    s().run(reverseKeysCommand(0, { start: 0, end: 1 }));
    expect(steps()).toBe(3);
    const spine = new TrackSampler(clip().tracks[0]);
    const out = new Float32Array(4);
    spine.sample(0, out, 0);
    expect(Array.from(out).map((x) => Math.abs(x))).toEqual(
      Array.from(before.tracks[0].values.subarray(4, 8)).map(Math.abs),
    );

    s().run(loopMatchCommand(0));
    expect(keyedTrack(clip().tracks[1]).keys.map((k) => k.value[1])).toEqual([3, 1.5, 3]);
    expect(steps()).toBe(4);
    s().run(loopMatchCommand(0));
    expect(steps()).toBe(4);

    s().run(bakeRangeCommand(0, { start: 0, end: 1 }, 10));
    expect(clip().tracks.map((t) => t.times.length)).toEqual([11, 11]);
    expect(steps()).toBe(5);
    s().run(bakeRangeCommand(0, { start: 0, end: 1 }, 10));
    expect(steps()).toBe(5);

    s().run(scaleKeysCommand(0, 2, 0));
    expect(clip().duration).toBe(2);
    expect(steps()).toBe(6);
    s().run(scaleKeysCommand(0, 1, 0));
    expect(steps()).toBe(6);
  });

  it('a refused edit (keys pushed before 0 s) shows why and changes nothing', () => {
    const store = opened();
    const s = () => store.getState();
    const clip = s().edit.rig.clips[0];
    expect(s().run(scaleKeysCommand(0, 3, 1))).toBe(false);
    expect(s().error).toMatch(/would go to/);
    expect(s().edit.rig.clips[0]).toBe(clip);
    expect(s().history.past).toHaveLength(0);
  });
});

describe('Key menu actions', () => {
  it('Simplify reports in the status bar how many keys remain; Snap with nothing to do says so', () => {
    opened(editorStore);
    timelineStore.getState().set({ fps: 24, range: null });
    simplifyKeys({ rotation: 0.01, translation: 0.001 });
    expect(editorStore.getState().status).toBe('Simplified: 5 keys of 28 remain (largest error 0.000°, 0.0 units)');
    editorStore.getState().undo();
    editorStore.getState().select(['Spine']);
    snapKeys(); // Spine's keys are on frames already; Head's are not, but Head is not selected
    expect(editorStore.getState().status).toBe('Snap to frames: nothing to change');
    expect(editorStore.getState().history.past).toHaveLength(0);
  });
});

describe('graph editor edit', () => {
  it('a drag (new value and a move in time) is one undo step; a drag that moves nothing records none', () => {
    const store = opened();
    const s = () => store.getState();
    const original = s().edit.rig.clips[0];
    s().run(editKeyCommand(0, { track: 1, key: 1 }, [0, 2, 0], 1 / 24));
    const head = keyedTrack(s().edit.rig.clips[0].tracks[1]).keys;
    expect(head[1].value).toEqual([0, 2, 0]);
    expect(head[1].time).toBeCloseTo(0.52 + 1 / 24, 6);
    expect(s().history.past).toHaveLength(1);
    s().run(editKeyCommand(0, { track: 1, key: 1 }, null, 0));
    expect(s().history.past).toHaveLength(1);
    s().undo();
    expect(s().edit.rig.clips[0]).toBe(original);
  });
});
