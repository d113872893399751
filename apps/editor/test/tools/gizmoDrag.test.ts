// The transform gizmo as a tool: where it is drawn, hover, and every drag (move along an axis / in a plane,
// rotate on a ring / the trackball, scale) in Pose and Edit mode: one undo step per drag, Esc cancels exactly,
// a drag that changes nothing records nothing. Expected values come from the world matrices the runtime computes.
import { describe, expect, it } from 'vitest';
import { mat3, mat4, quat, vec3 } from 'gl-matrix';
import {
  along,
  layoutGizmo,
  ringPoints,
  toCanvas,
  type GizmoLayout,
  type GizmoSpec,
  type GizmoView,
} from '@bonework/renderer';
import { makeRig } from '../fixtures';
import { gizmoOptions, type GizmoChoice, type GizmoOrientation } from '../../src/viewport/gizmoOptions';
import type { Mode } from '../../src/store/uiSlice';
import { HEIGHT, WIDTH, at, fakeSession, key } from './fakes';

type Fake = ReturnType<typeof fakeSession>;

function setup(mode: Mode, gizmo: GizmoChoice, orientation: GizmoOrientation = 'global', bone = 'Spine') {
  gizmoOptions.getState().setMode(gizmo);
  gizmoOptions.getState().setOrientation(orientation);
  const f = fakeSession(makeRig(), mode);
  f.store.getState().select([bone]);
  f.flush();
  return f;
}

const viewOf = (f: Fake): GizmoView => ({
  view: f.camera.view,
  viewProjection: f.camera.viewProjection,
  inverseViewProjection: f.camera.inverseViewProjection,
  width: WIDTH,
  height: HEIGHT,
});

/** The gizmo of the last frame drawn. */
function drawn(f: Fake): GizmoSpec | null | undefined {
  return f.renderer.render.mock.calls.at(-1)![1].gizmo;
}

function laidOut(f: Fake): GizmoLayout {
  return layoutGizmo(drawn(f)!, viewOf(f))!;
}

function worldOf(f: Fake, bone: string): mat4 {
  const i = f.session.runtime!.layout.indexOf(bone);
  return mat4.clone(f.session.runtime!.pose.world.subarray(16 * i, 16 * i + 16));
}

const head = (m: mat4) => vec3.fromValues(m[12], m[13], m[14]);

/** Press at `from`, move to `to` in steps, flush the frames; returns the fake. */
function drag(f: Fake, from: readonly number[], to: readonly number[], release = true): void {
  f.session.pointerMove(at(from[0], from[1]));
  f.session.pointerDown(at(from[0], from[1]), true);
  for (let s = 1; s <= 4; s++)
    f.session.pointerMove(at(from[0] + ((to[0] - from[0]) * s) / 4, from[1] + ((to[1] - from[1]) * s) / 4));
  if (release) f.session.pointerUp(at(to[0], to[1]));
  f.flush();
}

/** The world rotation taking the bone's world matrix `before` to `after`, as a unit axis and an angle. */
function worldTurn(before: mat4, after: mat4): { axis: vec3; angle: number } {
  const q0 = mat4.getRotation(quat.create(), before);
  const q1 = mat4.getRotation(quat.create(), after);
  const d = quat.multiply(quat.create(), q1, quat.invert(quat.create(), q0));
  const axis = vec3.create();
  let angle = quat.getAxisAngle(axis, d);
  if (angle > Math.PI) {
    angle = 2 * Math.PI - angle;
    vec3.negate(axis, axis);
  }
  return { axis, angle };
}

