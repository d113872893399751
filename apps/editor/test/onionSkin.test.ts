// Onion skin, motion paths and clip layers in the viewport session: what the renderer is given, held against a
// runtime of its own posed at the ghosts' and frames' times; the document is never changed by seeing motion.
import { afterEach, describe, expect, it } from 'vitest';
import type { GhostView, MotionPathView, ViewState } from '@bonework/renderer';
import { clipFromCompact, RigRuntime, type RigDocument } from '@bonework/skeleton';
import { bakeLayersCommand, setLayersCommand } from '../src/timeline/layers';
import { timelineStore } from '../src/timeline/timelineStore';
import { DEFAULT_ONION_SKIN } from '../src/store/uiSlice';
import { ghostOffsets, hexColor } from '../src/viewport/onionSkin';
import { makeRig } from './fixtures';
import { fakeSession } from './tools/fakes';

const FPS = 24;
const lastView = (render: { mock: { calls: unknown[][] } }) => render.mock.calls.at(-1)![1] as ViewState;

/** The fixture with a second clip: Head nods about X (a layer for the Wave). */
function rigWithNod(): RigDocument {
  const rig = makeRig();
  const nod = clipFromCompact('Nod', {
    Head: {
      rotation: [
        [0, [0, 0, 0, 1]],
        [1, [Math.sin(0.3), 0, 0, Math.cos(0.3)]],
      ],
    },
  });
  return { ...rig, clips: [...rig.clips, nod] };
}

function playingAt(rig: RigDocument, time: number) {
  const f = fakeSession(rig, 'object');
  f.store.getState().setPlayback({ clip: 0, time, playing: false });
  f.flush();
  return f;
}

afterEach(() => timelineStore.getState().set({ fps: 24 }));

describe('onion skin', () => {
  it('gives the renderer ghosts posed at the frames around the playhead, farthest first, fading, tinted per side', () => {
    const rig = makeRig();
    const f = playingAt(rig, 0.5);
    const options = { ...DEFAULT_ONION_SKIN, enabled: true, before: 2, after: 1, step: 3 };
    f.store.getState().setView({ onionSkin: options });
    f.flush();
    const ghosts = lastView(f.renderer.render).onionSkin!.ghosts;
    expect(ghostOffsets(options).map((o) => o.offset)).toEqual([-6, -3, 3]);
    expect(ghosts).toHaveLength(3);
    const oracle = new RigRuntime(rig);
    [-6, -3, 3].forEach((offset, g) => {
      oracle.evaluate(0, 0.5 + offset / FPS);
      expect(Array.from(ghosts[g].skinMatrices[0])).toEqual(Array.from(oracle.skinMatrices(0)));
      expect(Array.from(ghosts[g].world)).toEqual(Array.from(oracle.pose.world));
    });
    expect(ghosts.map((g) => g.color)).toEqual([
      hexColor(options.beforeColor),
      hexColor(options.beforeColor),
      hexColor(options.afterColor),
    ]);
    expect(ghosts.map((g) => g.opacity)).toEqual([0.25, 0.5, 0.5]);
    // The document is the one loaded.
    expect(f.store.getState().edit.rig).toBe(rig);
    expect(f.store.getState().history.past).toHaveLength(0);
  });

  it('samples again only when the time, clip or options change; no ghost past the clip’s ends', () => {
    const f = playingAt(makeRig(), 0.05);
    f.store.getState().setView({ onionSkin: { ...DEFAULT_ONION_SKIN, enabled: true, before: 2, after: 2, step: 1 } });
    f.flush();
    const first = lastView(f.renderer.render).onionSkin!.ghosts;
    expect(first).toHaveLength(3); // 0.05 − 2/24 is before the clip's start
    const samples = f.session.onionSkin.samples;
    f.store.getState().select(['Hip']); // a redraw that moves nothing
    f.flush();
    expect(lastView(f.renderer.render).onionSkin!.ghosts).toBe(first);
    expect(f.session.onionSkin.samples).toBe(samples);
    f.store.getState().setPlayback({ time: 0.5 });
    f.flush();
    const moved: readonly GhostView[] = lastView(f.renderer.render).onionSkin!.ghosts;
    expect(moved).toHaveLength(4);
    expect(f.session.onionSkin.samples).toBe(samples + 1);
    expect(moved[0].version).not.toBe(first[0].version); // the renderer uploads the new joints
    f.store.getState().setView({ onionSkin: { ...DEFAULT_ONION_SKIN, enabled: false } });
    f.flush();
    expect(lastView(f.renderer.render).onionSkin).toBeNull();
  });
});

