// Pose values relative to the rest pose, as Blender shows them: local = rest · delta, the delta a TRS in the
// bone's own rest frame. At rest every bone's delta is the identity (location 0, rotation 0, scale 1) whatever
// its rest rotation, and the same delta bends every bone the same way about its own frame. The document keeps
// absolute local TRS (what glTF stores); only what the user reads and types is relative.
//
// Rotation and translation compose exactly as the matrices rest · delta; the scale multiplies per axis, which is
// exactly rest · delta when the rest scale is uniform (a non-uniform rest scale under a turned delta is not a TRS).
import { quat, vec3 } from 'gl-matrix';
import type { Quat, Transform, Vec3 } from '../rig/transform';

const multiplyQuat = (a: Quat, b: Quat): Quat => quat.multiply([0, 0, 0, 1], a, b) as Quat;
const conjugate = (q: Quat): Quat => [-q[0], -q[1], -q[2], q[3]];
const rotateVec3 = (q: Quat, v: Vec3): Vec3 => vec3.transformQuat([0, 0, 0], v, q) as Vec3;

/** Unit length, w ≥ 0 (q and −q are the same rotation; one sign keeps what is shown steady). */
function canonical(q: Quat): Quat {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(n > 0)) return [0, 0, 0, 1];
  const k = q[3] < 0 ? -1 / n : 1 / n;
  return [q[0] * k, q[1] * k, q[2] * k, q[3] * k];
}

/** A rest scale of 0 on an axis cannot be divided by: that axis reads as not moved. */
const divide = (a: number, b: number, otherwise: number) => (b === 0 ? otherwise : a / b);

/** The pose of a bone relative to its rest: the delta with local = rest · delta. */
export function relativePose(rest: Transform, local: Transform): Transform {
  const inverse = conjugate(canonical(rest.rotation));
  const offset = rotateVec3(inverse, [
    local.translation[0] - rest.translation[0],
    local.translation[1] - rest.translation[1],
    local.translation[2] - rest.translation[2],
  ]);
  return {
    translation: offset.map((v, i) => divide(v, rest.scale[i], 0)) as Vec3,
    rotation: canonical(multiplyQuat(inverse, local.rotation)),
    scale: local.scale.map((v, i) => divide(v, rest.scale[i], 1)) as Vec3,
  };
}

/** The absolute local pose of a bone from its pose relative to rest: rest · delta. */
export function absolutePose(rest: Transform, delta: Transform): Transform {
  const turn = canonical(rest.rotation);
  const offset = rotateVec3(turn, delta.translation.map((v, i) => v * rest.scale[i]) as Vec3);
  const rotation = multiplyQuat(turn, canonical(delta.rotation));
  return {
    translation: rest.translation.map((v, i) => v + offset[i]) as Vec3,
    rotation,
    scale: rest.scale.map((v, i) => v * delta.scale[i]) as Vec3,
  };
}
