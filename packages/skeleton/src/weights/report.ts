// The weight report (issue 19 §3): what is wrong with a document's skin weights, bone by bone and vertex by
// vertex, so that the editor's panel and `rig info --weights` list the same lines and each line can select its
// vertices and offer its fix (edit/weightFixes.ts). Bleed is bleed.ts's measure; nothing here redefines it.
import type { RigDocument } from '../document';
import { influenceLimitOf } from '../edit/influenceLimit';
import type { SkinWeights } from '../mesh/mesh.types';
import { limbsOfJoints, measureBleed, type Limb } from './bleed';

export interface WeightReportOptions {
  /** A foreign influence above this is bleed (default 0.05, bleed.ts's rule). */
  readonly bleedThreshold?: number;
  /**
   * A vertex whose weights sum further than this from 1 is unnormalized (default 1e-3: float32 rounding of
   * eight weights stays near 1e-6, so anything this far off is a real error, and it moves the vertex).
   */
  readonly sumTolerance?: number;
  /** Influences below this that are not a vertex's largest are tiny: what Clean drops (default 0.01). */
  readonly cleanThreshold?: number;
}

/** One skinned primitive of the document: the instance whose skin names its joints. */
export interface SkinnedPart {
  readonly instance: number;
  readonly mesh: number;
  readonly primitive: number;
}

/** Vertices of the document, per skinned primitive (only primitives with at least one are listed). */
export interface VertexSet {
  readonly parts: readonly (SkinnedPart & { readonly vertices: Uint32Array })[];
  /** Total vertices over the parts. */
  readonly count: number;
}

export interface BoneWeightLine {
  readonly bone: string;
  /** The bone's limb (bleed.ts), or null for a bone of no limb (an armature root). */
  readonly limb: Limb | null;
  /** Vertices this bone moves (weight > 0). */
  readonly weighted: VertexSet;
  /** Vertices on which this bone is a foreign influence above the bleed threshold (another limb's). */
  readonly bleed: VertexSet;
}

export interface WeightReport {
  readonly limit: 4 | 8;
  /** Vertices of the skinned primitives (each mesh primitive once). */
  readonly vertexCount: number;
  /** Every bone some skin lists, in skeleton order. */
  readonly bones: readonly BoneWeightLine[];
  /** Vertices with bleed from any bone. */
  readonly bleeding: VertexSet;
  /** Vertices with more influences (weights > 0) than the document's limit. */
  readonly overLimit: VertexSet;
  /** Vertices with weight whose sum is not 1. */
  readonly unnormalized: VertexSet;
  /** Vertices with no weight at all: nothing moves them. */
  readonly unweighted: VertexSet;
  /** Vertices with a tiny influence beside a larger one. */
  readonly tiny: VertexSet;
  /** Bones some skin lists that no vertex is weighted to. */
  readonly idle: readonly string[];
}

export const DEFAULT_CLEAN_THRESHOLD = 0.01;

/** Each skinned mesh primitive once, with the first instance that skins it (as painting picks it). */
export function skinnedParts(doc: RigDocument): SkinnedPart[] {
  const seen = new Set<string>();
  const parts: SkinnedPart[] = [];
  doc.instances.forEach((inst, instance) => {
    if (inst.skin < 0 || !doc.skins[inst.skin]) return;
    doc.meshes[inst.mesh]?.primitives.forEach((p, primitive) => {
      const key = `${inst.mesh}/${primitive}`;
      if (!p.skin || seen.has(key)) return;
      seen.add(key);
      parts.push({ instance, mesh: inst.mesh, primitive });
    });
  });
  return parts;
}

/** Which joints of one vertex bleed: bleed.ts's measure of the vertex alone (its perJoint counts are 0 or 1). */
export function foreignJointsOf(
  w: SkinWeights,
  v: number,
  limbs: readonly (Limb | null)[],
  threshold: number,
): number[] {
  const k = w.influences;
  const one: SkinWeights = {
    influences: w.influences,
    joints: w.joints.subarray(k * v, k * v + k),
    weights: w.weights.subarray(k * v, k * v + k),
  };
  const { perJoint } = measureBleed(one, limbs, { threshold });
  const out: number[] = [];
  perJoint.forEach((c, j) => c > 0 && out.push(j));
  return out;
}

