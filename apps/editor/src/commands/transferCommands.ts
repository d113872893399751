// Weight transfer in the editor: bring another file's meshes in (unbound, where they stood), and give a mesh
// the weights of a bound one. The algorithm and the document edits are packages/skeleton's (`edits.addMeshes`,
// `edits.transferPlan` → `transferWeights` → `edits.applyBind`), as `rig transfer-weights` runs them.
import { edits, type RigDocument, type SkinWeights, type TransferPlan } from '@bonework/skeleton';
import type { Command } from './command';

const meshName = (rig: RigDocument, instance: number) => rig.meshes[rig.instances[instance]?.mesh]?.name || 'mesh';

/** One undo step: the meshes of `other` (another file) added to the document, unbound. */
export const addMeshesCommand = (other: RigDocument): Command => ({
  label: `Add meshes from "${other.name}"`,
  apply: (s) => ({ ...s, rig: edits.addMeshes(s.rig, other).doc }),
});

/** What the worker solves; refuses (EditError, shown as is) an unbound source or the same mesh twice. */
export const transferPlanOf = (rig: RigDocument, source: number, target: number): TransferPlan =>
  edits.transferPlan(rig, source, target);

export const transferLabel = (rig: RigDocument, source: number, target: number): string =>
  `Transfer weights from "${meshName(rig, source)}" to "${meshName(rig, target)}"`;

/** One undo step that binds the plan's target with the weights the worker transferred. */
export const transferCommand = (plan: TransferPlan, weights: SkinWeights, label: string): Command => ({
  label,
  apply: (s) => ({ ...s, rig: edits.applyBind(s.rig, plan.bind, weights) }),
});
