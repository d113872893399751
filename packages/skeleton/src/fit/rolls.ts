// Bone rolls for a fitted skeleton, as Blender's "Recalculate Roll" sets them: each bone's local +Y points
// along the bone (to its child's joint), and the roll about it is chosen so that the elbows and knees hinge
// about their local +X: a positive turn about X bends them the natural way (the forearm forward, the shin
// back), in the plane the limb already bends in when it does. Every other bone keeps its local +Z as near the
// character's forward as it can (up, for a bone that points forward: feet, toes). The .R bones are the mirror
// images (X_R = -mirror(X_L), Z_R = mirror(Z_L), as Blender's symmetric rolls), so one rotation mirrors.
import { mat3, quat } from 'gl-matrix';
import type { Quat, Vec3 } from '../rig/transform';
import type { SkeletonFit } from './fitSkeleton';

type V = [number, number, number];
const sub = (a: readonly number[], b: readonly number[]): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: readonly number[], b: readonly number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const scale = (a: readonly number[], s: number): V => [a[0] * s, a[1] * s, a[2] * s];
const length = (a: readonly number[]) => Math.hypot(a[0], a[1], a[2]);
const unit = (a: readonly number[]): V => scale(a, 1 / (length(a) || 1));
const cross = (a: readonly number[], b: readonly number[]): V => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
/** `a` without its part along the unit `n`. */
const across = (a: readonly number[], n: readonly number[]): V => sub(a, scale(n, dot(a, n)));

/** The hinge chains (upper, lower, end without side) and which way the end swings when they bend. */
const HINGES: readonly [string, string, string, 'forward' | 'back'][] = [
  ['UpperArm', 'LowerArm', 'Hand', 'forward'],
  ['UpperLeg', 'LowerLeg', 'Foot', 'back'],
  ['FrontUpperLeg', 'FrontLowerLeg', 'FrontFoot', 'back'],
  ['BackUpperLeg', 'BackLowerLeg', 'BackFoot', 'back'],
];

/** Each fitted bone's world rest rotation (unit quaternion), by name. */
export function fittedRolls(fit: SkeletonFit): Map<string, Quat> {
  const at = new Map(fit.joints.map((j) => [j.name, j.at]));
  const children = new Map<string, string[]>();
  for (const j of fit.joints)
    if (j.parent !== null) children.set(j.parent, [...(children.get(j.parent) ?? []), j.name]);
  const forward = fit.frame.z,
    up = fit.frame.y;
  const direction = new Map<string, V>();
  // A bone points to its first child in the template's order (the chain's next bone: Spine before the legs,
  // Neck before the shoulders); a hand with fingers to its middle finger's root; a leaf continues its parent.
  const along = (name: string): V => {
    const known = direction.get(name);
    if (known) return known;
    const kids = children.get(name) ?? [];
    const side = name.slice(-2);
    const next = name.startsWith('Hand.') ? (kids.find((k) => k === `Middle1${side}`) ?? kids[0]) : kids[0];
    const joint = at.get(name)!;
    let d: V | null = next ? sub(at.get(next)!, joint) : null;
    if (!d || length(d) < 1e-9) {
      const parent = fit.joints.find((j) => j.name === name)!.parent;
      d = parent ? along(parent) : [...up];
    }
    const u = unit(d);
    direction.set(name, u);
    return u;
  };
  const rotations = new Map<string, Quat>();
  const frameOf = (y: V, z: readonly number[]): Quat => {
    const zz = unit(across(z, y));
    const x = cross(y, zz);
    // Columns X, Y, Z: the bone's axes in world space.
    const m = mat3.fromValues(x[0], x[1], x[2], y[0], y[1], y[2], zz[0], zz[1], zz[2]);
    const q = quat.fromMat3(quat.create(), m);
    quat.normalize(q, q);
    return [q[0], q[1], q[2], q[3]];
  };
  // Hinges: the limb's own bend plane when it bends, the natural swing otherwise, oriented the natural way.
  const hinge = new Map<string, V>();
  for (const [upper, lower, end, swing] of HINGES)
    for (const side of ['.L', '.R']) {
      const a = at.get(upper + side),
        b = at.get(lower + side),
        c = at.get(end + side);
      if (!a || !b || !c) continue;
      const natural = swing === 'forward' ? [...forward] : scale(forward, -1);
      const upperDir = unit(sub(b, a));
      let flex = across(sub(c, b), upperDir);
      if (length(flex) < 0.05 * length(sub(c, b))) flex = across(natural, upperDir);
      if (dot(flex, natural) < 0) flex = scale(flex, -1);
      hinge.set(upper + side, flex);
      hinge.set(lower + side, flex);
    }
  for (const j of fit.joints) {
    const y = along(j.name);
    const flex = hinge.get(j.name);
    // Z toward the swing (X = Y × Z is then the hinge), else toward forward, or up for a bone along forward.
    const z = flex ?? (Math.abs(dot(y, forward)) > 0.9 ? up : forward);
    rotations.set(j.name, frameOf(y, z));
  }
  return rotations;
}

/** `q` applied to `v`. */
export function rotate(q: Quat, v: readonly number[]): Vec3 {
  const [x, y, z, w] = q;
  const tx = 2 * (y * v[2] - z * v[1]),
    ty = 2 * (z * v[0] - x * v[2]),
    tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}
