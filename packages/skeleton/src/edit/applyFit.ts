// Add a fitted skeleton (see fit/) to a document: its joints become bones with the template's names, next to the
// bones already there, with the template's IK chains. Rest rotations are identity as the templates have, or with
// `rolls` the bones' rolls (fit/rolls.ts: +Y along each bone, elbows and knees hinging about +X, mirrored).
// One edit, one undo step.
import type { RigDocument } from '../document';
import type { SkeletonFit } from '../fit/fitSkeleton';
import { addBone, createSkeleton } from '../rig/skeleton';
import { templateIkChains } from '../templates';
import { IDENTITY_TRANSFORM, type Quat, type Vec3 } from '../rig/transform';
import { fittedRolls, rotate } from '../fit/rolls';
import { freeNames } from './applyTemplate';
import { withSceneRoot } from './shared';

/** The fit's joints as bones; names already taken get a number (`Hips.001`), as applyTemplate does. */
export function applyFit(doc: RigDocument, fit: SkeletonFit, options: { rolls?: boolean } = {}): RigDocument {
  const renamed = freeNames(
    doc,
    fit.joints.map((j) => j.name),
  );
  const at = new Map(fit.joints.map((j) => [j.name, j.at]));
  const world = options.rolls ? fittedRolls(fit) : null;
  const restOf = (joint: SkeletonFit['joints'][number]) => {
    const p = joint.parent === null ? null : at.get(joint.parent)!;
    const offset: Vec3 = p
      ? [joint.at[0] - p[0], joint.at[1] - p[1], joint.at[2] - p[2]]
      : [joint.at[0], joint.at[1], joint.at[2]];
    if (!world) return { ...IDENTITY_TRANSFORM, translation: offset };
    // In the parent's rotated frame: its inverse rotation applied to the offset and to this bone's rotation.
    const q = world.get(joint.name)!;
    const pq = joint.parent === null ? null : world.get(joint.parent)!;
    const inverse: Quat | null = pq ? [-pq[0], -pq[1], -pq[2], pq[3]] : null;
    return {
      ...IDENTITY_TRANSFORM,
      translation: inverse ? rotate(inverse, offset) : offset,
      rotation: inverse ? multiply(inverse, q) : q,
    };
  };
  let skeleton = doc.skeleton;
  let next = doc;
  for (const joint of fit.joints) {
    const parent = joint.parent === null ? null : renamed.get(joint.parent)!;
    skeleton = addBone(skeleton, { name: renamed.get(joint.name)!, parent, rest: restOf(joint) });
    if (parent === null) next = withSceneRoot(next, renamed.get(joint.name)!);
  }
  const fitted = createSkeleton(fit.joints.map((j) => ({ name: j.name, parent: j.parent, rest: restOf(j) })));
  const ikChains = templateIkChains(fit.kind, fitted, (name) => renamed.get(name)!);
  return { ...next, skeleton, ikChains: [...(doc.ikChains ?? []), ...ikChains] };
}

/** The Hamilton product a·b (b first, then a). */
function multiply(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a,
    [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}
