// Humanoid roles from the shape of the skeleton alone, for names that say nothing: the hips are where two
// mirror-image chains go down to the ground and one goes up; the chest is where the column up meets two
// mirror-image arms; the feet are the first leg joints near the ground; fingers are ordered from the front.
// The figure stands along +Y (glTF's up); its front is where its toes point, its left is up × front.
import { fingerRole, FINGERS, limbRole, type Side } from './roles';

export interface SkeletonShape {
  readonly parents: ArrayLike<number>;
  /** World rest position of every joint, xyz. */
  readonly positions: ArrayLike<number>;
}

/** Roles found from the shape: role → bone index. Empty when the skeleton is not humanoid-like. */
export function rolesByStructure(shape: SkeletonShape): Map<string, number> {
  const found = new Map<string, number>();
  const n = shape.parents.length;
  if (n < 8) return found;
  const { parents, positions: P } = shape;
  const children: number[][] = Array.from({ length: n }, () => []);
  for (let i = 0; i < n; i++) if (parents[i] >= 0) children[parents[i]].push(i);
  const size = new Int32Array(n).fill(1);
  const minY = new Float64Array(n);
  const maxY = new Float64Array(n);
  for (let i = 0; i < n; i++) minY[i] = maxY[i] = P[3 * i + 1];
  for (let i = n - 1; i >= 0; i--) {
    const p = parents[i];
    if (p < 0) continue;
    size[p] += size[i];
    minY[p] = Math.min(minY[p], minY[i]);
    maxY[p] = Math.max(maxY[p], maxY[i]);
  }
  let groundY = Infinity;
  for (let i = 0; i < n; i++) groundY = Math.min(groundY, P[3 * i + 1]);
  const y = (i: number) => P[3 * i + 1];
  const horizontal = (a: number, b: number): [number, number] => [P[3 * a] - P[3 * b], P[3 * a + 2] - P[3 * b + 2]];

  /** The most mirror-like pair of `bone`'s children: equal subtrees of at least `minSize`, offsets opposite sideways. */
  const mirrorPair = (bone: number, minSize: number, accept: (c: number) => boolean): [number, number] | null => {
    let best: [number, number] | null = null;
    let bestScore = Infinity;
    const list = children[bone].filter((c) => size[c] >= minSize && accept(c));
    for (let i = 0; i < list.length; i++) {
      for (let j = i + 1; j < list.length; j++) {
        const [a, b] = [list[i], list[j]];
        if (size[a] !== size[b]) continue;
        const [ax, az] = horizontal(a, bone);
        const [bx, bz] = horizontal(b, bone);
        const spread = Math.hypot(ax - bx, az - bz);
        if (!(spread > 0)) continue;
        const score = Math.hypot(ax + bx, az + bz) / spread;
        if (score < 0.5 && score < bestScore) {
          bestScore = score;
          best = [a, b];
        }
      }
    }
    return best;
  };
  /** Follows the child with the largest subtree from `bone` while `more` says so; returns the bones passed. */
  const mainChain = (bone: number, stop: (b: number) => boolean): number[] => {
    const chain = [bone];
    let at = bone;
    while (!stop(at) && children[at].length > 0) {
      at = children[at].reduce((a, b) => (size[b] > size[a] ? b : a));
      chain.push(at);
    }
    return chain;
  };

  // Hips: the first bone (parents first) with two mirror legs reaching the ground and a child going up.
  let hips = -1;
  let legs: [number, number] | null = null;
  for (let b = 0; b < n && hips < 0; b++) {
    const height = y(b) - groundY;
    if (!(height > 0)) continue;
    const down = (c: number) => minY[c] < groundY + 0.2 * height;
    const pair = mirrorPair(b, 3, down);
    if (pair && children[b].some((c) => !pair.includes(c) && maxY[c] > y(b) + 0.2 * height)) {
      hips = b;
      legs = pair;
    }
  }
  if (hips < 0 || !legs) return found;
  found.set('hips', hips);
  const hipHeight = y(hips) - groundY;

  // Legs: the foot is the first joint near the ground, with the thigh and shin above it and the toes after.
  // A leg that stands on its toes (a fox's or a dog's hind leg) has a joint between the knee and the ground,
  // the hock, below 40 % of the leg's top: it rides with the shin, and the foot is still the joint on the ground.
  const legChains = legs.map((root) => mainChain(root, () => false));
  const feet = legChains.map((chain) => chain.findIndex((b, k) => k >= 2 && y(b) - groundY < 0.25 * hipHeight));
  const hocks = legChains.map((chain, k) => {
    const f = feet[k];
    return f >= 3 && y(chain[f - 1]) - groundY < 0.4 * (y(chain[0]) - groundY) ? 1 : 0;
  });
  // The front: where the toes point from the feet (else +Z, glTF's convention for characters).
  let fx = 0,
    fz = 0;
  legChains.forEach((chain, k) => {
    const f = feet[k];
    if (f >= 0 && f + 1 < chain.length) {
      const [dx, dz] = horizontal(chain[f + 1], chain[f]);
      fx += dx;
      fz += dz;
    }
  });
  if (Math.hypot(fx, fz) < 1e-9) [fx, fz] = [0, 1];
  // left = up × front, with up = +Y: (fz, 0, -fx).
  const sideOf = (bone: number, from: number): Side => {
    const [dx, dz] = horizontal(bone, from);
    return dx * fz - dz * fx >= 0 ? 'left' : 'right';
  };
  legChains.forEach((chain, k) => {
    const f = feet[k];
    if (f < 2) return;
    const side = sideOf(chain[0], hips);
    found.set(limbRole(side, 'UpperLeg'), chain[f - 2 - hocks[k]]);
    found.set(limbRole(side, 'LowerLeg'), chain[f - 1 - hocks[k]]);
    found.set(limbRole(side, 'Foot'), chain[f]);
    if (f + 1 < chain.length) found.set(limbRole(side, 'Toes'), chain[f + 1]);
  });

  // The column up: to the first bone with two mirror arms.
  const up = children[hips].filter((c) => !legs.includes(c)).reduce((a, b) => (maxY[b] > maxY[a] ? b : a));
  let arms: [number, number] | null = null;
  const column = mainChain(up, (b) => (arms = mirrorPair(b, 3, () => true)) !== null);
  if (!arms) return found;
  const chest = column[column.length - 1];
  const spineRoles =
    column.length >= 3 ? ['spine', 'chest', 'upperChest'] : column.length === 2 ? ['spine', 'chest'] : ['spine'];
  found.set(spineRoles[0], column[0]);
  if (column.length >= 2) found.set(spineRoles[spineRoles.length - 1], chest);
  if (column.length >= 3) found.set('chest', column[column.length - 2]);

  // Neck and head: the chest's other child reaching highest; a last leaf above the head is its end.
  const pair: readonly number[] = arms;
  const others = children[chest].filter((c) => !pair.includes(c));
  if (others.length > 0) {
    const neckRoot = others.reduce((a, b) => (maxY[b] > maxY[a] ? b : a));
    const chain = mainChain(neckRoot, () => false);
    if (chain.length === 1) found.set('head', chain[0]);
    else {
      found.set('neck', chain[0]);
      found.set('head', chain[chain.length >= 3 ? chain.length - 2 : 1]);
    }
  }

  // Arms: the hand is where the chain branches into fingers (or its end); shoulder, upper and lower arm above.
  for (const root of pair) {
    const side = sideOf(root, chest);
    const chain = mainChain(root, (b) => children[b].filter((c) => size[c] >= 2).length >= 2);
    const h = chain.length - 1;
    if (h < 2) continue;
    const hand = chain[h];
    found.set(limbRole(side, 'Hand'), hand);
    found.set(limbRole(side, 'LowerArm'), chain[h - 1]);
    found.set(limbRole(side, 'UpperArm'), chain[h - 2]);
    if (h >= 3) found.set(limbRole(side, 'Shoulder'), chain[h - 3]);
    const fingers = children[hand].filter((c) => size[c] >= 2);
    if (fingers.length !== 5) continue;
    // Thumb to little finger: from the front of the hand to the back.
    const front = (c: number) => P[3 * c] * fx + P[3 * c + 2] * fz;
    fingers.sort((a, b) => front(b) - front(a));
    fingers.forEach((root, k) => {
      const segments = mainChain(root, () => false);
      for (let s = 0; s < Math.min(3, segments.length); s++) found.set(fingerRole(side, FINGERS[k], s), segments[s]);
    });
  }
  return found;
}