describe('the gizmo', () => {
  it('is drawn on the active bone in Pose and Edit mode (not when off, nor scale in Edit mode)', () => {
    const f = setup('pose', 'move');
    const spec = drawn(f)!;
    expect(spec.mode).toBe('move');
    expect(Array.from(spec.origin)).toEqual(Array.from(head(worldOf(f, 'Spine'))));
    expect(drawn(setup('edit', 'rotate'))?.mode).toBe('rotate');
    expect(drawn(setup('edit', 'scale'))).toBeNull();
    expect(drawn(setup('pose', 'off'))).toBeNull();
    expect(drawn(setup('object', 'move'))).toBeNull();
  });

  it('turns with the orientation: local is the bone’s axes, parent its parent’s', () => {
    const f = setup('pose', 'move', 'local');
    const local = worldOf(f, 'Spine');
    drawn(f)!.axes.forEach((a, c) => {
      const column = vec3.normalize(vec3.create(), [local[4 * c], local[4 * c + 1], local[4 * c + 2]]);
      expect(vec3.distance(a, column)).toBeLessThan(1e-6);
    });
    gizmoOptions.getState().setOrientation('parent');
    f.flush();
    const parent = worldOf(f, 'Hip');
    drawn(f)!.axes.forEach((a, c) => {
      const column = vec3.normalize(vec3.create(), [parent[4 * c], parent[4 * c + 1], parent[4 * c + 2]]);
      expect(vec3.distance(a, column)).toBeLessThan(1e-6);
    });
  });

  it('highlights the handle under the pointer', () => {
    const f = setup('pose', 'move');
    const g = laidOut(f);
    const tip = toCanvas(viewOf(f), along(g, 1, 0.9))!;
    f.session.pointerMove(at(tip[0], tip[1]));
    f.flush();
    expect(drawn(f)!.hover).toBe('y');
    f.session.pointerMove(at(5, 5));
    f.flush();
    expect(drawn(f)!.hover).toBeNull();
  });

  it('a press away from the gizmo orbits as before', () => {
    const f = setup('pose', 'move');
    f.session.pointerDown(at(5, 5), true);
    expect(f.session.deepest().id).toBe('orbiting');
  });
});

