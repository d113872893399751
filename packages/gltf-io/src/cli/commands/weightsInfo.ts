// `rig info --weights`: the weight report (packages/skeleton's weightReport, the same lines the editor's
// Weight report panel lists) as text or JSON counts. Vertex lists stay out: the panel selects them.
import { weightReport, type RigDocument } from '@bonework/skeleton';

export interface WeightsSummary {
  readonly limit: 4 | 8;
  readonly vertices: number;
  readonly bleeding: number;
  readonly overLimit: number;
  readonly unnormalized: number;
  readonly unweighted: number;
  readonly tiny: number;
  readonly idle: readonly string[];
  readonly bones: readonly { bone: string; limb: string | null; weighted: number; bleed: number }[];
}

export function summarizeWeights(document: RigDocument): WeightsSummary {
  const r = weightReport(document);
  return {
    limit: r.limit,
    vertices: r.vertexCount,
    bleeding: r.bleeding.count,
    overLimit: r.overLimit.count,
    unnormalized: r.unnormalized.count,
    unweighted: r.unweighted.count,
    tiny: r.tiny.count,
    idle: r.idle,
    bones: r.bones.map((b) => ({ bone: b.bone, limb: b.limb, weighted: b.weighted.count, bleed: b.bleed.count })),
  };
}

export function formatWeights(s: WeightsSummary): string[] {
  const share = (n: number) => (s.vertices ? ` (${((100 * n) / s.vertices).toFixed(2)} %)` : '');
  const count = (c: number) => `${c} vert${c === 1 ? 'ex' : 'ices'}${share(c)}`;
  const lines = [
    `weights: ${s.vertices} skinned vertices, influence limit ${s.limit}`,
    `  bleed into other limbs: ${count(s.bleeding)}`,
    `  over the limit of ${s.limit}: ${count(s.overLimit)}`,
    `  unnormalized: ${count(s.unnormalized)}`,
    `  unweighted: ${count(s.unweighted)}`,
    `  tiny weights (< 0.01): ${count(s.tiny)}`,
    `  bones that deform nothing: ${s.idle.length ? s.idle.map((b) => JSON.stringify(b)).join(', ') : '-'}`,
    `  bones: ${s.bones.length}`,
  ];
  for (const b of s.bones) {
    const bleed = b.bleed ? `, bleeds into other limbs on ${count(b.bleed)}` : '';
    lines.push(`    ${JSON.stringify(b.bone)} (${b.limb ?? 'no limb'}): ${count(b.weighted)}${bleed}`);
  }
  return lines;
}
