// Blender's G / R / S as tools (Pose mode and Edit mode): R by the angle swept around the pivot, S by the distance
// to it, X/Y/Z constraints, typed values, Shift precision, Ctrl snapping, and no undo step for an edit that
// changes nothing.
import { describe, expect, it } from 'vitest';
import { mat4, quat, vec3 } from 'gl-matrix';
import { makeRig } from '../fixtures';
import { at, fakeSession, key } from './fakes';

const SPINE = 3;

/** Pose mode, Spine active, the camera looking at Spine's head from the front (down -Z). */
function posing(mode: 'pose' | 'edit' = 'pose', bone = 'Spine') {
  const f = fakeSession(makeRig(), mode);
  f.store.getState().select([bone]);
  const i = f.session.runtime!.layout.indexOf(bone);
  const head = f.session.runtime!.pose.world.slice(16 * i + 12, 16 * i + 15);
  Object.assign(f.camera, { yaw: 0, pitch: 0 });
  vec3.copy(f.camera.target, head);
  f.camera.update();
  const [px, py] = f.session.toScreen(head);
  return { ...f, px, py, i };
}

function worldRotation(f: ReturnType<typeof posing>): quat {
  f.flush();
  const m = f.session.runtime!.pose.world.slice(16 * f.i, 16 * f.i + 16);
  return mat4.getRotation(quat.create(), m);
}

/** The angle (radians) and axis of b · a⁻¹. */
function turnBetween(a: quat, b: quat): { angle: number; axis: vec3 } {
  const d = quat.multiply(quat.create(), b, quat.invert(quat.create(), a));
  if (d[3] < 0) quat.scale(d, d, -1);
  const axis = vec3.create();
  return { angle: quat.getAxisAngle(axis, d), axis };
}

const typeKeys = (f: ReturnType<typeof posing>, keys: string) => {
  for (const k of keys.split(' ')) f.session.keyDown(key(k));
};

