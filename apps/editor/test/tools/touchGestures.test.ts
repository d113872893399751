// Touch and pen in the viewport, without a browser: pinch and two-finger pan move the camera (and cancel what
// the first finger began), two- and three-finger taps undo and redo, a long still press is a right click, a pen
// down makes touches a resting palm, a finger or pen touching down during R does not confirm it, and a pen's
// pressure scales the brush.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { vec3 } from 'gl-matrix';
import { setBonePoseCommand } from '../../src/commands/poseCommands';
import { paintSettings } from '../../src/paint/paintSettings';
import { brushAt } from '../../src/paint/paintViewport';
import { LONG_PRESS_MS, TouchGestures, type GestureTarget } from '../../src/tools/touchGestures';
import { makeRig } from '../fixtures';
import { at, fakeSession, key } from './fakes';

const finger = (id: number, x: number, y: number) => at(x, y, { pointerId: id, pointerType: 'touch' });
const pen = (x: number, y: number, pressure = 0.5) => at(x, y, { pointerId: 9, pointerType: 'pen', pressure });

function recorder(busy = false) {
  const calls: string[] = [];
  const log = { pan: [0, 0], zoom: 1 };
  const target: GestureTarget = {
    abandon: () => calls.push('abandon'),
    busy: () => busy,
    pointerDown: (e) => calls.push(`down ${e.button}`),
    pointerUp: (e) => calls.push(`up ${e.button}`),
    pan: (dx, dy) => {
      log.pan[0] += dx;
      log.pan[1] += dy;
    },
    zoom: (f) => (log.zoom *= f),
    undo: () => calls.push('undo'),
    redo: () => calls.push('redo'),
  };
  let t = 0;
  const clock = { advance: (ms: number) => (t += ms) };
  return { calls, log, gestures: new TouchGestures(target, () => t), clock };
}

afterEach(() => vi.useRealTimers());

describe('touch gestures', () => {
  it('one finger is left to the tools; a second cancels what it began, then pinch zooms and the middle pans', () => {
    const { calls, log, gestures } = recorder();
    expect(gestures.down(finger(1, 100, 100))).toBe(false);
    expect(gestures.move(finger(1, 104, 100))).toBe(false);
    expect(gestures.down(finger(2, 200, 100))).toBe(true);
    expect(calls).toEqual(['abandon']);
    // Apart from 104 px to 208 px (spread doubles), the middle moves from (152, 100) to (152, 130).
    gestures.move(finger(1, 48, 130));
    gestures.move(finger(2, 256, 130));
    expect(log.zoom).toBeCloseTo(104 / 48, 6); // each finger 48 px from the middle, then 104 px
    expect(log.pan[0]).toBeCloseTo(0, 6);
    expect(log.pan[1]).toBeCloseTo(30, 6);
    gestures.up(finger(1, 48, 130));
    gestures.up(finger(2, 256, 130));
    expect(calls).toEqual(['abandon']); // moved: no tap
  });

  it('a two-finger tap undoes, a three-finger tap redoes; a slow one does neither', () => {
    const { calls, gestures, clock } = recorder();
    gestures.down(finger(1, 100, 100));
    gestures.down(finger(2, 150, 100));
    clock.advance(120);
    gestures.up(finger(1, 100, 100));
    gestures.up(finger(2, 151, 101));
    expect(calls).toEqual(['abandon', 'undo']);
    for (const id of [1, 2, 3]) gestures.down(finger(id, 100 + 40 * id, 100));
    clock.advance(200);
    for (const id of [1, 2, 3]) gestures.up(finger(id, 100 + 40 * id, 100));
    expect(calls).toEqual(['abandon', 'undo', 'abandon', 'redo']);
    gestures.down(finger(1, 100, 100));
    gestures.down(finger(2, 150, 100));
    clock.advance(900);
    gestures.up(finger(1, 100, 100));
    gestures.up(finger(2, 150, 100));
    expect(calls).toEqual(['abandon', 'undo', 'abandon', 'redo', 'abandon']);
  });

  it('a finger held still is a right click (its release used up), unless a stroke or drag is under way', () => {
    vi.useFakeTimers();
    const idle = recorder();
    idle.gestures.down(finger(1, 100, 100));
    vi.advanceTimersByTime(LONG_PRESS_MS + 10);
    expect(idle.calls).toEqual(['abandon', 'down 2', 'up 2']);
    expect(idle.gestures.up(finger(1, 100, 100))).toBe(true);
    const moving = recorder();
    moving.gestures.down(finger(1, 100, 100));
    moving.gestures.move(finger(1, 130, 100));
    vi.advanceTimersByTime(LONG_PRESS_MS + 10);
    expect(moving.calls).toEqual([]);
    const busy = recorder(true);
    busy.gestures.down(finger(1, 100, 100));
    vi.advanceTimersByTime(LONG_PRESS_MS + 10);
    expect(busy.calls).toEqual([]);
  });

  it('while a pen is down, touches are a palm: ignored, and nothing is abandoned', () => {
    const { calls, log, gestures } = recorder();
    expect(gestures.down(pen(300, 300))).toBe(false);
    expect(gestures.down(finger(1, 100, 100))).toBe(true);
    expect(gestures.down(finger(2, 200, 100))).toBe(true);
    expect(gestures.move(finger(1, 50, 100))).toBe(true);
    expect(log.zoom).toBe(1);
    expect(calls).toEqual([]);
    gestures.up(pen(300, 300));
    expect(gestures.down(finger(3, 100, 100))).toBe(false); // the pen lifted: fingers count again
  });
});