describe('GizmoDrag in Pose mode', () => {
  it('the X arrow moves the bone along world X only, as one undo step; undo puts it back', () => {
    const f = setup('pose', 'move');
    const g = laidOut(f);
    const before = head(worldOf(f, 'Spine'));
    const from = toCanvas(viewOf(f), along(g, 0, 0.9))!;
    const to = toCanvas(viewOf(f), along(g, 0, 1.6))!;
    drag(f, from, [to[0], to[1] + 25], false); // off the axis too: only the part along it counts
    expect(f.session.deepest().id).toBe('gizmoDrag');
    expect(f.store.getState().draft?.label).toBe('Move "Spine"');
    f.session.pointerUp(at(to[0], to[1] + 25));
    f.flush();
    const after = head(worldOf(f, 'Spine'));
    expect(after[0] - before[0]).toBeGreaterThan(0.3 * g.size);
    expect(Math.abs(after[1] - before[1])).toBeLessThan(1e-5);
    expect(Math.abs(after[2] - before[2])).toBeLessThan(1e-5);
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Move "Spine"']);
    expect(f.session.deepest().id).toBe('pose');
    f.store.getState().undo();
    f.flush();
    expect(vec3.distance(head(worldOf(f, 'Spine')), before)).toBeLessThan(1e-6);
  });

  it('the parent orientation’s X arrow changes only the local X location', () => {
    const f = setup('pose', 'move', 'parent');
    const g = laidOut(f);
    const start = f.store.getState().edit.rig.skeleton.bones[3].rest.translation;
    drag(f, toCanvas(viewOf(f), along(g, 0, 0.9))!, toCanvas(viewOf(f), along(g, 0, 0.4))!);
    const t = f.store.getState().edit.pose.Spine.translation;
    expect(t[0] - start[0]).toBeLessThan(-0.2 * g.size);
    expect(t[1]).toBeCloseTo(start[1], 5);
    expect(t[2]).toBeCloseTo(start[2], 5);
  });

  it('a plane handle moves in its plane; the centre in the view plane', () => {
    const f = setup('pose', 'move');
    const g = laidOut(f);
    const before = head(worldOf(f, 'Spine'));
    drag(f, toCanvas(viewOf(f), along(g, 0, 0.4, 2, 0.4))!, toCanvas(viewOf(f), along(g, 0, 0.9, 2, 0.1))!); // zx
    const after = head(worldOf(f, 'Spine'));
    expect(after[0] - before[0]).toBeCloseTo(0.5 * g.size, 3);
    expect(after[2] - before[2]).toBeCloseTo(-0.3 * g.size, 3);
    expect(Math.abs(after[1] - before[1])).toBeLessThan(1e-5);

    const g2 = laidOut(f);
    const c = g2.centre;
    drag(f, [c[0] + 2, c[1] + 1], [c[0] + 40, c[1] - 30]);
    const moved = vec3.sub(vec3.create(), head(worldOf(f, 'Spine')), after);
    expect(vec3.length(moved)).toBeGreaterThan(0);
    expect(Math.abs(vec3.dot(moved, g2.toViewer))).toBeLessThan(1e-4 * vec3.length(moved) + 1e-6);
    expect(f.store.getState().history.past).toHaveLength(2);
  });

  it('a ring drag rotates about that axis, towards the pointer, by the angle swept on screen', () => {
    const f = setup('pose', 'rotate');
    const g = laidOut(f);
    const v = viewOf(f);
    const before = worldOf(f, 'Spine');
    // The X ring's front point farthest from the centre on screen, then one a sixth of a turn along.
    const points = ringPoints(g, 0);
    const onScreen = points.map((p) => toCanvas(v, p.point)!);
    let i = 0;
    onScreen.forEach((p, k) => {
      const d = (q: number[]) => Math.hypot(q[0] - g.centre[0], q[1] - g.centre[1]);
      if (points[k].front && points[(k + 8) % 64].front && d(p) > d(onScreen[i])) i = k;
    });
    const from = onScreen[i],
      to = onScreen[(i + 8) % 64];
    drag(f, from, to);
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Rotate "Spine"']);
    const { axis, angle } = worldTurn(before, worldOf(f, 'Spine'));
    expect(Math.abs(axis[0])).toBeCloseTo(1, 4);
    const swept = Math.abs(
      Math.atan2(g.centre[1] - to[1], to[0] - g.centre[0]) - Math.atan2(g.centre[1] - from[1], from[0] - g.centre[0]),
    );
    expect(angle).toBeCloseTo(Math.min(swept, 2 * Math.PI - swept), 4);
    // Towards the pointer: the grabbed ring point turns nearer to where the pointer went.
    const r = mat3.fromMat4(
      mat3.create(),
      mat4.multiply(mat4.create(), worldOf(f, 'Spine'), mat4.invert(mat4.create(), before)!),
    );
    const p = vec3.sub(vec3.create(), points[i].point, g.origin);
    const q = vec3.sub(vec3.create(), points[(i + 8) % 64].point, g.origin);
    expect(vec3.distance(vec3.transformMat3(vec3.create(), p, r), q)).toBeLessThan(vec3.distance(p, q));
    // The head stays where it was.
    expect(vec3.distance(head(worldOf(f, 'Spine')), head(before))).toBeLessThan(1e-5);
  });

  it('the view ring turns about the view axis; the trackball about the view-plane axis across the drag', () => {
    const f = setup('pose', 'rotate');
    const g = laidOut(f);
    let before = worldOf(f, 'Spine');
    const [cx, cy] = g.centre;
    drag(f, [cx + 96, cy], [cx, cy - 96]); // a quarter turn counter-clockwise on the view ring
    let turn = worldTurn(before, worldOf(f, 'Spine'));
    expect(turn.angle).toBeCloseTo(Math.PI / 2, 4);
    expect(vec3.dot(turn.axis, g.toViewer)).toBeCloseTo(1, 4);

    before = worldOf(f, 'Spine');
    drag(f, [cx + 10, cy + 5], [cx + 50, cy + 5]); // 40 px right inside the rings: half the arm, half a radian
    turn = worldTurn(before, worldOf(f, 'Spine'));
    expect(turn.angle).toBeCloseTo(0.5, 4);
    expect(vec3.dot(turn.axis, g.up)).toBeCloseTo(1, 4);
    expect(f.store.getState().history.past).toHaveLength(2);
  });

  it('a scale handle scales the bone’s own axis by the ratio of distances; the centre scales uniformly', () => {
    const f = setup('pose', 'scale', 'local');
    const g = laidOut(f);
    const v = viewOf(f);
    const from = toCanvas(v, along(g, 0, 1))!;
    const c = g.centre;
    drag(f, from, [c[0] + 2 * (from[0] - c[0]), c[1] + 2 * (from[1] - c[1])]);
    expect(f.store.getState().edit.pose.Spine.scale.map((s) => +s.toFixed(4))).toEqual([2, 1, 1]);
    drag(f, [c[0] + 4, c[1] + 3], [c[0] + 2, c[1] + 1.5]);
    expect(f.store.getState().edit.pose.Spine.scale.map((s) => +s.toFixed(4))).toEqual([1, 0.5, 0.5]);
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Scale "Spine"', 'Scale "Spine"']);
  });

  it('Esc, a right click or a mode switch cancel exactly, with no undo step; a drag back to the start records none', () => {
    for (const end of ['Escape', 'right', 'mode'] as const) {
      const f = setup('pose', 'move');
      const g = laidOut(f);
      const before = f.store.getState().edit;
      drag(f, toCanvas(viewOf(f), along(g, 0, 0.9))!, toCanvas(viewOf(f), along(g, 0, 1.5))!, false);
      expect(f.store.getState().draft).not.toBeNull();
      if (end === 'Escape') expect(f.session.keyDown(key('Escape'))).toBe(true);
      if (end === 'right') f.session.pointerDown(at(10, 10, { button: 2 }), true);
      if (end === 'mode') f.store.getState().setMode('object');
      expect(f.store.getState().draft).toBeNull();
      expect(f.store.getState().edit).toBe(before);
      expect(f.store.getState().history.past).toHaveLength(0);
      if (end !== 'mode') expect(f.store.getState().status).toBe('Move cancelled');
      // The drag is over: the release and later moves change nothing.
      f.session.pointerUp(at(10, 10));
      f.session.pointerMove(at(300, 300));
      expect(f.store.getState().draft).toBeNull();
    }
    const f = setup('pose', 'move');
    const from = toCanvas(viewOf(f), along(laidOut(f), 0, 0.9))!;
    drag(f, from, from);
    expect(f.store.getState().history.past).toHaveLength(0);
    expect(f.session.deepest().id).toBe('pose');
  });
});

