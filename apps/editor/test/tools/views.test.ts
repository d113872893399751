// The numpad views in the viewport session: orthographic (Blender's Auto Perspective: orbiting goes back to
// perspective), numpad 5 toggles, the view turns around the selection, and G works in orthographic too.
import { describe, expect, it } from 'vitest';
import { makeRig } from '../fixtures';
import { at, fakeSession, key } from './fakes';

describe('views', () => {
  it('numpad 1 looks from the front, orthographic; an orbit goes back to perspective; numpad 5 sticks', () => {
    const f = fakeSession(makeRig(), 'pose');
    f.session.viewFrom('front');
    expect(f.store.getState().view.orthographic).toBe(true);
    f.flush();
    expect(f.camera.orthographic).toBe(true);
    expect([f.camera.yaw, f.camera.pitch]).toEqual([0, 0]);
    // Parallel projection: the last column of the projection is (0, 0, 0, 1).
    expect(f.camera.projection[11]).toBe(0);
    f.session.pointerDown(at(400, 300), true);
    f.session.pointerMove(at(420, 300));
    f.session.pointerUp(at(420, 300));
    expect(f.store.getState().view.orthographic).toBe(false);
    f.flush();
    expect(f.camera.orthographic).toBe(false);

    f.session.toggleProjection();
    f.session.viewFrom('top');
    f.session.pointerDown(at(400, 300), true);
    f.session.pointerMove(at(420, 300));
    f.session.pointerUp(at(420, 300));
    expect(f.store.getState().view.orthographic).toBe(true); // chosen with numpad 5: it stays
  });

  it('the view turns around the selected bone: its head stays where it is on screen', () => {
    const f = fakeSession(makeRig(), 'pose');
    f.store.getState().select(['Head']);
    f.flush();
    const i = f.session.runtime!.layout.indexOf('Head');
    const head = f.session.runtime!.pose.world.slice(16 * i + 12, 16 * i + 15);
    const before = f.session.toScreen(head);
    f.session.pointerDown(at(400, 300), true);
    f.session.pointerMove(at(470, 260));
    f.session.pointerUp(at(470, 260));
    const after = f.session.toScreen(head);
    expect(after[0]).toBeCloseTo(before[0], 3);
    expect(after[1]).toBeCloseTo(before[1], 3);
  });

  it('G in the front orthographic view moves the bone exactly with the mouse, at any depth', () => {
    const f = fakeSession(makeRig(), 'pose');
    f.store.getState().select(['Spine']);
    f.session.viewFrom('front');
    f.flush();
    const i = f.session.runtime!.layout.indexOf('Spine');
    const head = () => f.session.runtime!.pose.world.slice(16 * i + 12, 16 * i + 15);
    const [x0, y0] = f.session.toScreen(head());
    f.session.pointerMove(at(300, 300));
    f.session.startTransform('grab');
    f.session.pointerMove(at(340, 270));
    f.session.keyDown(key('Enter'));
    f.flush();
    const [x1, y1] = f.session.toScreen(head());
    expect(x1 - x0).toBeCloseTo(40, 3);
    expect(y1 - y0).toBeCloseTo(-30, 3);
  });
});
