// Recomputing the weights of every skinned mesh of a document from its skeleton alone (`rig autoweights`).
// The bind itself is packages/skeleton's pipeline (`edits.bindTarget` in `reweight` mode → `edits.bindWeights` →
// `edits.applyBind`), the one the editor's Bind runs.
import { edits, type AutomaticWeightsOptions, type RigDocument } from '@bonework/skeleton';

export type AutoWeightsMethod = 'heat' | 'nearest';

export interface AutoWeightsOptions {
  /** Bone heat (default) or every vertex to its nearest bone. */
  readonly method?: AutoWeightsMethod;
  /** Passed on to the bone-heat bind of each mesh. */
  readonly heat?: Omit<AutomaticWeightsOptions, 'onProgress'>;
}

/** What was done to one mesh. */
export interface MeshBindReport {
  readonly mesh: string;
  readonly skin: string;
  readonly vertices: number;
  /** Skin joints that received weights. */
  readonly deforming: number;
  /** Skin joints left without weight (helper joints that only place the rig: see `edits.deformingJoints`). */
  readonly nonDeforming: readonly string[];
  readonly ms: number;
}

export interface AutoWeightsResult {
  readonly document: RigDocument;
  readonly meshes: readonly MeshBindReport[];
  /** Meshes that could not be rebound as asked, one line each (e.g. a mesh shared by two skins). */
  readonly warnings: readonly string[];
}

/**
 * The document with the weights of every skinned mesh recomputed from its skin's joints at bind time,
 * ignoring the weights it had. Everything else is kept as is: bones, instances, skins and their joint order,
 * meshes, primitives, vertex order and positions; only each primitive's `skin` is replaced (4 influences).
 * All primitives of a mesh are bound together, as one surface. A mesh instanced with several skins is
 * bound for the first (with a warning).
 */
export function recomputeSkinWeights(document: RigDocument, options: AutoWeightsOptions = {}): AutoWeightsResult {
  const method = options.method ?? 'heat';
  const skinOfMesh = new Map<number, number>();
  const warnings: string[] = [];
  const sharedMeshes = new Set<number>();
  for (const instance of document.instances) {
    if (instance.skin < 0) continue;
    const first = skinOfMesh.get(instance.mesh);
    if (first === undefined) skinOfMesh.set(instance.mesh, instance.skin);
    else if (first !== instance.skin && !sharedMeshes.has(instance.mesh)) {
      sharedMeshes.add(instance.mesh); // one warning per mesh, however many instances share it
      warnings.push(
        `mesh "${document.meshes[instance.mesh].name}" is skinned by several skins; weights follow skin "${document.skins[first].name}"`,
      );
    }
  }

  const reports: MeshBindReport[] = [];
  let bound = document;
  for (const [m, mesh] of document.meshes.entries()) {
    const skinIndex = skinOfMesh.get(m);
    if (skinIndex === undefined || mesh.primitives.every((p) => p.vertexCount === 0)) continue;
    const skin = document.skins[skinIndex];
    const instance = document.instances.findIndex((inst) => inst.mesh === m && inst.skin === skinIndex);
    const t0 = performance.now();
    const target = edits.bindTarget(document, instance, 'reweight');
    const weights = edits.bindWeights(target, method === 'heat' ? 'automatic' : 'nearest', options.heat);
    bound = edits.applyBind(bound, target, weights);
    const deforming = new Set(target.segmentJoint);
    reports.push({
      mesh: mesh.name,
      skin: skin.name,
      vertices: mesh.primitives.reduce((sum, p) => sum + p.vertexCount, 0),
      deforming: deforming.size,
      nonDeforming: skin.joints.filter((_, j) => !deforming.has(j)),
      ms: performance.now() - t0,
    });
  }
  return { document: bound, meshes: reports, warnings };
}
