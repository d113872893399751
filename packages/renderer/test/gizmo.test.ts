// The transform gizmo's geometry against closed forms: constant screen size, hit tests, and what a drag means.
import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import {
  GIZMO_PIXELS,
  hitGizmo,
  layoutGizmo,
  ringAngle,
  scaleFactor,
  sweptAngle,
  toCanvas,
  trackballRotation,
  translationAlong,
  translationInPlane,
  type GizmoLayout,
  type GizmoMode,
  type GizmoView,
  type Vec3Like,
} from '../src/index';

const W = 800,
  H = 600;
const FOV = Math.PI / 4;
const GLOBAL: [Vec3Like, Vec3Like, Vec3Like] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/** A camera at `eye` looking at `target` (Y up): perspective, or orthographic `2 * half` units tall. */
function camera(eye: Vec3Like, target: Vec3Like, half: number | null = null): GizmoView {
  const view = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
  const projection = half
    ? mat4.ortho(mat4.create(), (-half * W) / H, (half * W) / H, -half, half, 0.1, 100)
    : mat4.perspective(mat4.create(), FOV, W / H, 0.1, 100);
  const viewProjection = mat4.multiply(mat4.create(), projection, view);
  return {
    view,
    viewProjection,
    inverseViewProjection: mat4.invert(mat4.create(), viewProjection)!,
    width: W,
    height: H,
  };
}

const FRONT = camera([0, 0, 10], [0, 0, 0]);
const ORTHO = camera([0, 0, 10], [0, 0, 0], 3);
/** World units per pixel at the origin, 10 units in front of the perspective camera, and for the ortho one. */
const WPP = (2 * 10 * Math.tan(FOV / 2)) / H;
const WPP_ORTHO = 6 / H;

function layout(mode: GizmoMode, v: GizmoView, origin: Vec3Like = [0, 0, 0], axes = GLOBAL): GizmoLayout {
  return layoutGizmo({ mode, origin, axes }, v)!;
}

describe('gizmo layout', () => {
  it('keeps its arm the same length on screen at any distance, in perspective and orthographic views', () => {
    for (const v of [FRONT, camera([0, 0, 40], [0, 0, 0]), ORTHO, camera([3, 2, 30], [0, 0, 0], 10)]) {
      const g = layout('move', v, [0.5, -0.2, 0]);
      const tip = toCanvas(v, [0.5 + g.size * g.right[0], -0.2 + g.size * g.right[1], g.size * g.right[2]])!;
      expect(Math.hypot(tip[0] - g.centre[0], tip[1] - g.centre[1])).toBeCloseTo(GIZMO_PIXELS.arm, 6);
    }
    expect(layout('move', FRONT).worldPerPixel).toBeCloseTo(WPP, 9);
    expect(layout('move', ORTHO).worldPerPixel).toBeCloseTo(WPP_ORTHO, 9);
    // Looking at it from the side: towards the viewer is +X.
    const side = layout('move', camera([10, 0, 0], [0, 0, 0]));
    expect(side.toViewer.map((c) => +c.toFixed(6))).toEqual([1, 0, 0]);
  });

  it('is not laid out behind the camera', () => {
    expect(layoutGizmo({ mode: 'move', origin: [0, 0, 20], axes: GLOBAL }, FRONT)).toBeNull();
  });
});

