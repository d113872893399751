// The whole chain for one document, compiled once and reused every frame:
// skeleton layout, skin bindings, one Pose, and per instance the buffers skinning writes into.
import { compileClip, sampleClip, type ClipBinding } from './animation';
import { LayeredSampler, type LayerMode } from './animation/layers';
import type { RigDocument } from './document';
import { SkeletonError } from './errors';
import type { Mesh } from './mesh/mesh.types';
import { Pose } from './pose/pose';
import { compileSkeleton, type SkeletonLayout } from './rig/layout';
import { applyMorphTargets, skinDualQuaternion, skinLinear, transformRigid } from './skin/cpuSkinning';
import { bindSkin, computeSkinMatrices, type SkinBinding } from './skin/skinMatrices';

export type SkinningMethod = 'linear' | 'dualQuaternion';

/** A clip layer of the document (clip by index), as the editor's timeline keeps them. */
export interface RuntimeLayer {
  readonly clip: number;
  readonly mode: LayerMode;
  readonly weight: number;
  readonly mask?: readonly string[] | null;
}

interface PrimitiveCache {
  readonly positionDeltas: readonly (Float32Array | null)[];
  readonly normalDeltas: readonly (Float32Array | null)[];
  /** Morphed base attributes (null when the primitive has no morph targets). */
  readonly morphedPositions: Float32Array | null;
  readonly morphedNormals: Float32Array | null;
}

/** B_j · IBM_j of one skin, for world-space CPU skinning (N · T_j); shared by the instances of the skin. */
interface WorldSkinCache {
  readonly matrices: Float32Array;
  /** pose.version the matrices were computed for (-1: never). */
  version: number;
}

interface InstanceCache {
  readonly node: number;
  readonly binding: SkinBinding | null;
  readonly worldSkin: WorldSkinCache | null;
  /** T_j = N⁻¹ · B_j · IBM_j, what a renderer uploads. */
  readonly skinMatrices: Float32Array;
  readonly primitives: readonly PrimitiveCache[];
}

function morphTargetCount(mesh: Mesh): number {
  return Math.max(mesh.morphWeights.length, ...mesh.primitives.map((p) => p.morphTargets.length));
}

export class RigRuntime {
  readonly layout: SkeletonLayout;
  readonly bindings: readonly SkinBinding[];
  readonly pose: Pose;
  private readonly instances: readonly InstanceCache[];
  /** Compiled on first use, one per document clip. */
  private readonly clipBindings: (ClipBinding | undefined)[];
  /** The layered sampler of the last evaluateLayered, kept while its base and layers stay the same. */
  private layered: { clip: number | null; layers: readonly RuntimeLayer[]; sampler: LayeredSampler } | null = null;

  constructor(readonly doc: RigDocument) {
    this.layout = compileSkeleton(doc.skeleton);
    this.bindings = doc.skins.map((skin) => bindSkin(skin, this.layout));
    const nodes = doc.instances.map((instance) => {
      const node = this.layout.indexOf(instance.node);
      if (node < 0)
        throw new SkeletonError('unknown-bone', `instance node "${instance.node}" is not a bone`, instance.node);
      return node;
    });

    // Morph weights live on the node (as in glTF); an instance's own weights override the mesh defaults.
    const morphTargetCounts = new Map<number, number>();
    const morphDefaults = new Map<number, ArrayLike<number>>();
    doc.instances.forEach((instance, i) => {
      const mesh = doc.meshes[instance.mesh];
      const count = morphTargetCount(mesh);
      if (count === 0) return;
      morphTargetCounts.set(nodes[i], Math.max(count, morphTargetCounts.get(nodes[i]) ?? 0));
      if (!morphDefaults.has(nodes[i])) morphDefaults.set(nodes[i], instance.morphWeights ?? mesh.morphWeights);
    });
    this.pose = new Pose(this.layout, { morphTargetCounts, morphDefaults });
    this.clipBindings = doc.clips.map(() => undefined);
    const worldSkins = this.bindings.map((b): WorldSkinCache => ({
      matrices: new Float32Array(16 * b.joints.length),
      version: -1,
    }));

    this.instances = doc.instances.map((instance, i): InstanceCache => {
      const binding = instance.skin >= 0 ? this.bindings[instance.skin] : null;
      const jointCount = binding ? binding.joints.length : 0;
      return {
        node: nodes[i],
        binding,
        worldSkin: instance.skin >= 0 ? worldSkins[instance.skin] : null,
        skinMatrices: new Float32Array(16 * jointCount),
        primitives: doc.meshes[instance.mesh].primitives.map((p): PrimitiveCache => {
          const morphed = p.morphTargets.length > 0;
          return {
            positionDeltas: p.morphTargets.map((t) => t.positions),
            normalDeltas: p.morphTargets.map((t) => t.normals),
            morphedPositions: morphed ? new Float32Array(p.positions.length) : null,
            morphedNormals: morphed && p.normals ? new Float32Array(p.normals.length) : null,
          };
        }),
      };
    });
  }