describe('ModalTransform (Blender G / R / S)', () => {
  it('R: a vertical move around the pivot rotates by the angle swept, about the view axis', () => {
    const f = posing();
    const before = worldRotation(f);
    f.session.pointerMove(at(f.px + 100, f.py));
    f.session.startTransform('rotate');
    // Straight up from right of the pivot to above-right of it: 45° counter-clockwise as seen.
    f.session.pointerMove(at(f.px + 100, f.py - 50));
    f.session.pointerMove(at(f.px + 100, f.py - 100));
    const { angle, axis } = turnBetween(before, worldRotation(f));
    expect(angle).toBeCloseTo(Math.PI / 4, 4);
    expect(axis[2]).toBeCloseTo(1, 4); // towards the viewer: counter-clockwise on screen
    expect(f.store.getState().status).toMatch(/Rot: 45\.0° about the view axis/);
    f.session.keyDown(key('Enter'));
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Rotate "Spine"']);
  });

  it('R: a move made before the key but handed over after it is where R began, not a sweep', () => {
    const f = posing();
    const before = worldRotation(f);
    f.session.pointerMove(at(f.px - 300, f.py + 200)); // where the tracker last saw the pointer
    const pressed = performance.now();
    f.session.startTransform('rotate');
    // The browser delivers the move to beside the pivot late: its time is before the key press.
    f.session.pointerMove(at(f.px + 100, f.py, { time: pressed - 5 }));
    f.session.pointerMove(at(f.px + 100, f.py - 50, { time: pressed + 20 }));
    f.session.pointerMove(at(f.px + 100, f.py - 100, { time: pressed + 40 }));
    const { angle } = turnBetween(before, worldRotation(f));
    expect(angle).toBeCloseTo(Math.PI / 4, 4);
  });

  it('R Z 45 Enter: exactly 45° about world Z; the header shows the typed value', () => {
    const f = posing();
    // Seen from the side, so that the typed value, not the view, decides the axis.
    Object.assign(f.camera, { yaw: 1.1, pitch: 0.4 });
    f.camera.update();
    const before = worldRotation(f);
    f.session.pointerMove(at(f.px + 80, f.py + 30));
    f.session.startTransform('rotate');
    f.session.pointerMove(at(f.px + 10, f.py - 90)); // the mouse does not count once a value is typed
    typeKeys(f, 'z 4 5');
    expect(f.store.getState().status).toMatch(/Rot: \[45\|\]° about global Z/);
    f.session.keyDown(key('Enter'));
    const { angle, axis } = turnBetween(before, worldRotation(f));
    expect(angle).toBeCloseTo(Math.PI / 4, 5);
    expect(axis[2]).toBeCloseTo(1, 5);
    expect(f.store.getState().history.past).toHaveLength(1);
  });

  it('R, Enter without moving: nothing changed, no undo step; G back to where it began: none either', () => {
    const f = posing();
    const before = f.store.getState().edit;
    f.session.pointerMove(at(f.px + 50, f.py));
    f.session.startTransform('rotate');
    f.session.keyDown(key('Enter'));
    expect(f.store.getState().history.past).toHaveLength(0);
    expect(f.store.getState().edit).toBe(before);
    expect(f.store.getState().draft).toBeNull();
    expect(f.store.getState().status).toMatch(/nothing changed/);
    f.session.startTransform('grab');
    f.session.pointerMove(at(f.px + 90, f.py + 10));
    f.session.pointerMove(at(f.px + 50, f.py));
    f.session.pointerDown(at(f.px + 50, f.py), true);
    expect(f.store.getState().history.past).toHaveLength(0);
    expect(f.session.deepest().id).toBe('pose');
  });

  it('G X 0.5 Enter moves the head 0.5 along world X; G X X moves along the bone’s own X', () => {
    const f = posing();
    f.flush();
    const head = () => {
      f.flush();
      return Array.from(f.session.runtime!.pose.world.slice(16 * SPINE + 12, 16 * SPINE + 15));
    };
    const h0 = head();
    f.session.pointerMove(at(f.px + 10, f.py));
    f.session.startTransform('grab');
    typeKeys(f, 'x 0 . 5');
    expect(f.store.getState().status).toMatch(/D: \[0\.5\|\] along global X/);
    f.session.keyDown(key('Enter'));
    const h1 = head();
    [0.5, 0, 0].forEach((v, k) => expect(h1[k] - h0[k]).toBeCloseTo(v, 5));

    const boneX = f.session.runtime!.pose.world.slice(16 * SPINE, 16 * SPINE + 3);
    f.session.startTransform('grab');
    typeKeys(f, 'x x 1');
    expect(f.store.getState().status).toMatch(/along local X/);
    f.session.keyDown(key('Enter'));
    const h2 = head();
    [0, 1, 2].forEach((k) => expect(h2[k] - h1[k]).toBeCloseTo(boneX[k], 5));
    // A third X: no constraint, the mouse moves freely again.
    f.session.startTransform('grab');
    typeKeys(f, 'x x x');
    expect(f.store.getState().status).not.toMatch(/along/);
    f.session.keyDown(key('Escape'));
  });

  it('typed minus, decimal point and backspace: R - 3 0 . 5 Backspace Backspace Enter is -30°', () => {
    const f = posing();
    const before = worldRotation(f);
    f.session.pointerMove(at(f.px + 50, f.py));
    f.session.startTransform('rotate');
    typeKeys(f, 'z - 3 0 . 5 Backspace Backspace');
    expect(f.store.getState().status).toMatch(/\[-30\|\]°/);
    f.session.keyDown(key('Enter'));
    const { angle, axis } = turnBetween(before, worldRotation(f));
    expect(angle).toBeCloseTo(Math.PI / 6, 5);
    expect(axis[2]).toBeCloseTo(-1, 5);
  });

  it('Ctrl snaps the angle to 5°; Shift makes the mouse count a tenth', () => {
    const f = posing();
    const before = worldRotation(f);
    f.session.pointerMove(at(f.px + 100, f.py));
    f.session.startTransform('rotate');
    // atan(37/100) = 20.3°: snapped to 20°.
    f.session.pointerMove(at(f.px + 100, f.py - 37, { ctrl: true }));
    expect(turnBetween(before, worldRotation(f)).angle).toBeCloseTo((20 * Math.PI) / 180, 5);
    f.session.keyDown(key('Escape'));

    f.session.pointerMove(at(f.px, f.py));
    f.session.startTransform('grab');
    f.session.pointerMove(at(f.px + 100, f.py, { shift: true }));
    const moved = f.store.getState().draft!.state.pose.Spine.translation;
    const t0 = f.store.getState().edit.rig.skeleton.bones[SPINE].rest.translation;
    const distance = Math.hypot(...moved.map((v, k) => v - t0[k]));
    // 100 px at a tenth is 10 px of world at the head's depth.
    expect(distance).toBeCloseTo(10 * f.session.worldPerPixelAt(f.camera.target), 5);
    f.session.keyDown(key('Escape'));
  });

  it('S scales by the distance to the pivot over the start distance; S Y 2 scales the bone’s Y only', () => {
    const f = posing();
    f.session.pointerMove(at(f.px + 40, f.py + 30)); // 50 px from the pivot
    f.session.startTransform('scale');
    f.session.pointerMove(at(f.px - 60, f.py + 80)); // 100 px, on another side
    expect(f.store.getState().draft!.state.pose.Spine.scale.map((v) => +v.toFixed(6))).toEqual([2, 2, 2]);
    f.session.keyDown(key('Escape'));
    f.session.startTransform('scale');
    typeKeys(f, 'y 2');
    f.session.keyDown(key('Enter'));
    expect(f.store.getState().edit.pose.Spine.scale).toEqual([1, 2, 1]);
  });

  it('Edit mode: R Z 30 turns the joint at rest; R Enter without moving records nothing; E Enter still extrudes', () => {
    const f = posing('edit', 'Head');
    const rest0 = f.store.getState().edit.rig.skeleton.bones[4].rest.rotation;
    f.session.pointerMove(at(f.px + 50, f.py));
    f.session.startTransform('rotate');
    typeKeys(f, 'z 3 0');
    f.session.keyDown(key('Enter'));
    const rest1 = f.store.getState().edit.rig.skeleton.bones[4].rest.rotation;
    const { angle } = turnBetween(rest0, rest1);
    expect(angle).toBeCloseTo(Math.PI / 6, 5);
    expect(f.store.getState().history.past).toHaveLength(1);
    f.session.startTransform('rotate');
    f.session.keyDown(key('Enter'));
    expect(f.store.getState().history.past).toHaveLength(1);
    f.session.startTransform('grab', true);
    f.session.keyDown(key('Enter'));
    expect(f.store.getState().history.past.map((e) => e.label)[1]).toMatch(/^Extrude/);
  });
});