describe('gizmo hit test', () => {
  const c = [W / 2, H / 2];
  const arm = GIZMO_PIXELS.arm;
  it('finds the move arrows, planes and centre; the arrow along the view does not catch clicks', () => {
    const g = layout('move', FRONT);
    expect(hitGizmo(g, FRONT, c[0] + 0.9 * arm, c[1] + 3)).toBe('x');
    expect(hitGizmo(g, FRONT, c[0] - 2, c[1] - 0.7 * arm)).toBe('y');
    expect(hitGizmo(g, FRONT, c[0] + 0.4 * arm, c[1] - 0.4 * arm)).toBe('xy');
    expect(hitGizmo(g, FRONT, c[0] + 3, c[1] - 4)).toBe('view');
    expect(hitGizmo(g, FRONT, c[0] + 0.4 * arm, c[1] + 0.4 * arm)).toBeNull(); // below X: no plane there
    expect(hitGizmo(g, FRONT, c[0] + 2 * arm, c[1])).toBeNull();
    // Z points at the viewer: its arrow is a dot under the centre, which is the view handle's.
    const oblique = camera([6, 4, 8], [0, 0, 0]);
    const o = layout('move', oblique);
    const zTip = toCanvas(oblique, [0, 0, 0.85 * o.size])!;
    expect(hitGizmo(o, oblique, zTip[0], zTip[1])).toBe('z');
  });

  it('finds the rotate rings (front half), the view ring and the trackball inside', () => {
    const g = layout('rotate', FRONT);
    expect(hitGizmo(g, FRONT, c[0] + GIZMO_PIXELS.viewRing + 3, c[1])).toBe('view');
    // Seen from the front, the Z ring is the circle of the arm; X and Y rings are edge-on lines through the centre.
    expect(hitGizmo(g, FRONT, c[0] + arm * Math.cos(0.7), c[1] - arm * Math.sin(0.7))).toBe('z');
    expect(hitGizmo(g, FRONT, c[0] + 0.5 * arm, c[1] + 2)).toBe('y');
    expect(hitGizmo(g, FRONT, c[0] - 2, c[1] + 0.5 * arm)).toBe('x');
    expect(hitGizmo(g, FRONT, c[0] + 0.4 * arm, c[1] + 0.4 * arm)).toBe('trackball');
    expect(hitGizmo(g, FRONT, c[0] + 1.5 * arm, c[1] + 1.5 * arm)).toBeNull();
  });

  it('finds the scale handles and the uniform centre; scale has no planes', () => {
    const g = layout('scale', ORTHO);
    expect(hitGizmo(g, ORTHO, c[0] + arm, c[1])).toBe('x');
    expect(hitGizmo(g, ORTHO, c[0], c[1])).toBe('view');
    expect(hitGizmo(g, ORTHO, c[0] + 0.4 * arm, c[1] - 0.4 * arm)).toBeNull();
  });

  it('follows the orientation: a local X turned 90° about Z is an arrow pointing up', () => {
    const turned: [Vec3Like, Vec3Like, Vec3Like] = [
      [0, 1, 0],
      [-1, 0, 0],
      [0, 0, 1],
    ];
    const g = layout('move', FRONT, [0, 0, 0], turned);
    expect(hitGizmo(g, FRONT, c[0], c[1] - 0.9 * arm)).toBe('x');
    expect(hitGizmo(g, FRONT, c[0] - 0.9 * arm, c[1])).toBe('y');
  });
});

