// The camera tool every mode shares: left/middle drag orbits, right or Shift+middle drag pans, the wheel zooms, and
// a left press that hardly moves is the mode's click.
import { describe, expect, it } from 'vitest';
import { ORBIT_RADIANS_PER_PIXEL } from '@bonework/renderer';
import { makeRig } from '../fixtures';
import { at, click, fakeSession, meshHit } from './fakes';

describe('Orbiting', () => {
  it('a left drag orbits the camera (captured pointer) and selects nothing', () => {
    const f = fakeSession(makeRig(), 'object');
    f.store.getState().select(['Hip']);
    f.picks.bone = 'Spine';
    const yaw = f.camera.yaw;
    expect(f.session.pointerDown(at(400, 300), true)).toBe(true);
    expect(f.session.deepest().id).toBe('orbiting');
    expect(f.surface.capturePointer).toHaveBeenCalledWith(1);
    f.session.pointerMove(at(450, 300));
    expect(f.camera.yaw).toBeCloseTo(yaw - 50 * ORBIT_RADIANS_PER_PIXEL, 6); // Blender's 0.4° per pixel
    f.session.pointerUp(at(450, 300));
    expect(f.surface.releasePointer).toHaveBeenCalledWith(1);
    expect(f.session.deepest().id).toBe('object');
    expect(f.store.getState().selection).toEqual(['Hip']);
  });

  it('a click selects the bone under it, else the mesh, else nothing; Shift adds', () => {
    const f = fakeSession(makeRig(), 'pose');
    f.picks.bone = 'Spine';
    click(f.session, 400, 300);
    expect(f.store.getState().selection).toEqual(['Spine']);
    f.picks.bone = 'Head';
    click(f.session, 400, 300, { shift: true });
    expect(f.store.getState().selection).toEqual(['Spine', 'Head']);
    f.picks.bone = null;
    f.picks.mesh = meshHit([0, 2, 0]);
    click(f.session, 400, 300);
    expect(f.store.getState().selection).toEqual(['Body']);
    f.picks.mesh = null;
    click(f.session, 400, 300);
    expect(f.store.getState().selection).toEqual([]);
  });

  it('a right drag pans, the wheel zooms, and a press on a panel over the canvas is not the viewport’s', () => {
    const f = fakeSession(makeRig(), 'edit');
    const target = [...f.camera.target];
    f.session.pointerDown(at(400, 300, { button: 2 }), true);
    f.session.pointerMove(at(400, 350, { button: 2 }));
    f.session.pointerUp(at(400, 350, { button: 2 }));
    expect(f.camera.target[1]).toBeGreaterThan(target[1]);
    const distance = f.camera.distance;
    expect(f.session.wheel({ deltaY: 100 })).toBe(true);
    expect(f.camera.distance).toBeCloseTo(distance * Math.exp(0.1), 6);
    expect(f.session.pointerDown(at(400, 300), false)).toBe(false);
    expect(f.session.deepest().id).toBe('edit');
  });
});