describe('touch in the session', () => {
  it('two fingers tapped undo the last edit; pinching moves the camera closer', () => {
    const f = fakeSession(makeRig(), 'pose');
    f.store
      .getState()
      .run(setBonePoseCommand('Spine', { translation: [0, 0.1, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] }));
    expect(f.store.getState().history.past).toHaveLength(1);
    f.session.pointerDown(finger(1, 300, 300), true);
    f.session.pointerDown(finger(2, 360, 300), true);
    f.session.pointerUp(finger(1, 300, 300));
    f.session.pointerUp(finger(2, 360, 300));
    expect(f.store.getState().history.past).toHaveLength(0);
    const distance = f.camera.distance;
    f.session.pointerDown(finger(1, 300, 300), true);
    f.session.pointerDown(finger(2, 340, 300), true);
    f.session.pointerMove(finger(1, 260, 300));
    f.session.pointerMove(finger(2, 380, 300));
    f.session.pointerUp(finger(1, 260, 300));
    f.session.pointerUp(finger(2, 380, 300));
    expect(f.camera.distance).toBeCloseTo(distance / 3, 6); // spread 20 → 60 px
  });

  it('a finger touching down during R does not confirm it: the drag from there turns the bone, ✓ (Enter) confirms', () => {
    const f = fakeSession(makeRig(), 'pose');
    f.store.getState().select(['Spine']);
    Object.assign(f.camera, { yaw: 0, pitch: 0 });
    const i = f.session.runtime!.layout.indexOf('Spine');
    vec3.copy(f.camera.target, f.session.runtime!.pose.world.slice(16 * i + 12, 16 * i + 15));
    f.camera.update();
    const [px, py] = f.session.toScreen(f.camera.target);
    f.session.startTransform('rotate');
    expect(f.store.getState().draft?.label).toBe('Rotate "Spine"');
    expect(f.session.transforming).toBe(true);
    f.session.pointerDown(finger(1, px + 80, py), true);
    expect(f.store.getState().draft?.label).toBe('Rotate "Spine"'); // still running
    f.session.pointerMove(finger(1, px + 80, py - 80));
    expect(f.store.getState().status).toContain('Rot: 45.0°');
    f.session.pointerUp(finger(1, px + 80, py - 80));
    expect(f.store.getState().draft?.label).toBe('Rotate "Spine"');
    f.session.keyDown(key('Enter'));
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Rotate "Spine"']);
  });

  it("a pen's pressure scales the brush's strength (or radius, as set); its eraser end subtracts", () => {
    const f = fakeSession(makeRig(), 'weight-paint');
    paintSettings.setState({ strength: 0.8, blend: 'add', radiusPx: 40 });
    const full = brushAt(f.session, 2, { invert: false, pressure: 1, eraser: false });
    const light = brushAt(f.session, 2, { invert: false, pressure: 0.3, eraser: false });
    expect(light.strength).toBeCloseTo(0.3 * full.strength, 12);
    expect(light.radius).toBe(full.radius);
    expect(brushAt(f.session, 2, { invert: false, pressure: 0.3, eraser: true }).blend).toBe('subtract');
    paintSettings.setState({ penPressure: 'radius' });
    const small = brushAt(f.session, 2, { invert: false, pressure: 0.3, eraser: false });
    expect(small.radius).toBeCloseTo(0.3 * full.radius, 12);
    expect(small.strength).toBe(full.strength);
  });
});
