// Add a fitted skeleton (see fit/) to a document: its joints become bones with the template's names, every
// rest rotation identity as the templates have, next to the bones already there, with the template's IK chains.
// One edit, one undo step.
import type { RigDocument } from '../document';
import type { SkeletonFit } from '../fit/fitSkeleton';
import { addBone, createSkeleton } from '../rig/skeleton';
import { templateIkChains } from '../templates';
import { IDENTITY_TRANSFORM, type Vec3 } from '../rig/transform';
import { freeNames } from './applyTemplate';
import { withSceneRoot } from './shared';

/** The fit's joints as bones; names already taken get a number (`Hips.001`), as applyTemplate does. */
export function applyFit(doc: RigDocument, fit: SkeletonFit): RigDocument {
  const renamed = freeNames(
    doc,
    fit.joints.map((j) => j.name),
  );
  const at = new Map(fit.joints.map((j) => [j.name, j.at]));
  const restOf = (joint: SkeletonFit['joints'][number]) => {
    const p = joint.parent === null ? null : at.get(joint.parent)!;
    const translation: Vec3 = p
      ? [joint.at[0] - p[0], joint.at[1] - p[1], joint.at[2] - p[2]]
      : [joint.at[0], joint.at[1], joint.at[2]];
    return { ...IDENTITY_TRANSFORM, translation };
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
