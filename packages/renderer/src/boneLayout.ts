// Which bones are drawn and where each one points: pure functions over the pose's world matrices.
import { unboundBones, type RigDocument } from '@bonework/skeleton';

export interface BoneLayout {
  /** Indices (skeleton order) of the bones drawn. */
  readonly bones: Int32Array;
  /** For each drawn bone: the drawn child its tail reaches, -1 for none, -2 for several. */
  readonly tailChild: Int32Array;
  /** For each drawn bone: the drawn parent (index into `bones`), -1 at a root of the drawn set. */
  readonly parentSlot: Int32Array;
  /** World-space head (3 floats) and tail (3 floats) of each drawn bone, refreshed by `updateBoneSegments`. */
  readonly heads: Float32Array;
  readonly tails: Float32Array;
  /** Scratch of `updateBoneSegments` (no allocation per frame). */
  readonly lengths: Float32Array;
  readonly sumToChildren: Float32Array;
  readonly childCount: Int32Array;
}

/**
 * Bones drawn: every bone that deforms or would deform a mesh, bound or not — the joints of any skin and
 * the bones a bind would add ({@link unboundBones}), so what is drawn is what will deform.
 */
export function createBoneLayout(doc: RigDocument): BoneLayout {
  const bones = doc.skeleton.bones;
  const index = new Map(bones.map((b, i) => [b.name, i]));
  const drawn = new Set<number>(unboundBones(doc));
  for (const skin of doc.skins)
    for (const joint of skin.joints) {
      const i = index.get(joint);
      if (i !== undefined) drawn.add(i);
    }
  const list = Int32Array.from([...drawn].sort((a, b) => a - b));
  const slot = new Map<number, number>();
  list.forEach((b, s) => slot.set(b, s));
  const tailChild = new Int32Array(list.length).fill(-1);
  const parentSlot = new Int32Array(list.length).fill(-1);
  // The nearest drawn ancestor of every bone, parents first (one pass: walking up from each drawn bone was
  // quadratic in a deep chain of undrawn nodes).
  const drawnAbove = new Int32Array(bones.length).fill(-1);
  bones.forEach((bone, i) => {
    const p = bone.parent;
    if (p >= 0) drawnAbove[i] = slot.has(p) ? p : drawnAbove[p];
  });
  list.forEach((b, s) => {
    // The nearest drawn ancestor is this bone's parent in the drawn hierarchy.
    const p = drawnAbove[b];
    if (p < 0) return;
    const ps = slot.get(p)!;
    parentSlot[s] = ps;
    tailChild[ps] = tailChild[ps] === -1 ? b : -2;
  });
  return {
    bones: list,
    tailChild,
    parentSlot,
    heads: new Float32Array(3 * list.length),
    tails: new Float32Array(3 * list.length),
    lengths: new Float32Array(list.length),
    sumToChildren: new Float32Array(list.length),
    childCount: new Int32Array(list.length),
  };
}

/**
 * Heads are the bones' world origins. A bone with one drawn child points at it; otherwise (a leaf or a
 * fork) it points along its own +Y, as long as the mean distance to its children, or half its parent's
 * length for a leaf (`fallbackLength` for a lone bone). A leaf whose parent's +Y does not point at it
 * (a rig not made the Blender way) continues its parent's direction instead.
 */
export function updateBoneSegments(layout: BoneLayout, world: Float32Array, fallbackLength: number): void {
  const { bones, tailChild, parentSlot, heads, tails, lengths, sumToChildren, childCount } = layout;
  for (let s = 0; s < bones.length; s++) {
    const m = 16 * bones[s];
    heads[3 * s] = world[m + 12];
    heads[3 * s + 1] = world[m + 13];
    heads[3 * s + 2] = world[m + 14];
  }
  // Children come after parents in skeleton order, so parent lengths are known when a leaf needs one.
  sumToChildren.fill(0);
  childCount.fill(0);
  for (let s = 0; s < bones.length; s++) {
    const p = parentSlot[s];
    if (p < 0) continue;
    sumToChildren[p] += Math.hypot(
      heads[3 * s] - heads[3 * p],
      heads[3 * s + 1] - heads[3 * p + 1],
      heads[3 * s + 2] - heads[3 * p + 2],
    );
    childCount[p]++;
  }
  for (let s = 0; s < bones.length; s++) {
    const child = tailChild[s];
    const m = 16 * bones[s];
    if (child >= 0) {
      const c = 16 * child;
      const dx = world[c + 12] - heads[3 * s],
        dy = world[c + 13] - heads[3 * s + 1],
        dz = world[c + 14] - heads[3 * s + 2];
      const length = Math.hypot(dx, dy, dz);
      if (length > 1e-6) {
        lengths[s] = length;
        tails[3 * s] = world[c + 12];
        tails[3 * s + 1] = world[c + 13];
        tails[3 * s + 2] = world[c + 14];
        continue;
      }
    }
    const p = parentSlot[s];
    let length = childCount[s] ? sumToChildren[s] / childCount[s] : p >= 0 ? lengths[p] * 0.5 : fallbackLength;
    if (!(length > 1e-6)) length = fallbackLength;
    lengths[s] = length;
    let yx = world[m + 4],
      yy = world[m + 5],
      yz = world[m + 6];
    if (!childCount[s] && p >= 0 && !pointsAlongY(world, 16 * bones[p], heads, 3 * p, 3 * s)) {
      // A leaf of a rig whose bones do not point along +Y (COLLADA and most non-Blender exports): its +Y
      // is arbitrary, so it continues its parent's direction instead.
      yx = heads[3 * s] - heads[3 * p];
      yy = heads[3 * s + 1] - heads[3 * p + 1];
      yz = heads[3 * s + 2] - heads[3 * p + 2];
      if (!(Math.hypot(yx, yy, yz) > 1e-6)) {
        yx = world[m + 4];
        yy = world[m + 5];
        yz = world[m + 6];
      }
    }
    const scale = length / (Math.hypot(yx, yy, yz) || 1);
    tails[3 * s] = heads[3 * s] + yx * scale;
    tails[3 * s + 1] = heads[3 * s + 1] + yy * scale;
    tails[3 * s + 2] = heads[3 * s + 2] + yz * scale;
  }
}

/**
 * Whether the parent's +Y axis (world matrix at `m`) points at the child's head, as in rigs made the
 * Blender way. Heads are offsets into `heads` (3 floats each).
 */
function pointsAlongY(world: Float32Array, m: number, heads: Float32Array, parent: number, child: number): boolean {
  const dx = heads[child] - heads[parent],
    dy = heads[child + 1] - heads[parent + 1],
    dz = heads[child + 2] - heads[parent + 2];
  const yx = world[m + 4],
    yy = world[m + 5],
    yz = world[m + 6];
  const norms = Math.hypot(dx, dy, dz) * Math.hypot(yx, yy, yz);
  return norms > 0 && (dx * yx + dy * yy + dz * yz) / norms > 0.95;
}
