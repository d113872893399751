// An orbit camera around a target point, Y up, perspective or orthographic. Pure math (no DOM): the renderer sets
// its aspect.
import { mat4, quat, vec3 } from 'gl-matrix';
import type { RigDocument } from '@bonework/skeleton';
import { documentBounds } from './bounds';
import { rayFromCanvas, type Ray } from './picking/ray';
import type { RigRuntimeLike } from './types';

const MIN_PITCH = -Math.PI / 2 + 1e-3;
const MAX_PITCH = Math.PI / 2 - 1e-3;

/**
 * Radians the camera turns per CSS pixel dragged: Blender's default turntable orbit sensitivity (0.4° per pixel,
 * `view_rotate_sensitivity_turntable`), so an 80 px drag turns 32°, as a Blender user's hand expects.
 */
export const ORBIT_RADIANS_PER_PIXEL = (0.4 * Math.PI) / 180;

/** Blender's numpad views, as yaw and pitch (glTF's front is +Z, Blender's -Y). */
export type ViewSide = 'front' | 'back' | 'right' | 'left' | 'top' | 'bottom';
const SIDES: Record<ViewSide, readonly [number, number]> = {
  front: [0, 0],
  back: [Math.PI, 0],
  right: [Math.PI / 2, 0],
  left: [-Math.PI / 2, 0],
  top: [0, Math.PI / 2],
  bottom: [0, -Math.PI / 2],
};

export class OrbitCamera {
  readonly target = vec3.fromValues(0, 1, 0);
  /** Distance from the target to the eye. */
  distance = 4;
  /** Rotation about +Y, radians; 0 looks down -Z (eye on +Z). */
  yaw = 0.5;
  /** Elevation, radians; positive looks down on the target. */
  pitch = 0.3;
  /** Vertical field of view, radians. */
  fov = (45 * Math.PI) / 180;
  /** Width / height of the drawing buffer. */
  aspect = 1;
  /**
   * Parallel projection: the view shows `distance · tan(fov / 2)` world units above and below the target, as the
   * perspective does at the target's depth, so switching keeps the target's size. Zooming changes the distance.
   */
  orthographic = false;

  readonly view = mat4.create();
  readonly projection = mat4.create();
  readonly viewProjection = mat4.create();
  readonly inverseViewProjection = mat4.create();
  readonly eye = vec3.create();

  constructor() {
    this.update();
  }

  /**
   * Turns by a drag of (dx, dy) CSS pixels (ORBIT_RADIANS_PER_PIXEL): about the target, or about `pivot` (a world
   * point, e.g. the selection), which then stays where it is on screen while the view turns around it.
   */
  orbit(dx: number, dy: number, pivot?: ArrayLike<number>): void {
    const before = this.orientation(quat.create());
    this.yaw -= dx * ORBIT_RADIANS_PER_PIXEL;
    this.pitch = Math.min(MAX_PITCH, Math.max(MIN_PITCH, this.pitch + dy * ORBIT_RADIANS_PER_PIXEL));
    if (pivot) {
      // The world turns about the pivot by after · before⁻¹: the target turns with it.
      const turn = quat.multiply(quat.create(), this.orientation(quat.create()), quat.invert(before, before));
      const offset = vec3.sub(vec3.create(), this.target, pivot as vec3);
      vec3.transformQuat(offset, offset, turn);
      vec3.add(this.target, pivot as vec3, offset);
    }
    this.update();
  }

  /** Looks from one of Blender's numpad sides at the target (keeping the distance). */
  viewFrom(side: ViewSide): void {
    [this.yaw, this.pitch] = SIDES[side];
    this.update();
  }

  /** The camera's rotation (camera space to world): yaw about +Y, then pitch down about the camera's X. */
  orientation(out: quat): quat {
    quat.setAxisAngle(out, [0, 1, 0], this.yaw);
    return quat.rotateX(out, out, -this.pitch);
  }

