// Crossfade in the preview: the core's Player blends the old clip (still playing) into the new one. Held to the
// closed form of two turns about one axis (the slerp of two such turns is the turn by the blended angle), and
// the document never changes.
import { afterEach, describe, expect, it } from 'vitest';
import { clipFromCompact, RigRuntime, type Quat, type RigDocument } from '@bonework/skeleton';
import { CrossfadePreview, type Crossfade } from '../src/timeline/crossfade';
import { startCrossfade } from '../src/timeline/CrossfadeMenu';
import { timelineStore } from '../src/timeline/timelineStore';
import { makeRig } from './fixtures';
import { fakeSession } from './tools/fakes';

const aboutX = (angle: number): Quat => [Math.sin(angle / 2), 0, 0, Math.cos(angle / 2)];

/** Clip 0 "Nod" turns Head about X from 0 to 0.6 rad in 1 s; clip 1 "Hold" keeps it at −0.4 rad. */
function rigWithTwo(): RigDocument {
  const rig = makeRig();
  const nod = clipFromCompact('Nod', {
    Head: {
      rotation: [
        [0, aboutX(0)],
        [1, aboutX(0.6)],
      ],
    },
  });
  const hold = clipFromCompact('Hold', {
    Head: {
      rotation: [
        [0, aboutX(-0.4)],
        [1, aboutX(-0.4)],
      ],
    },
  });
  return { ...rig, clips: [nod, hold] };
}

function headAngle(runtime: RigRuntime): number {
  const b = runtime.layout.indexOf('Head');
  const [x, , , w] = runtime.pose.rotations.subarray(4 * b, 4 * b + 4);
  return 2 * Math.atan2(x, w);
}

afterEach(() => timelineStore.getState().set({ crossfade: null }));

describe('crossfade preview', () => {
  it('blends the old clip, still playing, into the new one over the duration (closed form), then lets go', () => {
    const runtime = new RigRuntime(rigWithTwo());
    const preview = new CrossfadePreview();
    const fade: Crossfade = { from: 0, fromTime: 0.2, to: 1, toTime: 0, duration: 1 };
    expect(preview.pose(runtime, fade, 0, 0, true)).toBe(true);
    expect(headAngle(runtime)).toBeCloseTo(0.12, 5); // weight 0: the old clip where it was
    expect(preview.pose(runtime, fade, 0.25, 0.25, true)).toBe(true);
    // Old clip at 0.45 s: 0.27 rad; the new one −0.4; a quarter of the way: 0.27 + ¼·(−0.67).
    expect(preview.weight).toBeCloseTo(0.25, 9);
    expect(headAngle(runtime)).toBeCloseTo(0.27 + 0.25 * (-0.4 - 0.27), 5);
    expect(preview.pose(runtime, fade, 0.5, 0.75, true)).toBe(true);
    expect(headAngle(runtime)).toBeCloseTo(0.57 + 0.75 * (-0.4 - 0.57), 5);
    // Past the duration the fade is over: the caller poses the new clip alone again.
    expect(preview.pose(runtime, fade, 0.3, 1, true)).toBe(false);
    expect(preview.pose(runtime, null, 0, 0, true)).toBe(false);
  });

  it('does not run on a document that changed under it, or with a clip that is gone', () => {
    const rig = rigWithTwo();
    const preview = new CrossfadePreview();
    const fade: Crossfade = { from: 0, fromTime: 0, to: 1, toTime: 0, duration: 1 };
    expect(preview.pose(new RigRuntime(rig), fade, 0, 0, true)).toBe(true);
    expect(preview.pose(new RigRuntime(rig), fade, 0.1, 0.1, true)).toBe(false);
    expect(preview.pose(new RigRuntime(rig), { ...fade, to: 5 }, 0, 0, true)).toBe(false);
  });

  it('from the timeline: the playhead moves to the new clip and plays, the viewport shows the fade, the document is unchanged', () => {
    const rig = rigWithTwo();
    const f = fakeSession(rig, 'object');
    const s = () => f.store.getState();
    s().setPlayback({ clip: 0, time: 0.5, playing: false });
    f.flush();
    const edit = s().edit;
    expect(startCrossfade(1, 0.8, f.store)).toBe(true);
    expect(s().playback).toMatchObject({ clip: 1, time: 0, playing: true });
    f.flush();
    // The first frame of the fade is all old clip (at 0.5 s: 0.3 rad), not the new one's −0.4.
    expect(headAngle(f.session.runtime!)).toBeCloseTo(0.3, 4);
    expect(s().edit).toBe(edit);
    expect(s().history.past.length).toBe(0);
  });

  it('refuses a bad duration or target with a message, changing nothing', () => {
    const f = fakeSession(rigWithTwo(), 'object');
    const s = () => f.store.getState();
    s().setPlayback({ clip: 0, time: 0.5, playing: false });
    for (const [to, duration] of [
      [1, 0],
      [1, Number.NaN],
      [1, -2],
      [0, 1],
      [7, 1],
    ]) {
      expect(startCrossfade(to, duration, f.store)).toBe(false);
      expect(s().error).toMatch(/^Crossfade: /);
      expect(timelineStore.getState().crossfade).toBeNull();
      expect(s().playback).toMatchObject({ clip: 0, time: 0.5 });
    }
  });
});