describe('motion paths', () => {
  it('the selected bone’s head at every frame and at its keys, sampled again when the keys change', () => {
    const rig = makeRig();
    const f = playingAt(rig, 0.5);
    f.store.getState().select(['Head']);
    f.store.getState().setView({ motionPaths: true });
    f.flush();
    const [path]: readonly MotionPathView[] = lastView(f.renderer.render).motionPaths!;
    expect(path.points.length).toBe(3 * (FPS + 1)); // frames 0..24 of the 1 s clip
    expect(path.current).toBe(12);
    const oracle = new RigRuntime(rig);
    const head = oracle.layout.indexOf('Head');
    for (const frame of [0, 7, 24]) {
      oracle.evaluate(0, frame / FPS);
      for (let k = 0; k < 3; k++)
        expect(path.points[3 * frame + k]).toBeCloseTo(oracle.pose.world[16 * head + 12 + k], 5);
    }
    expect(path.keys.length).toBe(3 * 2); // Head's two keys
    const samples = f.session.motionPaths.samples;
    f.store.getState().setPlayback({ time: 0.75 });
    f.flush();
    expect(lastView(f.renderer.render).motionPaths![0].current).toBe(18);
    expect(f.session.motionPaths.samples).toBe(samples); // the playhead moves the bright dot only
    // A key edit (the Wave's Spine turns further): the path is sampled again and moves.
    f.store.getState().run({
      label: 'Edit keys',
      apply: (s) => {
        const clip = s.rig.clips[0];
        const tracks = clip.tracks.map((t) =>
          t.target === 'Spine'
            ? { ...t, values: Float32Array.from([0, 0, 0, 1, 0, 0, Math.sin(0.6), Math.cos(0.6)]) }
            : t,
        );
        return { ...s, rig: { ...s.rig, clips: [{ ...clip, tracks }] } };
      },
    });
    f.flush();
    expect(f.session.motionPaths.samples).toBe(samples + 1);
    expect(lastView(f.renderer.render).motionPaths![0].points[3 * 24]).not.toBeCloseTo(path.points[3 * 24], 3);
  });
});

describe('clip layers', () => {
  it('play over the active clip in the viewport, and Bake layers makes them one clip in one undo step', () => {
    const rig = rigWithNod();
    const f = playingAt(rig, 0.5);
    const layers = [{ clip: 1, mode: 'additive' as const, weight: 0.5 }];
    f.store.getState().run(setLayersCommand('Add layer', layers));
    f.flush();
    const oracle = new RigRuntime(rig).evaluateLayered(0, layers, 0.5);
    expect(Array.from(f.session.runtime!.pose.rotations)).toEqual(Array.from(oracle.pose.rotations));
    expect(f.store.getState().edit.rig).toBe(rig); // previewing changes nothing

    expect(f.store.getState().run(bakeLayersCommand(0, layers, FPS))).toBe(true);
    const clips = f.store.getState().edit.rig.clips;
    expect(clips.map((c) => c.name)).toEqual(['Wave', 'Nod', 'Wave layered']);
    const baked = new RigRuntime(f.store.getState().edit.rig).evaluate(2, 0.5);
    Array.from(baked.pose.rotations).forEach((v, i) => expect(v).toBeCloseTo(oracle.pose.rotations[i], 6));
    f.store.getState().undo();
    expect(f.store.getState().edit.rig).toBe(rig);
    // Nothing to bake: refused with a message, the document unchanged.
    expect(f.store.getState().run(bakeLayersCommand(0, [], FPS))).toBe(false);
    expect(f.store.getState().error).toMatch(/add a layer/);
    expect(f.store.getState().edit.rig).toBe(rig);
  });
});
