// The graph editor's handles and view: a dragged display slope comes back as the drawn one (rotations
// through Euler degrees, checked against a finite difference of the played quaternion curve), the view
// maths keeps the point under the cursor, and the T / V edits are one undo step each.
import { describe, expect, it } from 'vitest';
import { TrackSampler, createClip, keyedTrack, type Clip } from '@bonework/skeleton';
import { dragHandleCommand, easeKeysCommand, setHandleTypeCommand } from '../src/commands/handleCommands';
import { channelCurves, continuousEuler } from '../src/timeline/graphCurves';
import { handlePoints, keySlopeWith } from '../src/timeline/graphHandles';
import { fitView, panView, screenOf, zoomView } from '../src/timeline/graphView';
import { quatToEulerDegrees } from '../src/model/euler';
import { createEditorStore } from '../src/store/store';
import { makeRig } from './fixtures';

const turn = (x: number, z: number) => {
  const a = [Math.sin((x * Math.PI) / 360), 0, 0, Math.cos((x * Math.PI) / 360)];
  const b = [0, 0, Math.sin((z * Math.PI) / 360), Math.cos((z * Math.PI) / 360)];
  // b · a: about X first, then Z
  return [
    b[3] * a[0] + b[0] * a[3] + b[1] * a[2] - b[2] * a[1],
    b[3] * a[1] - b[0] * a[2] + b[1] * a[3] + b[2] * a[0],
    b[3] * a[2] + b[0] * a[1] - b[1] * a[0] + b[2] * a[3],
    b[3] * a[3] - b[0] * a[0] - b[1] * a[1] - b[2] * a[2],
  ];
};

function clip(): Clip {
  return createClip('Turn', [
    {
      target: 'Head',
      path: 'rotation',
      interpolation: 'LINEAR',
      times: Float32Array.from([0, 1, 2]),
      values: Float32Array.from([...turn(0, 0), ...turn(40, 170), ...turn(10, 200)]),
    },
    {
      target: 'Head',
      path: 'translation',
      interpolation: 'LINEAR',
      times: Float32Array.from([0, 1, 2]),
      values: Float32Array.from([0, 0, 0, 1, 2, 3, 0, 1, 0]),
    },
  ]);
}

/** Euler degrees per second of the played track just after time t (finite difference of three.js-free sampling). */
function playedRate(c: Clip, track: number, t: number, near: number[]): number[] {
  const sampler = new TrackSampler(c.tracks[track]);
  const at = (time: number) => {
    const out = new Float32Array(4);
    sampler.sample(time, out, 0);
    return continuousEuler(Array.from(out) as [number, number, number, number], near as [number, number, number]);
  };
  const h = 1e-3;
  const a = at(t + h),
    b = at(t + 2 * h);
  // Second-order one-sided difference: (4·f(h) − f(2h) − 3·f(0)) / 2h.
  const zero = at(t);
  return zero.map((x, i) => (4 * a[i] - b[i] - 3 * x) / (2 * h));
}

function opened() {
  const store = createEditorStore();
  store.getState().load({ ...makeRig(), clips: [clip()] }, null, null);
  store.getState().setPlayback({ playing: false, clip: 0, time: 0 });
  return store;
}

