// Add a template skeleton (humanoid, quadruped, chain) fitted to a box, next to the bones already there,
// with its IK chains.
import type { RigDocument } from '../document';
import type { BoundingBox } from '../mesh/bounds';
import { addBone } from '../rig/skeleton';
import type { Vec3 } from '../rig/transform';
import { templateIkChains, templateSkeleton, type TemplateKind } from '../templates';
import { withSceneRoot } from './shared';

const SIDE = /\.(L|R)$/;

/**
 * The names new bones get beside the document's: each as it is, or numbered when taken (`Hips.001`, `Arm.001.L`:
 * Blender's scheme, the side kept last). Templates and fits add their bones under these.
 */
export function freeNames(doc: RigDocument, names: readonly string[]): Map<string, string> {
  const taken = new Set(doc.skeleton.bones.map((b) => b.name));
  const renamed = new Map<string, string>();
  for (const wanted of names) {
    const side = SIDE.exec(wanted)?.[0] ?? '';
    const stem = wanted.slice(0, wanted.length - side.length);
    const name = taken.has(wanted) ? uniqueBoneName(taken, stem, [side]) + side : wanted;
    taken.add(name);
    renamed.set(wanted, name);
  }
  return renamed;
}

/**
 * A humanoid or chain is scaled to the box's height, a quadruped to its length along Z; centred over the
 * box, standing on its floor. Names already taken get a number (`Hips.001`, `Hand.001.L`, as Blender does).
 */
export function applyTemplate(
  doc: RigDocument,
  kind: TemplateKind,
  bounds: { readonly min: BoundingBox['min'] | Vec3; readonly max: BoundingBox['max'] | Vec3 },
): RigDocument {
  const { min, max } = bounds;
  const origin: Vec3 = [(min[0] + max[0]) / 2, min[1], (min[2] + max[2]) / 2];
  const height = Math.max(1e-6, max[1] - min[1]);
  const template =
    kind === 'quadruped'
      ? templateSkeleton(kind, { length: Math.max(1e-6, max[2] - min[2]), origin })
      : kind === 'chain'
        ? templateSkeleton(kind, { length: height, origin })
        : templateSkeleton(kind, { height, origin });
  const renamed = freeNames(
    doc,
    template.bones.map((b) => b.name),
  );
  let skeleton = doc.skeleton;
  let next = doc;
  for (const bone of template.bones) {
    const parent = bone.parent >= 0 ? renamed.get(template.bones[bone.parent].name)! : null;
    skeleton = addBone(skeleton, { name: renamed.get(bone.name)!, parent, rest: bone.rest });
    if (parent === null) next = withSceneRoot(next, renamed.get(bone.name)!);
  }
  const ikChains = templateIkChains(kind, template, (name) => renamed.get(name)!);
  return { ...next, skeleton, ikChains: [...(doc.ikChains ?? []), ...ikChains] };
}

/** `stem`, `stem.001`, `stem.002`… + suffix, the first whose every suffixed form is free (Blender's scheme). */
export function uniqueBoneName(taken: ReadonlySet<string>, stem: string, suffixes: readonly string[] = ['']): string {
  for (let i = 0; ; i++) {
    const candidate = i === 0 ? stem : `${stem}.${String(i).padStart(3, '0')}`;
    if (suffixes.every((s) => !taken.has(candidate + s))) return candidate;
  }
}
