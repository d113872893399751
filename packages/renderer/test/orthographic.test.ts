// The camera's numpad views, orthographic projection and Blender-rate orbit, held against closed forms; the
// picking ray in orthographic is parallel to the view and starts under the point.
import { describe, expect, it } from 'vitest';
import { vec3, vec4 } from 'gl-matrix';
import { OrbitCamera, ORBIT_RADIANS_PER_PIXEL } from '../src/camera';
import { createRay, projectToCanvas } from '../src/picking/ray';

function ndc(camera: OrbitCamera, p: [number, number, number]): [number, number] {
  const c = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], camera.viewProjection);
  return [c[0] / c[3], c[1] / c[3]];
}

function frontCamera(orthographic: boolean): OrbitCamera {
  const camera = new OrbitCamera();
  vec3.set(camera.target, 0, 1, 0);
  camera.distance = 4;
  camera.aspect = 2;
  camera.orthographic = orthographic;
  camera.viewFrom('front');
  return camera;
}

describe('orthographic views', () => {
  it('front, orthographic: (x, y, z) lands at ((x − tx) / (h·aspect), (y − ty) / h) whatever its depth', () => {
    const camera = frontCamera(true);
    const h = 4 * Math.tan(camera.fov / 2);
    for (const p of [
      [0.5, 1.3, 0],
      [0.5, 1.3, -2.5],
      [-1.2, 0.2, 1.5],
    ] as [number, number, number][]) {
      const [x, y] = ndc(camera, p);
      expect(x).toBeCloseTo(p[0] / (h * 2), 5);
      expect(y).toBeCloseTo((p[1] - 1) / h, 5);
    }
    // Perspective, for contrast: divided by the depth from the eye (z = 4 in front of the target).
    const persp = frontCamera(false);
    const [px, py] = ndc(persp, [0.5, 1.3, -2]);
    const t = Math.tan(persp.fov / 2);
    expect(px).toBeCloseTo(0.5 / (6 * t * 2), 5);
    expect(py).toBeCloseTo(0.3 / (6 * t), 5);
  });

  it('the numpad sides: right looks down −X, top looks down −Y with the front (+Z) at the bottom, Ctrl sides opposite', () => {
    const camera = frontCamera(true);
    camera.viewFrom('right');
    expect(Array.from(camera.eye).map((v) => +v.toFixed(5))).toEqual([4, 1, 0]);
    // Seen from +X, the model's front (+Z) is on the left.
    expect(ndc(camera, [0, 1, 1])[0]).toBeLessThan(0);
    camera.viewFrom('left');
    expect(camera.eye[0]).toBeCloseTo(-4, 5);
    camera.viewFrom('back');
    expect(camera.eye[2]).toBeCloseTo(-4, 5);
    camera.viewFrom('top');
    expect(camera.eye[1]).toBeCloseTo(5, 5);
    const [, front] = ndc(camera, [0, 1, 1]);
    const [right] = ndc(camera, [1, 1, 0]);
    expect(front).toBeLessThan(0); // +Z at the bottom, as Blender's top view has its front (−Y) there
    expect(right).toBeGreaterThan(0);
    for (const v of camera.view) expect(Number.isFinite(v)).toBe(true);
    camera.viewFrom('bottom');
    expect(camera.eye[1]).toBeCloseTo(-3, 5);
  });

  it('the picking ray in orthographic is the view direction, from the world point under the canvas point', () => {
    const camera = frontCamera(true);
    const h = 4 * Math.tan(camera.fov / 2);
    const [w, hgt] = [800, 400];
    const ray = camera.rayAt(600, 100, w, hgt, createRay());
    expect(Array.from(ray.direction).map((v) => +v.toFixed(6) + 0)).toEqual([0, 0, -1]);
    // 600 px of 800 is NDC 0.5, 100 px of 400 is NDC 0.5 up.
    expect(ray.origin[0]).toBeCloseTo(0.5 * h * 2, 5);
    expect(ray.origin[1]).toBeCloseTo(1 + 0.5 * h, 5);
    // Every ray is parallel: another point's ray has the same direction.
    const other = camera.rayAt(10, 390, w, hgt, createRay());
    expect(vec3.dot(other.direction, ray.direction)).toBeCloseTo(1, 9);
    // And a point on the ray projects back onto the canvas point.
    const out = new Float64Array(2);
    const o = ray.origin,
      d = ray.direction;
    expect(projectToCanvas(camera.viewProjection, o[0] + 3 * d[0], o[1] + 3 * d[1], o[2] + 3 * d[2], w, hgt, out)).toBe(
      true,
    );
    expect(out[0]).toBeCloseTo(600, 3);
    expect(out[1]).toBeCloseTo(100, 3);
    // In perspective the ray starts at the eye (hit distances are from the camera).
    camera.orthographic = false;
    camera.update();
    expect(Array.from(camera.rayAt(600, 100, w, hgt, createRay()).origin)).toEqual(Array.from(camera.eye));
  });

  it('world per pixel: constant in orthographic, by depth in perspective', () => {
    const camera = frontCamera(true);
    const h = 4 * Math.tan(camera.fov / 2);
    expect(camera.worldPerPixel(1, 500)).toBeCloseTo((2 * h) / 500, 9);
    expect(camera.worldPerPixel(40, 500)).toBeCloseTo((2 * h) / 500, 9);
    camera.orthographic = false;
    expect(camera.worldPerPixel(8, 500)).toBeCloseTo((2 * 8 * Math.tan(camera.fov / 2)) / 500, 9);
  });

  it('orbits at Blender’s 0.4° per pixel: an 80 px drag turns 32°', () => {
    const camera = frontCamera(false);
    camera.orbit(80, 0);
    expect((-camera.yaw * 180) / Math.PI).toBeCloseTo(32, 6);
    expect(ORBIT_RADIANS_PER_PIXEL).toBeCloseTo(0.00698132, 7); // Blender's view_rotate_sensitivity_turntable
  });

  it('orbiting about a pivot keeps the pivot where it is on screen and the distance to it', () => {
    const camera = frontCamera(false);
    camera.yaw = 0.3;
    camera.pitch = 0.2;
    camera.update();
    const pivot: [number, number, number] = [0.7, 1.4, -0.3];
    const before = ndc(camera, pivot);
    const far = vec3.distance(camera.eye, pivot);
    camera.orbit(60, -25, pivot);
    const after = ndc(camera, pivot);
    expect(after[0]).toBeCloseTo(before[0], 5);
    expect(after[1]).toBeCloseTo(before[1], 5);
    expect(vec3.distance(camera.eye, pivot)).toBeCloseTo(far, 5);
    expect(camera.yaw).toBeCloseTo(0.3 - 60 * ORBIT_RADIANS_PER_PIXEL, 9);
  });
});
