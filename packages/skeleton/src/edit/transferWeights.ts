// Weight transfer as a document edit: the target mesh takes the source mesh's weights (weights/transfer.ts)
// and is bound to the source's joints. Planned on the document (plain data, so the editor can send it to a
// worker), solved, then applied through the bind's applyBind: one way to put weights into a document.
import type { RigDocument } from '../document';
import type { SkinWeights } from '../mesh/mesh.types';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import {
  transferWeights as transferSkinWeights,
  type TransferOptions,
  type TransferSource,
  type TransferSurface,
} from '../weights/transfer';
import { applyBind } from './bind';
import { mergePrimitives, placeByNode, type BindTarget } from './bindTarget';
import { EditError } from './editError';
import { influenceLimitOf } from './influenceLimit';
import { restShape } from './restShape';

/** What a transfer works on, in world space at the rest pose; plain data and typed arrays only. */
export interface TransferPlan {
  readonly source: TransferSource;
  readonly target: TransferSurface;
  /** Where the weights go: the target instance, bound at rest over the source skin's joints. */
  readonly bind: BindTarget;
}

/**
 * Checks the pair and gathers it: the source as its skin deforms it at rest, the target where its node puts
 * it (as a bind sees it; a target bound to another skin is rebound). Refuses (EditError) an unknown instance,
 * a source without a skin, the same mesh twice.
 */
export function transferPlan(doc: RigDocument, source: number, target: number): TransferPlan {
  const from = doc.instances[source],
    to = doc.instances[target];
  if (!from) throw new EditError('unknown-mesh', `there is no mesh instance ${source} to take weights from`);
  if (!to) throw new EditError('unknown-mesh', `there is no mesh instance ${target} to give weights to`);
  const fromMesh = doc.meshes[from.mesh],
    toMesh = doc.meshes[to.mesh];
  if (source === target || from.mesh === to.mesh)
    throw new EditError('same-mesh', `mesh "${fromMesh.name}" cannot take weights from itself: choose another target`);
  if (from.skin < 0)
    throw new EditError('not-bound', `mesh "${fromMesh.name}" has no skin to take weights from: bind it first`);
  if (toMesh.primitives.length === 0) throw new EditError('no-mesh', `mesh "${toMesh.name}" has no geometry`);

  // The source: the primitives that carry weights, as the rest pose deforms them.
  const shaped = restShape(doc, source);
  const weighted = shaped.filter((p) => p.skin !== null);
  if (weighted.length === 0)
    throw new EditError('not-bound', `mesh "${fromMesh.name}" has no weights to take: bind it first`);
  const merged = mergePrimitives(weighted);
  const inf = weighted.some((p) => p.skin!.influences === 8) ? 8 : 4;
  const count = merged.positions.length / 3;
  const weights: SkinWeights = {
    influences: inf,
    joints: new Uint16Array(inf * count),
    weights: new Float32Array(inf * count),
  };
  weighted.forEach((p, k) => {
    const skin = p.skin!;
    for (let v = 0; v < p.vertexCount; v++)
      for (let s = 0; s < skin.influences; s++) {
        weights.joints[inf * (merged.firstVertex[k] + v) + s] = skin.joints[skin.influences * v + s];
        weights.weights[inf * (merged.firstVertex[k] + v) + s] = skin.weights[skin.influences * v + s];
      }
  });

  // The target where its node puts it, as applyBind binds it (IBM_j = B_j⁻¹·N).
  const placed = mergePrimitives(toMesh.primitives);
  placeByNode(placed.positions, doc, to.node, restWorldMatrices(doc.skeleton));
  const skin = doc.skins[from.skin];
  const joints = [...skin.joints];
  return {
    source: { positions: merged.positions, indices: merged.indices, weights },
    target: { positions: placed.positions, indices: placed.indices },
    bind: {
      mode: 'bind',
      instance: target,
      joints,
      input: { positions: placed.positions, indices: placed.indices, bones: [] },
      segmentJoint: [],
      firstVertex: placed.firstVertex,
      rootJoint: rootJoint(doc, joints, skin.skeletonRoot),
      influences: influenceLimitOf(doc),
    },
  };
}

/** The transfer in one call (the CLI, tests): the target mesh weighted from the source and bound to its joints. */
export function transferWeights(
  doc: RigDocument,
  source: number,
  target: number,
  options: TransferOptions = {},
): RigDocument {
  const plan = transferPlan(doc, source, target);
  const given = { influences: plan.bind.influences, ...options };
  return applyBind(doc, plan.bind, transferSkinWeights(plan.source, plan.target, given).weights);
}

/** The source skin's named root when it is a joint, else the first joint with no joint above it. */
function rootJoint(doc: RigDocument, joints: readonly string[], named: string | null): number {
  const named_ = named === null ? -1 : joints.indexOf(named);
  if (named_ >= 0) return named_;
  const isJoint = new Set(joints.map((name) => boneIndex(doc.skeleton, name)));
  const bones = doc.skeleton.bones;
  const found = joints.findIndex((name) => {
    for (let b = bones[boneIndex(doc.skeleton, name)]?.parent ?? -1; b >= 0; b = bones[b].parent)
      if (isJoint.has(b)) return false;
    return true;
  });
  return Math.max(found, 0);
}
