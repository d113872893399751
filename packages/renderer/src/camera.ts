// An orbit camera around a target point, Y up. Pure math (no DOM): the renderer sets its aspect.
import { mat4, vec3 } from 'gl-matrix';
import type { RigDocument } from '@bonework/skeleton';
import { documentBounds } from './bounds';
import type { RigRuntimeLike } from './types';

const MIN_PITCH = -Math.PI / 2 + 1e-3;
const MAX_PITCH = Math.PI / 2 - 1e-3;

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

  readonly view = mat4.create();
  readonly projection = mat4.create();
  readonly viewProjection = mat4.create();
  readonly inverseViewProjection = mat4.create();
  readonly eye = vec3.create();

  constructor() {
    this.update();
  }

  /** Turns about the target by pixel-like deltas (0.01 rad per unit). */
  orbit(dx: number, dy: number): void {
    this.yaw -= dx * 0.01;
    this.pitch = Math.min(MAX_PITCH, Math.max(MIN_PITCH, this.pitch + dy * 0.01));
    this.update();
  }

  /** Moves the target in the view plane; dx, dy in CSS pixels of a viewport `height` pixels tall. */
  pan(dx: number, dy: number, height = 500): void {
    const worldPerPixel = (2 * this.distance * Math.tan(this.fov / 2)) / height;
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
    mat4.lookAt(this.view, this.eye, this.target, [0, 1, 0]);
    // Near/far follow the distance so depth precision suits any model size.
    mat4.perspective(this.projection, this.fov, this.aspect, this.distance * 0.01, this.distance * 100);
    mat4.multiply(this.viewProjection, this.projection, this.view);
    mat4.invert(this.inverseViewProjection, this.viewProjection);
  }
}
