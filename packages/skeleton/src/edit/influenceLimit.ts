// The document's influence limit (4 or 8 per vertex): the one setting the bind, painting, the weight report
// and export read, so that a choice of 8 survives every step and a choice of 4 is never exceeded by an edit.
import type { RigDocument } from '../document';
import type { SkinWeights } from '../mesh/mesh.types';
import { EditError } from './editError';

export type InfluenceLimit = 4 | 8;

/** The document's limit: 4 unless it says 8. */
export function influenceLimitOf(doc: RigDocument): InfluenceLimit {
  return doc.influenceLimit === 8 ? 8 : 4;
}

/**
 * The document with the limit set. Weights are not touched: a skin with more influences than a new limit of 4
 * shows in the weight report (over the limit) and is limited by its fix or by export.
 */
export function setInfluenceLimit(doc: RigDocument, limit: number): RigDocument {
  if (limit !== 4 && limit !== 8)
    throw new EditError('bad-influence-limit', `influence limit ${limit}: expected 4 or 8`);
  if (influenceLimitOf(doc) === limit) return doc;
  return { ...doc, influenceLimit: limit };
}

/** The limit a document read from a file gets: 8 when any primitive carries a second set of 8, else 4. */
export function influenceLimitOfMeshes(doc: RigDocument): InfluenceLimit {
  return doc.meshes.some((m) => m.primitives.some((p) => p.skin?.influences === 8)) ? 8 : 4;
}

/** `w` with 8 slots per vertex (the extra four empty), so that painting under a limit of 8 has room. */
export function widenWeights(w: SkinWeights, influences: InfluenceLimit): SkinWeights {
  if (w.influences >= influences) return w;
  const n = w.weights.length / w.influences;
  const joints = new Uint16Array(n * influences);
  const weights = new Float32Array(n * influences);
  for (let v = 0; v < n; v++) {
    joints.set(w.joints.subarray(v * w.influences, (v + 1) * w.influences), v * influences);
    weights.set(w.weights.subarray(v * w.influences, (v + 1) * w.influences), v * influences);
  }
  return { influences, joints, weights };
}
