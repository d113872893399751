// The weight report's one-click fixes as document edits: each changes only the primitives (and within them
// the vertices) the report flags, keeps every other weight array by identity, and returns the document itself
// when there is nothing to fix. Limiting is skin.ts's one rule (limitInfluences), as export uses it.
import type { RigDocument } from '../document';
import type { Primitive, SkinWeights } from '../mesh/mesh.types';
import { limitInfluences, normalizeWeights, pruneWeights } from '../skin/skin';
import { limbsOfJoints } from '../weights/bleed';
import {
  DEFAULT_CLEAN_THRESHOLD,
  foreignJointsOf,
  weightReport,
  type SkinnedPart,
  type VertexSet,
  type WeightReportOptions,
} from '../weights/report';
import { EditError } from './editError';
import { influenceLimitOf } from './influenceLimit';

export type WeightFix =
  /** Zero the foreign limbs' weights on bleeding vertices (only `bone`'s limb where it bleeds, when given) and renormalize. */
  | { readonly kind: 'remove-bleed'; readonly bone?: string }
  /** Keep the document's limit of largest influences, renormalized. */
  | { readonly kind: 'limit' }
  /** Scale every weighted vertex to sum 1. */
  | { readonly kind: 'normalize' }
  /** Drop influences below `threshold` (default 0.01), never a vertex's largest, and renormalize. */
  | { readonly kind: 'clean'; readonly threshold?: number };

/** A label for undo and buttons. */
export function weightFixLabel(fix: WeightFix): string {
  switch (fix.kind) {
    case 'remove-bleed':
      return fix.bone ? `Remove bleed of "${fix.bone}"` : 'Remove bleed';
    case 'limit':
      return 'Limit influences';
    case 'normalize':
      return 'Normalize weights';
    case 'clean':
      return `Clean weights below ${fix.threshold ?? DEFAULT_CLEAN_THRESHOLD}`;
  }
}

export function fixWeights(doc: RigDocument, fix: WeightFix, options: WeightReportOptions = {}): RigDocument {
  const threshold = options.bleedThreshold ?? 0.05;
  if (fix.kind === 'remove-bleed' && fix.bone !== undefined && !doc.skins.some((s) => s.joints.includes(fix.bone!)))
    throw new EditError('bad-weight-fix', `remove bleed: no skin has a bone named "${fix.bone}"`);
  const clean = fix.kind === 'clean' ? (fix.threshold ?? DEFAULT_CLEAN_THRESHOLD) : DEFAULT_CLEAN_THRESHOLD;
  if (!(clean >= 0 && clean < 1)) throw new EditError('bad-weight-fix', `clean: threshold ${clean} is not in 0..1`);

  const report = weightReport(doc, { ...options, cleanThreshold: clean });
  const flagged: Record<WeightFix['kind'], VertexSet> = {
    'remove-bleed': report.bleeding,
    limit: report.overLimit,
    normalize: report.unnormalized,
    clean: report.tiny,
  };
  const limit = influenceLimitOf(doc);
  const todo = flagged[fix.kind].parts;
  if (todo.length === 0) return doc;

  const meshes = doc.meshes.slice();
  for (const part of todo) {
    const mesh = meshes[part.mesh];
    const prim = mesh.primitives[part.primitive];
    const skin = prim.skin!;
    let next: SkinWeights;
    if (fix.kind === 'remove-bleed') next = removeBleed(doc, part, skin, part.vertices, threshold, fix.bone);
    else if (fix.kind === 'limit') next = limitInfluences(skin, Math.min(limit, skin.influences));
    else if (fix.kind === 'normalize') next = normalizeWeights(skin);
    else next = pruneWeights(skin, clean);
    const primitives = mesh.primitives.map((p, i): Primitive => (i === part.primitive ? { ...p, skin: next } : p));
    meshes[part.mesh] = { ...mesh, primitives };
  }
  return { ...doc, meshes };
}

/** The skin with, on each bleeding vertex, its foreign joints (bleed.ts's, or only `bone`) zeroed and the rest renormalized. */
function removeBleed(
  doc: RigDocument,
  part: SkinnedPart,
  skin: SkinWeights,
  vertices: Uint32Array,
  threshold: number,
  bone: string | undefined,
): SkinWeights {
  const joints = doc.skins[doc.instances[part.instance].skin].joints;
  const limbs = limbsOfJoints(doc.skeleton, joints);
  const only = bone === undefined ? -1 : joints.indexOf(bone);
  const out = { influences: skin.influences, joints: skin.joints.slice(), weights: skin.weights.slice() };
  const k = skin.influences;
  for (const v of vertices) {
    if (only >= 0 && !foreignJointsOf(skin, v, limbs, threshold).includes(only)) continue;
    // Every weight of the foreign limbs goes, not only those above the threshold: renormalizing would lift a
    // small one above it, and the vertex would bleed again.
    const all = foreignJointsOf(skin, v, limbs, 0);
    const foreign = only < 0 ? all : all.filter((j) => limbs[j] === limbs[only]);
    let sum = 0;
    for (let s = k * v; s < k * v + k; s++) {
      if (foreign.includes(out.joints[s])) {
        out.weights[s] = 0;
        out.joints[s] = 0;
      }
      sum += out.weights[s];
    }
    // The vertex's own limb is never foreign, so its strongest weight is left and the sum is > 0.
    if (sum > 0) for (let s = k * v; s < k * v + k; s++) out.weights[s] /= sum;
  }
  return out;
}
