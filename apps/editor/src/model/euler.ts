// Euler angles for people, quaternions for the document. The order is Blender's default "XYZ":
// rotate about X first, then Y, then Z (R = Rz · Ry · Rx), in degrees.
import type { Quat, Vec3 } from '@bonework/skeleton';

const DEG = 180 / Math.PI;

export function quatToEulerDegrees([x, y, z, w]: Quat): Vec3 {
  const r00 = 1 - 2 * (y * y + z * z);
  const r10 = 2 * (x * y + w * z);
  const r20 = 2 * (x * z - w * y);
  const r21 = 2 * (y * z + w * x);
  const r22 = 1 - 2 * (x * x + y * y);
  const sy = Math.max(-1, Math.min(1, -r20));
  if (Math.abs(sy) > 0.999999) {
    // Gimbal lock: X and Z turn about the same axis; put it all into Z.
    const r01 = 2 * (x * y - w * z);
    const r11 = 1 - 2 * (x * x + z * z);
    return [0, Math.asin(sy) * DEG, Math.atan2(-r01, r11) * DEG];
  }
  return [Math.atan2(r21, r22) * DEG, Math.asin(sy) * DEG, Math.atan2(r10, r00) * DEG];
}

export function eulerDegreesToQuat([ex, ey, ez]: Vec3): Quat {
  const [hx, hy, hz] = [ex / DEG / 2, ey / DEG / 2, ez / DEG / 2];
  const [cx, sx, cy, sy, cz, sz] = [Math.cos(hx), Math.sin(hx), Math.cos(hy), Math.sin(hy), Math.cos(hz), Math.sin(hz)];
  // q = qz · qy · qx
  return [
    sx * cy * cz - cx * sy * sz,
    cx * sy * cz + sx * cy * sz,
    cx * cy * sz - sx * sy * cz,
    cx * cy * cz + sx * sy * sz,
  ];
}
