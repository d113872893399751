// Weight Paint mode's left button: a stroke is one undo step (Esc or a mode switch drop it), Alt+click inspects a
// vertex, the Sample tool samples a weight, Shift+click picks a bone.
import { describe, expect, it } from 'vitest';
import { paintSettings } from '../../src/paint/paintSettings';
import { makeRig } from '../fixtures';
import { at, fakeSession, key, meshHit } from './fakes';

/** The weight of skin joint `joint` at vertex `v` of the fixture's one primitive. */
function weightOf(rig: ReturnType<typeof makeRig>, v: number, joint: number): number {
  const skin = rig.meshes[0].primitives[0].skin!;
  let w = 0;
  for (let k = 0; k < skin.influences; k++) if (skin.joints[v * 4 + k] === joint) w += skin.weights[v * 4 + k];
  return w;
}

const SPINE = 1; // in the fixture skin's joints

function painting() {
  const f = fakeSession(makeRig(), 'weight-paint');
  f.store.getState().select(['Spine']);
  paintSettings.getState().set({ weight: 1, strength: 1, blend: 'mix', frontFacesOnly: false });
  f.picks.mesh = meshHit([0.1, 2.4, 0], null, { nearestVertex: 1, distance: 3 });
  expect(f.session.pointerDown(at(400, 300), true)).toBe(true);
  f.session.pointerMove(at(402, 300));
  return f;
}

describe('PaintStroke and the other left-button tools of Weight Paint mode', () => {
  it('a stroke shows in a draft, uploads the changed weights, and its release is one undo step', () => {
    const f = painting();
    expect(f.session.deepest().id).toBe('paintStroke');
    expect(f.store.getState().draft?.label).toBe('Paint stroke');
    expect(f.renderer.updateSkinWeights).toHaveBeenCalled();
    f.session.pointerUp(at(402, 300));
    expect(f.store.getState().draft).toBeNull();
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Paint stroke']);
    expect(weightOf(f.store.getState().edit.rig, 1, SPINE)).toBeGreaterThan(0.7 + 0.1);
    expect(f.surface.releasePointer).toHaveBeenCalledWith(1);
  });

  it('a stroke picks on the runtime of the pose it began on, not the one its draft makes the viewport build', () => {
    const f = painting();
    const start = f.session.runtime;
    f.flush(); // the frame showing the draft builds a runtime of its own
    expect(f.session.runtime).not.toBe(start);
    f.session.pointerMove(at(404, 300));
    f.session.pointerMove(at(406, 300));
    const runtimes = f.picker.pick.mock.calls.map((call) => (call as unknown[])[2]);
    expect(runtimes.length).toBeGreaterThanOrEqual(4);
    // The picker keeps its BVH while the runtime is the same one (a new runtime rebuilds it).
    for (const runtime of runtimes) expect(runtime).toBe(start);
    f.session.pointerUp(at(406, 300));
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Paint stroke']);
  });

  it('Esc, Tab or a mode switch drop the stroke: nothing is recorded', () => {
    for (const end of [
      (f: ReturnType<typeof painting>) => f.session.keyDown(key('Escape')),
      (f: ReturnType<typeof painting>) => f.session.keyDown(key('Tab')),
      (f: ReturnType<typeof painting>) => f.store.getState().setMode('object'),
    ]) {
      const f = painting();
      const before = f.store.getState().edit;
      end(f);
      expect(f.store.getState().draft).toBeNull();
      expect(f.store.getState().status).toBe('Paint stroke cancelled');
      f.session.pointerUp(at(402, 300));
      expect(f.store.getState().edit).toBe(before);
      expect(f.store.getState().history.past).toHaveLength(0);
    }
  });

  it('a stroke that never meets the mesh records nothing; the mouse leaves no brush circle behind', () => {
    const f = fakeSession(makeRig(), 'weight-paint');
    f.store.getState().select(['Spine']);
    f.session.hover(true);
    f.session.pointerDown(at(10, 10), true);
    f.session.pointerMove(at(20, 10));
    f.session.pointerUp(at(20, 10));
    expect(f.store.getState().history.past).toHaveLength(0);
    expect(f.cursor.show).toHaveBeenLastCalledWith({ x: 20, y: 10, radius: 40 });
    f.session.hover(false);
    expect(f.cursor.show).toHaveBeenLastCalledWith(null);
  });

  it('Alt+click inspects the vertex under the cursor; the Sample tool samples its weight; Shift+click picks a bone', () => {
    const f = fakeSession(makeRig(), 'weight-paint');
    f.store.getState().select(['Spine']);
    f.picks.mesh = meshHit([0.1, 2.4, 0], null, { nearestVertex: 1 });
    f.session.pointerDown(at(400, 300, { alt: true }), true);
    expect(paintSettings.getState().inspected).toEqual({ target: { instance: 0, mesh: 0, primitive: 0 }, vertex: 1 });
    expect(f.session.deepest().id).toBe('weight-paint');
    paintSettings.getState().set({ tool: 'sample' });
    f.session.pointerDown(at(400, 300), true);
    expect(paintSettings.getState().weight).toBeCloseTo(0.7, 6);
    f.picks.bone = 'Head';
    f.session.pointerDown(at(400, 300, { shift: true }), true);
    expect(f.store.getState().active).toBe('Head');
    expect(f.store.getState().history.past).toHaveLength(0);
  });

  it('the middle button orbits in Weight Paint mode', () => {
    const f = fakeSession(makeRig(), 'weight-paint');
    const yaw = f.camera.yaw;
    f.session.pointerDown(at(400, 300, { button: 1 }), true);
    f.session.pointerMove(at(420, 300, { button: 1 }));
    expect(f.camera.yaw).not.toBe(yaw);
  });
});
