// Ray picking on the posed mesh: CPU-skinned positions per primitive (RigRuntime.skinPrimitive), a BVH
// over each, rebuilt lazily when the runtime, the pose (world matrices or morph weights) or the drawn skinning
// methods change; a weights-only edit keeps them (the surface of the pose they were built for did not move).
import { boneIndex, type RigDocument } from '@bonework/skeleton';
import type { MeshHit, PickSides, RigRuntimeLike } from '../types';
import { placesMirrored } from '../facing';
import { TriangleBvh, createHit, type Facing, type TriangleHit } from './bvh';
import type { Ray } from './ray';

interface PosedPrimitive {
  readonly instance: number;
  readonly primitive: number;
  readonly positions: Float32Array;
  bvh: TriangleBvh | null;
  /** The side a ray can hit, as drawn: both for a double-sided material, else the front one (see facing.ts). */
  facing: Facing;
}

const IDENTITY = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
/** The side a ray leaves a solid through: the one opposite to where it entered (a card: either). */
const EXIT: Record<Facing, Facing> = { front: 'back', back: 'front', any: 'back' };

export class MeshPicker {
  private readonly posed: PosedPrimitive[] = [];
  private worldSnapshot = new Float32Array(0);
  private morphSnapshot = new Map<number, Float32Array>();
  private dirty = true;
  /** Skinning method per instance used for the current BVHs. */
  private methods: ('linear' | 'dualQuaternion')[] = [];
  private runtime: RigRuntimeLike | null = null;
  private readonly hit = createHit();
  private readonly exitHit = createHit();

  constructor(private doc: RigDocument) {
    doc.instances.forEach((instance, i) => {
      doc.meshes[instance.mesh]?.primitives.forEach((primitive, p) => {
        this.posed.push({
          instance: i,
          primitive: p,
          positions: new Float32Array(3 * primitive.vertexCount),
          bvh: null,
          facing: 'any',
        });
      });
    });
  }

  /**
   * Swaps in an edited document of the same structure (same meshes and primitives). The BVHs depend on the
   * runtime's pose and the triangles only, so they are kept unless an index array changed.
   */
  setDocument(doc: RigDocument): void {
    const old = this.doc;
    this.doc = doc;
    if (
      this.posed.some(
        (e) =>
          old.meshes[old.instances[e.instance].mesh]?.primitives[e.primitive]?.indices !==
          doc.meshes[doc.instances[e.instance].mesh]?.primitives[e.primitive]?.indices,
      )
    )
      this.dirty = true;
  }

  /** Forces a rebuild on the next pick (after the skin weights or geometry changed). */
  invalidate(): void {
    this.dirty = true;
  }

  private poseChanged(runtime: RigRuntimeLike, methods: readonly ('linear' | 'dualQuaternion')[]): boolean {
    const world = runtime.pose.world;
    let changed = this.dirty || runtime !== this.runtime || world.length !== this.worldSnapshot.length;
    if (!changed) changed = methods.some((m, i) => m !== this.methods[i]);
    if (!changed) for (let i = 0; i < world.length && !changed; i++) changed = world[i] !== this.worldSnapshot[i];
    if (!changed) {
      for (const [node, weights] of runtime.pose.morphWeights) {
        const old = this.morphSnapshot.get(node);
        if (!old || old.length !== weights.length || weights.some((w, k) => w !== old[k])) {
          changed = true;
          break;
        }
      }
    }
    if (changed) {
      this.worldSnapshot = world.slice();
      this.morphSnapshot = new Map([...runtime.pose.morphWeights].map(([k, w]) => [k, w.slice()]));
      this.runtime = runtime;
      this.methods = methods.slice();
      this.dirty = false;
    }
    return changed;
  }