class VertexSetBuilder {
  private readonly parts: (SkinnedPart & { vertices: number[] })[] = [];
  add(part: SkinnedPart, v: number): void {
    let last = this.parts[this.parts.length - 1];
    if (last?.mesh !== part.mesh || last.primitive !== part.primitive) {
      last = { ...part, vertices: [] };
      this.parts.push(last);
    }
    // A joint listed twice on a vertex still counts the vertex once.
    if (last.vertices[last.vertices.length - 1] !== v) last.vertices.push(v);
  }
  build(): VertexSet {
    const parts = this.parts.map(({ vertices, ...part }) => ({ ...part, vertices: Uint32Array.from(vertices) }));
    return { parts, count: parts.reduce((n, p) => n + p.vertices.length, 0) };
  }
}

export function weightReport(doc: RigDocument, options: WeightReportOptions = {}): WeightReport {
  const limit = influenceLimitOf(doc);
  const threshold = options.bleedThreshold ?? 0.05;
  const tolerance = options.sumTolerance ?? 1e-3;
  const clean = options.cleanThreshold ?? DEFAULT_CLEAN_THRESHOLD;
  const names = [...new Set(doc.skins.flatMap((s) => s.joints))];
  const weighted = new Map(names.map((n) => [n, new VertexSetBuilder()]));
  const bleed = new Map(names.map((n) => [n, new VertexSetBuilder()]));
  const [bleeding, overLimit, unnormalized, unweighted, tiny] = Array.from({ length: 5 }, () => new VertexSetBuilder());
  let vertexCount = 0;

  // Limbs come from the skeleton's roles (names, else shape): found once per skin, not per primitive.
  const limbsOfSkin = new Map<number, (Limb | null)[]>();
  for (const part of skinnedParts(doc)) {
    const w = doc.meshes[part.mesh].primitives[part.primitive].skin!;
    const skinIndex = doc.instances[part.instance].skin;
    const joints = doc.skins[skinIndex].joints;
    let limbs = limbsOfSkin.get(skinIndex);
    if (!limbs) limbsOfSkin.set(skinIndex, (limbs = limbsOfJoints(doc.skeleton, joints)));
    const k = w.influences;
    const n = w.weights.length / k;
    vertexCount += n;
    for (let v = 0; v < n; v++) {
      let sum = 0,
        count = 0,
        largest = 0;
      for (let s = k * v; s < k * v + k; s++) {
        const x = w.weights[s];
        if (!(x > 0)) continue;
        sum += x;
        count++;
        largest = Math.max(largest, x);
        weighted.get(joints[w.joints[s]])?.add(part, v);
      }
      if (count === 0) unweighted.add(part, v);
      else if (Math.abs(sum - 1) > tolerance) unnormalized.add(part, v);
      if (count > limit) overLimit.add(part, v);
      for (let s = k * v; s < k * v + k; s++) {
        const x = w.weights[s];
        if (x > 0 && x < clean && x < largest) {
          tiny.add(part, v);
          break;
        }
      }
    }
    const { bleeding: vertices } = measureBleed(w, limbs, { threshold });
    for (const v of vertices) {
      bleeding.add(part, v);
      for (const j of foreignJointsOf(w, v, limbs, threshold)) bleed.get(joints[j])?.add(part, v);
    }
  }

  const order = new Map(doc.skeleton.bones.map((b, i) => [b.name, i]));
  const sorted = names.slice().sort((a, b) => (order.get(a) ?? Infinity) - (order.get(b) ?? Infinity));
  const limbs = limbsOfJoints(doc.skeleton, sorted);
  const bones = sorted.map((bone, i) => ({
    bone,
    limb: limbs[i],
    weighted: weighted.get(bone)!.build(),
    bleed: bleed.get(bone)!.build(),
  }));
  return {
    limit,
    vertexCount,
    bones,
    bleeding: bleeding.build(),
    overLimit: overLimit.build(),
    unnormalized: unnormalized.build(),
    unweighted: unweighted.build(),
    tiny: tiny.build(),
    idle: bones.filter((b) => b.weighted.count === 0).map((b) => b.bone),
  };
}