describe('graph editor handles', () => {
  it('a rotation handle dragged to 90°/s on Euler Z plays at 90°/s on Z, the other axes as they were', () => {
    const store = opened();
    const s = () => store.getState();
    s().run(easeKeysCommand(0, [{ track: 0, key: 1 }], 'ease-in-out'));
    const c = s().edit.rig.clips[0];
    const keys = keyedTrack(c.tracks[0]).keys;
    const shown = quatToEulerDegrees(keys[1].value as [number, number, number, number]);
    const before = playedRate(c, 0, 1, shown);
    const slope = keySlopeWith('rotation', keys, 1, 'out', shown, 2, 90)!;
    expect(s().run(dragHandleCommand(0, { track: 0, key: 1 }, 'out', slope, true))).toBe(true);
    const after = playedRate(s().edit.rig.clips[0], 0, 1, shown);
    expect(after[2]).toBeCloseTo(90, 0);
    expect(after[0]).toBeCloseTo(before[0], 0);
    expect(after[1]).toBeCloseTo(before[1], 0);
    // The drawn handle lies on that slope, a third of the segment on.
    const drawn = handlePoints('rotation', keyedTrack(s().edit.rig.clips[0].tracks[0]).keys, 1, 2, shown);
    const out = drawn.find((h) => h.side === 'out')!;
    expect(out.time).toBeCloseTo(1 + 1 / 3, 6);
    expect((out.value - shown[2]) / (1 / 3)).toBeCloseTo(90, 1);
    expect(s().history.past).toHaveLength(2);
  });

  it('location handles: only bezier sides are drawn; V vector makes the handles point at the neighbours', () => {
    const store = opened();
    const s = () => store.getState();
    const curves = () => channelCurves(s().edit.rig.clips[0], new Set(['Head']), 24);
    const keys = () => keyedTrack(s().edit.rig.clips[0].tracks[1]).keys;
    expect(handlePoints('translation', keys(), 1, 1, [1, 2, 3])).toEqual([]); // linear both sides
    s().run(setHandleTypeCommand(0, [{ track: 1, key: 1 }], 'vector'));
    expect(s().history.past).toHaveLength(0); // no bezier side: nothing to set, no undo step
    s().run(
      easeKeysCommand(
        0,
        [
          { track: 1, key: 0 },
          { track: 1, key: 1 },
        ],
        'ease-in-out',
      ),
    );
    s().run(setHandleTypeCommand(0, [{ track: 1, key: 1 }], 'vector'));
    const [inn, out] = handlePoints('translation', keys(), 1, 1, [1, 2, 3]);
    // Y: 0 → 2 → 1: the in handle points back at (0 s, 0), the out handle on at (2 s, 1).
    expect(inn.value).toBeCloseTo(2 - 2 / 3, 6);
    expect(out.value).toBeCloseTo(2 - 1 / 3, 6);
    expect(curves().find((c) => c.label === 'Head location Y')!.keys[1].value).toBeCloseTo(2, 6);
    s().undo();
    expect(handlePoints('translation', keys(), 1, 1, [1, 2, 3]).map((h) => h.value)).toEqual([2, 2]); // ease: flat
  });
});

describe('graph editor view', () => {
  it('zoom keeps the point under the cursor and scales the spans; pan moves both ends', () => {
    const view = { t0: 0, t1: 4, v0: -10, v1: 10 };
    const at = { time: 1, value: 5 };
    const z = zoomView(view, 2, at, 'both');
    expect(z.t1 - z.t0).toBeCloseTo(2, 9);
    expect(z.v1 - z.v0).toBeCloseTo(10, 9);
    const before = screenOf(view, 400, 200, 10),
      after = screenOf(z, 400, 200, 10);
    expect(after.x(at.time)).toBeCloseTo(before.x(at.time), 9);
    expect(after.y(at.value)).toBeCloseTo(before.y(at.value), 9);
    expect(zoomView(view, 2, at, 'time').v0).toBe(-10);
    expect(panView(view, 1, -2)).toEqual({ t0: 1, t1: 5, v0: -12, v1: 8 });
    const screen = screenOf(view, 400, 200, 10);
    expect(screen.time(screen.x(2.5))).toBeCloseTo(2.5, 9);
    expect(screen.value(screen.y(-3))).toBeCloseTo(-3, 9);
  });

  it('frames points with a margin, and a single key with a usable span', () => {
    const v = fitView(
      [
        { time: 1, value: 2 },
        { time: 3, value: 6 },
      ],
      0.1,
      1,
    )!;
    expect(v).toEqual({ t0: 0.8, t1: 3.2, v0: expect.closeTo(1.6, 9), v1: expect.closeTo(6.4, 9) });
    const one = fitView([{ time: 1, value: 2 }], 0, 1)!;
    expect(one.t1 - one.t0).toBeCloseTo(0.2, 9);
    expect(one.v1 - one.v0).toBeCloseTo(1, 9);
    expect(fitView([])).toBeNull();
  });
});