  /** The BVHs of the current pose (rebuilt when it changed). */
  private update(runtime: RigRuntimeLike, methods: readonly ('linear' | 'dualQuaternion')[]): void {
    if (!this.poseChanged(runtime, methods)) return;
    for (const entry of this.posed) {
      runtime.skinPrimitive(
        entry.instance,
        entry.primitive,
        entry.positions,
        null,
        methods[entry.instance] ?? 'linear',
      );
      const instance = this.doc.instances[entry.instance];
      const primitive = this.doc.meshes[instance.mesh].primitives[entry.primitive];
      entry.bvh = new TriangleBvh(entry.positions, primitive.indices);
      // The posed positions carry the mirror in their winding: a mirrored instance shows its geometric back.
      const material = primitive.material >= 0 ? this.doc.materials[primitive.material] : undefined;
      entry.facing = material?.doubleSided ? 'any' : this.mirrored(runtime, entry.instance) ? 'back' : 'front';
    }
  }

  /** Whether the instance is drawn mirrored: its node's world matrix, times T_0 when skinned. */
  private mirrored(runtime: RigRuntimeLike, index: number): boolean {
    const instance = this.doc.instances[index];
    const node = boneIndex(this.doc.skeleton, instance.node);
    const world = runtime.pose.world;
    const model = node >= 0 ? world.subarray(16 * node, 16 * node + 16) : IDENTITY;
    return placesMirrored(model, instance.skin >= 0 ? runtime.skinMatrices(index) : null);
  }

  /** Posed world positions of one primitive as of the last pick (for tests and tools). */
  posedPositions(instance: number, primitive: number): Float32Array | null {
    return this.posed.find((e) => e.instance === instance && e.primitive === primitive)?.positions ?? null;
  }

  /**
   * Nearest hit of `ray` on any primitive, and where the ray leaves that instance again. `methods` is the
   * skinning method per instance (as drawn), so the picked surface is the one on screen.
   */
  pick(
    ray: Ray,
    runtime: RigRuntimeLike,
    methods: readonly ('linear' | 'dualQuaternion')[] = [],
    sides: PickSides = 'drawn',
  ): MeshHit | null {
    this.update(runtime, methods);
    const [ox, oy, oz] = ray.origin;
    const [dx, dy, dz] = ray.direction;
    const hit = this.hit;
    hit.t = Infinity;
    let best: PosedPrimitive | null = null;
    for (const entry of this.posed) {
      const facing = sides === 'both' ? 'any' : entry.facing;
      if (entry.bvh?.raycast(ox, oy, oz, dx, dy, dz, 0, facing, hit)) best = entry;
    }
    if (!best || !best.bvh) return null;
    const bvh = best.bvh;
    const p = best.positions;
    const w0 = 1 - hit.u - hit.v;
    const point: [number, number, number] = [ox + dx * hit.t, oy + dy * hit.t, oz + dz * hit.t];
    let nearestVertex = bvh.vertex(hit.triangle, 0);
    let nearestDistance = Infinity;
    for (let k = 0; k < 3; k++) {
      const v = bvh.vertex(hit.triangle, k);
      const d = Math.hypot(p[3 * v] - point[0], p[3 * v + 1] - point[1], p[3 * v + 2] - point[2]);
      if (d < nearestDistance) {
        nearestDistance = d;
        nearestVertex = v;
      }
    }
    // The exit: the nearest surface of the same instance beyond the entry, seen from inside.
    const exit = this.exitHit;
    exit.t = Infinity;
    const tMin = hit.t + 1e-6 * Math.max(1, hit.t);
    for (const entry of this.posed) {
      if (entry.instance === best.instance)
        entry.bvh?.raycast(ox, oy, oz, dx, dy, dz, tMin, sides === 'both' ? 'back' : EXIT[entry.facing], exit);
    }
    const exitPoint: [number, number, number] | null = Number.isFinite(exit.t)
      ? [ox + dx * exit.t, oy + dy * exit.t, oz + dz * exit.t]
      : null;
    return {
      instance: best.instance,
      primitive: best.primitive,
      triangle: hit.triangle,
      barycentric: [w0, hit.u, hit.v],
      point,
      nearestVertex,
      exitPoint,
      distance: hit.t,
    };
  }
}

export type { TriangleHit };
