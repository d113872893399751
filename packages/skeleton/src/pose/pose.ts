// A pose of one skeleton instance: local TRS of every bone in typed arrays (structure of arrays),
// the instance root transform, and the world matrices computed from them in one forward pass.
// Any number of Poses can share one SkeletonLayout; each is animated independently.
import { mat4 } from 'gl-matrix';
import type { SkeletonLayout } from '../rig/layout';

export interface PoseOptions {
  /** Morph target count per bone (scene node) that carries a morphable mesh. */
  readonly morphTargetCounts?: ReadonlyMap<number, number>;
  /** Morph weights `resetToRest` restores per node (glTF node.weights or mesh defaults); zero when absent. */
  readonly morphDefaults?: ReadonlyMap<number, ArrayLike<number>>;
}

export class Pose {
  /** xyz per bone, local (relative to the parent). */
  readonly translations: Float32Array;
  /** xyzw per bone, local. */
  readonly rotations: Float32Array;
  /** xyz per bone, local. */
  readonly scales: Float32Array;
  /** Instance root transform (column-major mat4): moves, turns and scales the whole skeleton. */
  readonly root: Float32Array;
  /** World matrix per bone, 16 floats each; valid after `computeWorld()`. */
  readonly world: Float32Array;
  /** Per-bone views into `world`, created once so that gl-matrix can write into them without allocating. */
  readonly worldViews: readonly Float32Array[];
  /** Counts computeWorld calls, so that caches of world-derived data (skin matrices) know when to refresh. */
  version = 0;
  /** Morph weights per node carrying a morphable mesh. */
  readonly morphWeights: Map<number, Float32Array>;

  // Parallel lists rather than a Map walk, so that resetToRest allocates no iterator entries.
  private readonly morphRest: Float32Array[] = [];
  private readonly morphLive: Float32Array[] = [];
  private readonly local = new Float64Array(16);
  private readonly t = new Float64Array(3);
  private readonly r = new Float64Array(4);
  private readonly s = new Float64Array(3);

  constructor(
    readonly layout: SkeletonLayout,
    options: PoseOptions = {},
  ) {
    const n = layout.count;
    this.translations = new Float32Array(3 * n);
    this.rotations = new Float32Array(4 * n);
    this.scales = new Float32Array(3 * n);
    this.root = new Float32Array(16);
    mat4.identity(this.root);
    this.world = new Float32Array(16 * n);
    this.worldViews = Array.from({ length: n }, (_, i) => this.world.subarray(16 * i, 16 * i + 16));
    this.morphWeights = new Map();
    const nodes = new Set([...(options.morphTargetCounts?.keys() ?? []), ...(options.morphDefaults?.keys() ?? [])]);
    for (const node of nodes) {
      const defaults = options.morphDefaults?.get(node);
      const count = options.morphTargetCounts?.get(node) ?? defaults?.length ?? 0;
      const rest = new Float32Array(count);
      if (defaults) for (let i = 0; i < Math.min(count, defaults.length); i++) rest[i] = defaults[i];
      const live = new Float32Array(count);
      this.morphRest.push(rest);
      this.morphLive.push(live);
      this.morphWeights.set(node, live);
    }
    this.resetToRest().computeWorld();
  }

  /** Every bone back to its rest local transform, morph weights to their defaults. Call computeWorld after. */
  resetToRest(): this {
    this.translations.set(this.layout.restTranslations);
    this.rotations.set(this.layout.restRotations);
    this.scales.set(this.layout.restScales);
    for (let i = 0; i < this.morphRest.length; i++) this.morphLive[i].set(this.morphRest[i]);
    return this;
  }

  /** World matrices of all bones, parents first: world[i] = world[parent] · local(i), roots: root · local(i). */
  computeWorld(): this {
    const { parents, count } = this.layout;
    const { translations: T, rotations: R, scales: S, local, t, r, s, worldViews, root } = this;
    for (let i = 0; i < count; i++) {
      t[0] = T[3 * i];
      t[1] = T[3 * i + 1];
      t[2] = T[3 * i + 2];
      r[0] = R[4 * i];
      r[1] = R[4 * i + 1];
      r[2] = R[4 * i + 2];
      r[3] = R[4 * i + 3];
      s[0] = S[3 * i];
      s[1] = S[3 * i + 1];
      s[2] = S[3 * i + 2];
      mat4.fromRotationTranslationScale(local, r, t, s);
      const parent = parents[i];
      mat4.multiply(worldViews[i], parent < 0 ? root : worldViews[parent], local);
    }
    this.version++;
    return this;
  }

  /** The world matrix of one bone (a view into `world`, valid after computeWorld). */
  worldMatrix(bone: number): Float32Array {
    return this.worldViews[bone];
  }
}
