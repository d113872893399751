// Rays through canvas points, from the camera's inverse view-projection.

export interface Ray {
  readonly origin: Float64Array;
  /** Unit length. */
  readonly direction: Float64Array;
}

export function createRay(): Ray {
  return { origin: new Float64Array(3), direction: new Float64Array(3) };
}

function unproject(m: ArrayLike<number>, x: number, y: number, z: number, out: Float64Array, o: number): void {
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  out[o] = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
  out[o + 1] = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
  out[o + 2] = (m[2] * x + m[6] * y + m[10] * z + m[14]) / w;
}

const scratch = new Float64Array(6);

/**
 * The ray under canvas point (x, y) (CSS pixels, origin top-left, canvas `width` × `height` CSS pixels):
 * from the near plane towards the far plane. For a perspective camera the origin is on the near plane,
 * so distances along it are measured from there; callers wanting eye distances add the eye offset.
 */
export function rayFromCanvas(
  inverseViewProjection: ArrayLike<number>,
  x: number,
  y: number,
  width: number,
  height: number,
  out: Ray,
): Ray {
  const nx = (2 * x) / width - 1;
  const ny = 1 - (2 * y) / height;
  unproject(inverseViewProjection, nx, ny, -1, scratch, 0);
  unproject(inverseViewProjection, nx, ny, 1, scratch, 3);
  const dx = scratch[3] - scratch[0],
    dy = scratch[4] - scratch[1],
    dz = scratch[5] - scratch[2];
  const len = Math.hypot(dx, dy, dz);
  out.origin[0] = scratch[0];
  out.origin[1] = scratch[1];
  out.origin[2] = scratch[2];
  out.direction[0] = dx / len;
  out.direction[1] = dy / len;
  out.direction[2] = dz / len;
  return out;
}

/** Screen position (CSS pixels) of a world point, or null behind the camera. Writes [x, y] into out. */
export function projectToCanvas(
  viewProjection: ArrayLike<number>,
  x: number,
  y: number,
  z: number,
  width: number,
  height: number,
  out: Float64Array,
): boolean {
  const m = viewProjection;
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  if (w <= 1e-9) return false;
  out[0] = ((m[0] * x + m[4] * y + m[8] * z + m[12]) / w + 1) * 0.5 * width;
  out[1] = (1 - (m[1] * x + m[5] * y + m[9] * z + m[13]) / w) * 0.5 * height;
  return true;
}

/** Distance from point p to the segment a–b in 2D. */
export function distanceToSegment2d(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const ex = bx - ax,
    ey = by - ay;
  const len2 = ex * ex + ey * ey;
  const s = len2 > 0 ? Math.min(1, Math.max(0, ((px - ax) * ex + (py - ay) * ey) / len2)) : 0;
  return Math.hypot(px - (ax + s * ex), py - (ay + s * ey));
}