  /**
   * The point the view is seen from, for what faces the viewer: the eye, or with a parallel projection a point far
   * back along the view axis (every ray is parallel there).
   */
  viewpoint(out: vec3): vec3 {
    if (!this.orthographic) return vec3.copy(out, this.eye);
    const back = vec3.sub(out, this.eye, this.target);
    return vec3.scaleAndAdd(out, this.target, back, 1e4);
  }

  /**
   * The picking ray under canvas point (x, y) of a `width` × `height` CSS pixel canvas. Perspective rays all pass
   * through the eye: they start there, so a hit's distance is from the camera. Orthographic rays are parallel:
   * each starts on the near plane under the point.
   */
  rayAt(x: number, y: number, width: number, height: number, out: Ray): Ray {
    rayFromCanvas(this.inverseViewProjection, x, y, width, height, out);
    if (!this.orthographic) out.origin.set(this.eye);
    return out;
  }

  /** World units per CSS pixel at `depth` along the view (the same everywhere in orthographic). */
  worldPerPixel(depth: number, height: number): number {
    const d = this.orthographic ? this.distance : depth;
    return (2 * d * Math.tan(this.fov / 2)) / Math.max(1, height);
  }

  /** Moves the target in the view plane; dx, dy in CSS pixels of a viewport `height` pixels tall. */
  pan(dx: number, dy: number, height = 500): void {
    const worldPerPixel = this.worldPerPixel(this.distance, height);
    const v = this.view;
    // Rows of the view rotation are the camera's right and up axes in world space.
    const rx = v[0],
      ry = v[4],
      rz = v[8];
    const ux = v[1],
      uy = v[5],
      uz = v[9];
    const sx = -dx * worldPerPixel,
      sy = dy * worldPerPixel;
    this.target[0] += rx * sx + ux * sy;
    this.target[1] += ry * sx + uy * sy;
    this.target[2] += rz * sx + uz * sy;
    this.update();
  }

  /** Multiplies the distance by `factor` (< 1 moves closer). */
  zoom(factor: number): void {
    this.distance = Math.min(1e6, Math.max(1e-4, this.distance * factor));
    this.update();
  }

  /** Aims at the centre of an axis-aligned box and backs off until its bounding sphere fits. */
  frameBounds(min: ArrayLike<number>, max: ArrayLike<number>): void {
    const radius = Math.max(1e-3, 0.5 * Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]));
    vec3.set(this.target, (min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2);
    const halfFov = Math.min(this.fov / 2, Math.atan(Math.tan(this.fov / 2) * this.aspect));
    this.distance = (radius / Math.sin(halfFov)) * 1.05;
    this.update();
  }

  /** Frames every mesh of the document, posed by `runtime` when given, else at rest. */
  frameAll(doc: RigDocument, runtime?: RigRuntimeLike | null): void {
    const { min, max } = documentBounds(doc, runtime);
    this.frameBounds(min, max);
  }

  /** Recomputes eye and matrices; call after changing the public fields directly. */
  update(): void {
    const cp = Math.cos(this.pitch);
    vec3.set(
      this.eye,
      this.target[0] + this.distance * cp * Math.sin(this.yaw),
      this.target[1] + this.distance * Math.sin(this.pitch),
      this.target[2] + this.distance * cp * Math.cos(this.yaw),
    );
    // Up from the orientation, not world Y: looking straight down (the top view) is no degenerate lookAt.
    const sy = Math.sin(this.pitch);
    const up: vec3 = [-sy * Math.sin(this.yaw), Math.cos(this.pitch), -sy * Math.cos(this.yaw)];
    mat4.lookAt(this.view, this.eye, this.target, up);
    // Near/far follow the distance so depth precision suits any model size.
    const far = this.distance * 100;
    if (this.orthographic) {
      const h = this.distance * Math.tan(this.fov / 2);
      // Depth is linear here: the near plane may lie behind the eye, so nothing close to it is cut away.
      mat4.ortho(this.projection, -h * this.aspect, h * this.aspect, -h, h, -far, far);
    } else {
      mat4.perspective(this.projection, this.fov, this.aspect, this.distance * 0.01, far);
    }
    mat4.multiply(this.viewProjection, this.projection, this.view);
    mat4.invert(this.inverseViewProjection, this.viewProjection);
  }
}