describe('gizmo drags', () => {
  it('an axis drag moves along the axis by the pointer travel projected on it, in both projections', () => {
    // Perspective rays off the axis's plane meet it obliquely: the closed form holds along the axis's own line.
    for (const [v, wpp, dy] of [
      [FRONT, WPP, 0],
      [ORTHO, WPP_ORTHO, -50],
    ] as const) {
      const t = translationAlong(v, [0, 0, 0], [1, 0, 0], [400, 300], [440, 300 + dy]);
      expect(t[0]).toBeCloseTo(40 * wpp, 5);
      expect(t[1]).toBe(0);
      expect(t[2]).toBe(0);
      // A move across the axis does not move along it.
      expect(translationAlong(v, [0, 0, 0], [1, 0, 0], [400, 300], [400, 200])[0]).toBeCloseTo(0, 5);
      // An axis pointing at the viewer cannot be dragged: no jump.
      expect(translationAlong(v, [0, 0, 0], [0, 0, 1], [400, 300], [450, 300])).toEqual([0, 0, 0]);
    }
    // Seen obliquely, the pointer's ray meets the axis: from 45° above, a drag keeps the X axis point under the pointer.
    const above = camera([0, 10, 10], [0, 0, 0]);
    const target = toCanvas(above, [1.5, 0, 0])!;
    const t = translationAlong(above, [0, 0, 0], [1, 0, 0], toCanvas(above, [0, 0, 0])!, target);
    expect(t[0]).toBeCloseTo(1.5, 4);
  });

  it('a plane drag follows the pointer on the plane; an edge-on plane does not move', () => {
    const t = translationInPlane(FRONT, [0, 0, 0], [0, 0, 1], [400, 300], [430, 260]);
    expect(t[0]).toBeCloseTo(30 * WPP, 5);
    expect(t[1]).toBeCloseTo(40 * WPP, 5);
    expect(t[2]).toBeCloseTo(0, 5);
    expect(translationInPlane(ORTHO, [0, 0, 0], [0, 1, 0], [400, 300], [430, 260])).toEqual([0, 0, 0]);
    const above = camera([0, 10, 10], [0, 0, 0]);
    const hit = translationInPlane(
      above,
      [0, 0, 0],
      [0, 1, 0],
      toCanvas(above, [0, 0, 0])!,
      toCanvas(above, [0.3, 0, -2])!,
    );
    expect(hit[0]).toBeCloseTo(0.3, 4);
    expect(hit[1]).toBeCloseTo(0, 4);
    expect(hit[2]).toBeCloseTo(-2, 4);
  });

  it('a ring drag turns by the angle swept about the centre, signed by where the axis points', () => {
    const g = layout('rotate', FRONT);
    // From the right of the centre to above it: a quarter turn counter-clockwise on screen.
    expect(sweptAngle([400, 300], [450, 300], [400, 250])).toBeCloseTo(Math.PI / 2, 12);
    expect(sweptAngle([400, 300], [450, 300], [400, 350])).toBeCloseTo(-Math.PI / 2, 12);
    // Across the -x axis the angle stays the short way round.
    expect(sweptAngle([400, 300], [350, 299], [350, 301])).toBeCloseTo(2 * Math.atan(1 / 50), 9);
    expect(ringAngle(g, [0, 0, 1], [450, 300], [400, 250])).toBeCloseTo(Math.PI / 2, 12);
    expect(ringAngle(g, [0, 0, -1], [450, 300], [400, 250])).toBeCloseTo(-Math.PI / 2, 12);
    // At angle 30° from the right: any radius, the same angle.
    expect(sweptAngle([400, 300], [410, 300], [400 + 200 * Math.cos(0.5), 300 - 200 * Math.sin(0.5)])).toBeCloseTo(
      0.5,
      12,
    );
  });

  it('the trackball turns about the view-plane axis across the drag, one radian per arm', () => {
    const g = layout('rotate', FRONT);
    const right = trackballRotation(g, GIZMO_PIXELS.arm, 0);
    expect(right.angle).toBeCloseTo(1, 12);
    expect(right.axis.map((x) => +x.toFixed(9))).toEqual([0, 1, 0]); // about up: the near side goes right
    const down = trackballRotation(g, 0, 40);
    expect(down.angle).toBeCloseTo(0.5, 12);
    expect(down.axis.map((x) => +x.toFixed(9))).toEqual([1, 0, 0]); // about right: the near side goes down
    expect(trackballRotation(g, 0, 0).angle).toBe(0);
  });

  it('scale is the ratio of distances from the centre, along the handle or straight', () => {
    expect(scaleFactor([400, 300], [440, 300], [480, 330], [1, 0])).toBeCloseTo(2, 12);
    expect(scaleFactor([400, 300], [440, 300], [380, 300], [1, 0])).toBeCloseTo(-0.5, 12);
    expect(scaleFactor([400, 300], [403, 304], [406, 308], null)).toBeCloseTo(2, 12);
    expect(scaleFactor([400, 300], [400.2, 300], [410, 300], [1, 0])).toBeCloseTo(10, 12);
  });
});
