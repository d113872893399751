// Skeleton templates: a humanoid, a quadruped and a simple chain, as pure functions of their size and
// place. Bones are named by the Blender convention (.L is the character's left, on +X; the figure faces +Z),
// every rest rotation is identity, so a template is edited by moving joints.
import { createSkeleton, type BoneSpec } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import { IDENTITY_TRANSFORM, type Vec3 } from '../rig/transform';
import { humanoidJoints, type HumanoidOptions } from './humanoid';

export type TemplateKind = 'humanoid' | 'quadruped' | 'chain';

export interface TemplateOptions extends HumanoidOptions {
  /** Humanoid: standing height (feet to crown). Default 1.8. */
  readonly height?: number;
  /** Quadruped: body length along Z (tail root to nose); chain: total length along +Y. Default 1. */
  readonly length?: number;
  /** Humanoid and quadruped: the ground point under the centre; chain: its first joint. Default origin. */
  readonly origin?: Vec3;
  /** Chain: number of bones (default 4). */
  readonly bones?: number;
}

/** A joint as a template lists it: its world position in units of the template's size. */
interface Joint {
  readonly name: string;
  readonly parent: string | null;
  readonly at: Vec3;
}

// A quadruped 1 unit long (tail root at z = -0.5, nose at z = +0.5), back at y = 0.55, feet on y = 0.
const QUADRUPED_CENTRE: readonly Joint[] = [
  { name: 'Hips', parent: null, at: [0, 0.55, -0.3] },
  { name: 'Spine', parent: 'Hips', at: [0, 0.56, -0.05] },
  { name: 'Chest', parent: 'Spine', at: [0, 0.56, 0.2] },
  { name: 'Neck', parent: 'Chest', at: [0, 0.62, 0.3] },
  { name: 'Head', parent: 'Neck', at: [0, 0.72, 0.4] },
  { name: 'Tail', parent: 'Hips', at: [0, 0.56, -0.42] },
  { name: 'Tail.001', parent: 'Tail', at: [0, 0.5, -0.55] },
];
const QUADRUPED_LEFT: readonly Joint[] = [
  { name: 'FrontUpperLeg', parent: 'Chest', at: [0.08, 0.48, 0.22] },
  { name: 'FrontLowerLeg', parent: 'FrontUpperLeg', at: [0.08, 0.26, 0.22] },
  { name: 'FrontFoot', parent: 'FrontLowerLeg', at: [0.08, 0.04, 0.22] },
  { name: 'BackUpperLeg', parent: 'Hips', at: [0.08, 0.48, -0.3] },
  { name: 'BackLowerLeg', parent: 'BackUpperLeg', at: [0.08, 0.26, -0.33] },
  { name: 'BackFoot', parent: 'BackLowerLeg', at: [0.08, 0.04, -0.3] },
];

/** Left-side joints and their mirrored right twins (x negated, names and parents suffixed .L/.R). */
function mirrored(centre: readonly Joint[], left: readonly Joint[]): Joint[] {
  const centreNames = new Set(centre.map((j) => j.name));
  const side = (joint: Joint, suffix: '.L' | '.R', sign: number): Joint => ({
    name: joint.name + suffix,
    parent: joint.parent === null || centreNames.has(joint.parent) ? joint.parent : joint.parent + suffix,
    at: [sign * joint.at[0], joint.at[1], joint.at[2]],
  });
  return [...centre, ...left.map((j) => side(j, '.L', 1)), ...left.map((j) => side(j, '.R', -1))];
}

/** Joints (world positions) to a skeleton: each rest translation is the offset from its parent's joint. */
function build(joints: readonly Joint[], scale: number, origin: Vec3): Skeleton {
  const at = new Map(joints.map((j) => [j.name, j.at]));
  const specs: BoneSpec[] = joints.map((j) => {
    const p = j.parent === null ? null : at.get(j.parent)!;
    const translation: Vec3 = p
      ? [scale * (j.at[0] - p[0]), scale * (j.at[1] - p[1]), scale * (j.at[2] - p[2])]
      : [origin[0] + scale * j.at[0], origin[1] + scale * j.at[1], origin[2] + scale * j.at[2]];
    return { name: j.name, parent: j.parent, rest: { ...IDENTITY_TRANSFORM, translation } };
  });
  return createSkeleton(specs);
}

/** A template skeleton of the given size, placed at `origin`. */
export function templateSkeleton(kind: TemplateKind, options: TemplateOptions = {}): Skeleton {
  const origin = options.origin ?? [0, 0, 0];
  switch (kind) {
    case 'humanoid': {
      const joints = humanoidJoints(options);
      const centre = joints.filter((j) => !j.sided);
      return build(
        mirrored(
          centre,
          joints.filter((j) => j.sided),
        ),
        options.height ?? 1.8,
        origin,
      );
    }
    case 'quadruped':
      return build(mirrored(QUADRUPED_CENTRE, QUADRUPED_LEFT), options.length ?? 1, origin);
    case 'chain': {
      const count = Math.max(1, Math.floor(options.bones ?? 4));
      const step = 1 / count;
      const joints: Joint[] = Array.from({ length: count }, (_, i) => ({
        name: i === 0 ? 'Chain' : `Chain.${String(i).padStart(3, '0')}`,
        parent: i === 0 ? null : i === 1 ? 'Chain' : `Chain.${String(i - 1).padStart(3, '0')}`,
        at: [0, i * step, 0],
      }));
      return build(joints, options.length ?? 1, origin);
    }
  }
}

export { templateIkChains } from './ikChains';
export {
  humanoidJoints,
  fingersOf,
  FINGER_NAMES,
  type FingerName,
  type HumanoidOptions,
  type TemplateJoint,
} from './humanoid';