  /**
   * Poses the skeleton for `clip` (index into doc.clips) at `time` seconds, or the rest pose for null,
   * and computes world matrices. `pose.root` (the instance root transform) is kept.
   */
  evaluate(clip: number | null, time: number): this {
    this.pose.resetToRest();
    if (clip !== null) sampleClip(this.clipBinding(clip), time, this.pose);
    this.pose.computeWorld();
    return this;
  }

  /**
   * Like `evaluate`, with `layers` over the base clip (see animation/layers.ts). The layered sampler is compiled
   * when the base or the layers array changes (by identity), so a frame with the same layers allocates nothing.
   */
  evaluateLayered(clip: number | null, layers: readonly RuntimeLayer[], time: number): this {
    if (layers.length === 0) return this.evaluate(clip, time);
    if (!this.layered || this.layered.clip !== clip || this.layered.layers !== layers) {
      for (const c of [clip, ...layers.map((l) => l.clip)]) if (c !== null) this.clipBinding(c); // RangeError naming it
      const specs = layers.map((l) => ({ ...l, clip: this.doc.clips[l.clip] }));
      const sampler = new LayeredSampler(this.layout, clip === null ? null : this.doc.clips[clip], specs);
      this.layered = { clip, layers, sampler };
    }
    this.pose.resetToRest();
    this.layered.sampler.sample(time, this.pose);
    this.pose.computeWorld();
    return this;
  }

  /** The document clip compiled for this runtime's skeleton. */
  clipBinding(clip: number): ClipBinding {
    if (!(clip >= 0 && clip < this.doc.clips.length))
      throw new RangeError(`no clip ${clip} (the document has ${this.doc.clips.length})`);
    return (this.clipBindings[clip] ??= compileClip(this.doc.clips[clip], this.layout));
  }

  /** T_j of an instance for the current pose (a buffer owned by the runtime; empty for a rigid instance). */
  skinMatrices(instanceIndex: number): Float32Array {
    const instance = this.instances[instanceIndex];
    if (instance.binding) computeSkinMatrices(this.pose, instance.binding, instance.node, instance.skinMatrices);
    return instance.skinMatrices;
  }

  /**
   * World-space posed vertices of one primitive of one instance: morph targets (the pose's weights for
   * the instance node), then skinning with B_j · IBM_j (= N · T_j), or the node's world matrix for a
   * rigid instance. `outNormals` is left alone when the primitive has no normals.
   */
  skinPrimitive(
    instanceIndex: number,
    primitiveIndex: number,
    outPositions: Float32Array,
    outNormals: Float32Array | null,
    method: SkinningMethod = 'linear',
  ): void {
    const instance = this.instances[instanceIndex];
    const primitive = this.doc.meshes[this.doc.instances[instanceIndex].mesh].primitives[primitiveIndex];
    const cache = instance.primitives[primitiveIndex];
    let positions = primitive.positions;
    let normals = primitive.normals;
    if (cache.morphedPositions) {
      const weights = this.pose.morphWeights.get(instance.node)!;
      positions = applyMorphTargets(positions, cache.positionDeltas, weights, cache.morphedPositions);
      if (normals && cache.morphedNormals)
        normals = applyMorphTargets(normals, cache.normalDeltas, weights, cache.morphedNormals);
    }
    const outN = normals ? outNormals : null;
    if (instance.binding && instance.worldSkin && primitive.skin) {
      const worldSkin = instance.worldSkin;
      if (worldSkin.version !== this.pose.version) {
        computeSkinMatrices(this.pose, instance.binding, -1, worldSkin.matrices);
        worldSkin.version = this.pose.version;
      }
      const skin = method === 'linear' ? skinLinear : skinDualQuaternion;
      skin(positions, normals, primitive.skin, worldSkin.matrices, outPositions, outN);
    } else {
      transformRigid(positions, normals, this.pose.worldViews[instance.node], outPositions, outN);
    }
  }
}