describe('GizmoDrag in Edit mode', () => {
  it('the Y arrow moves the joint at rest along world Y only, as one undo step', () => {
    const f = setup('edit', 'move', 'global', 'Spine');
    const g = laidOut(f);
    const before = head(worldOf(f, 'Spine'));
    drag(f, toCanvas(viewOf(f), along(g, 1, 0.9))!, toCanvas(viewOf(f), along(g, 1, 0.5))!);
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Move "Spine"']);
    const after = head(worldOf(f, 'Spine'));
    expect(after[1] - before[1]).toBeCloseTo(-0.4 * g.size, 3);
    expect(Math.abs(after[0] - before[0])).toBeLessThan(1e-5);
    expect(Math.abs(after[2] - before[2])).toBeLessThan(1e-5);
    expect(f.store.getState().edit.pose).toEqual({}); // the rest moved, not a pose
  });

  it('refuses to drop a joint onto its parent’s joint, as G does; Esc then cancels', () => {
    const f = setup('edit', 'move', 'parent', 'Head');
    const g = laidOut(f);
    // Head sits one unit along Spine's Y: the same drag along the parent's Y arrow, one unit back.
    const spineHead = head(worldOf(f, 'Spine'));
    const from = toCanvas(viewOf(f), along(g, 1, 0.5))!;
    const y = g.axes[1];
    const to = toCanvas(viewOf(f), [
      spineHead[0] + 0.5 * g.size * y[0],
      spineHead[1] + 0.5 * g.size * y[1],
      spineHead[2] + 0.5 * g.size * y[2],
    ])!;
    f.session.pointerMove(at(from[0], from[1]));
    f.session.pointerDown(at(from[0], from[1]), true);
    f.session.pointerMove(at(to[0], to[1]));
    f.session.pointerUp(at(to[0], to[1]));
    expect(f.store.getState().status).toMatch(/"Head" is on the joint of "Spine"/);
    expect(f.session.deepest().id).toBe('gizmoDrag');
    expect(f.store.getState().history.past).toHaveLength(0);
    f.session.keyDown(key('Escape'));
    expect(f.store.getState().draft).toBeNull();
    expect(f.session.deepest().id).toBe('edit');
  });

  it('the view ring turns the joint at rest', () => {
    const f = setup('edit', 'rotate', 'global', 'Head');
    const g = laidOut(f);
    const before = worldOf(f, 'Head');
    const [cx, cy] = g.centre;
    drag(f, [cx, cy - 96], [cx + 96, cy]); // a quarter turn clockwise
    const turn = worldTurn(before, worldOf(f, 'Head'));
    expect(turn.angle).toBeCloseTo(Math.PI / 2, 4);
    expect(vec3.dot(turn.axis, g.toViewer)).toBeCloseTo(-1, 4);
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Rotate "Head"']);
  });
});
