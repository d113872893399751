// Several meshes bound as one (issue 19): a jacket, eyes or hair that are meshes of their own bind with the body
// under them, in one solid and one set of heat and distances, not each alone. Alone, a jacket shell has no
// solid of its own (the voxel bind sees a thin sheet), and its sleeves are as near the torso's bones as the
// arm's; with the body, the distances run through the body's solid and the shell follows the surface it lies on.
import type { RigDocument } from '../document';
import type { SkinWeights } from '../mesh/mesh.types';
import { restWorldMatrices } from '../rig/skeleton';
import { boneSegmentsFromSkeleton } from '../weights/segments';
import { bindJoints, bindTarget, jointParents, restJointWorld, type BindTarget } from './bindTarget';
import { EditError } from './editError';

/** One bind over several instances: `target` is their merged input, `members` what each one gets back. */
export interface BindGroup {
  /** Every member's vertices in one input (world space), one bone segment per joint, leaves fitted to all. */
  readonly target: BindTarget;
  /** Each instance's own target, over the same joints (what applyBind takes, with its slice of the weights). */
  readonly members: readonly BindTarget[];
  /** Where each member's vertices start in `target.input`. */
  readonly firstVertex: readonly number[];
}

/**
 * The instances (`bind` mode, world space) as one bind over the union of their joints, in the order
 * bindJoints gives them (the first instance's skin joints, then the others', then the bones no skin lists).
 */
export function bindGroup(doc: RigDocument, instances: readonly number[]): BindGroup {
  if (instances.length === 0) throw new EditError('no-mesh', 'There is no mesh to bind');
  const joints = [...new Set(instances.flatMap((i) => (doc.instances[i] ? bindJoints(doc, i) : [])))];
  const members = instances.map((i) => bindTarget(doc, i, 'bind', joints));
  const first = members[0];
  if (members.length === 1) return { target: first, members, firstVertex: [0] };

  const firstVertex: number[] = [];
  let vertices = 0,
    indexCount = 0;
  for (const m of members) {
    firstVertex.push(vertices);
    vertices += m.input.positions.length / 3;
    indexCount += m.input.indices?.length ?? m.input.positions.length / 3;
  }
  const positions = new Float32Array(3 * vertices);
  const indices = new Uint32Array(indexCount);
  let at = 0;
  members.forEach((m, k) => {
    positions.set(m.input.positions, 3 * firstVertex[k]);
    const own = m.input.indices ?? Uint32Array.from({ length: m.input.positions.length / 3 }, (_, i) => i);
    for (let i = 0; i < own.length; i++) indices[at++] = firstVertex[k] + own[i];
  });
  // The segments again, for all the meshes: a leaf bone's tail is fitted to every mesh it lies in.
  const world = restWorldMatrices(doc.skeleton);
  const bones = boneSegmentsFromSkeleton(restJointWorld(doc, joints, world), jointParents(doc, joints), joints, {
    fitLeavesTo: positions,
  });
  const target: BindTarget = {
    ...first,
    input: { positions, indices, bones },
    firstVertex: members.flatMap((m, k) => m.firstVertex.map((f) => firstVertex[k] + f)),
  };
  return { target, members, firstVertex };
}

/** The group's weights (for `group.target`) cut into each member's. */
export function splitGroupWeights(group: BindGroup, weights: SkinWeights): SkinWeights[] {
  const k = weights.influences;
  return group.members.map((m, i) => {
    const from = group.firstVertex[i];
    const to = from + m.input.positions.length / 3;
    return {
      influences: weights.influences,
      joints: weights.joints.slice(k * from, k * to),
      weights: weights.weights.slice(k * from, k * to),
    };
  });
}

/** The document with every member bound with its part of `weights` (see applyBind). */
export function applyBindGroup(
  doc: RigDocument,
  group: BindGroup,
  weights: SkinWeights,
  apply: (doc: RigDocument, target: BindTarget, weights: SkinWeights) => RigDocument,
): RigDocument {
  const parts = splitGroupWeights(group, weights);
  return group.members.reduce((d, m, i) => apply(d, m, parts[i]), doc);
}
