// The fingers of the left hand, read from the hand's own shape on a grid fine enough to hold them. The finger
// tips are the hand's extremities: the geodesic distance from the wrist has a peak at every tip, and a peak
// that stands well above the saddle where it joins the rest of the hand (its persistence in the merge tree of
// the distance's level sets) is a finger; the saddle is its web, so the finger's root is where its medial path
// crosses the web's level. The thumb is the finger that joins nearest the wrist; the others follow from it
// outwards (index, middle, ring, little). A finger the hand does not show is placed by the template's
// proportions, with a low confidence.
import { fingersOf, FINGER_SEGMENTS, humanoidJoints } from '../templates/humanoid';
import { toFrame, type CharacterFrame, type Vec3 } from './frame';
import { medialWeight, pathTo, shortestPaths } from './paths';
import { cellCentre, distanceToOutside, voxelize, type FitSurface, type Voxels } from './voxels';

export interface PlacedFingers {
  /** Finger joints by template name without side (`Index1` …), in the character's frame. */
  readonly at: Map<string, Vec3>;
  readonly confidence: Map<string, number>;
}

/** A finger seen in the hand: its tip cell and the geodesic level of its web. */
interface Seen {
  readonly tip: number;
  /** Geodesic cost from the wrist where it joins the rest of the hand (-1: it is the hand's main branch). */
  root: number;
  readonly persistence: number;
}

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a: Vec3): Vec3 => {
  const l = Math.hypot(a[0], a[1], a[2]) || 1;
  return [a[0] / l, a[1] / l, a[2] / l];
};
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

/**
 * Places `count` fingers on the left hand whose wrist and farthest tip (from the body's coarse fit) are given
 * in the character's frame.
 */
export function placeFingers(
  surfaces: readonly FitSurface[],
  frame: CharacterFrame,
  wrist: Vec3,
  tip: Vec3,
  count: number,
  height: number,
): PlacedFingers {
  const names = fingersOf(count);
  const at = new Map<string, Vec3>();
  const confidence = new Map<string, number>();
  if (names.length === 0) return { at, confidence };
  const length = Math.max(1e-9, Math.hypot(...sub(tip, wrist)));
  const along = norm(sub(tip, wrist));
  // The hand's frame: along the hand, the side toward the thumb (forward), the back of the hand.
  const forward: Vec3 = [0, 0, 1];
  let side = sub(forward, along.map((x) => x * dot(forward, along)) as Vec3);
  side = Math.hypot(...side) > 1e-6 ? norm(side) : [0, 1, 0];
  const back = cross(side, along);

  const seen = seeFingers(surfaces, frame, wrist, tip, length, height);
  const found = new Map<string, Vec3[]>();
  if (seen && seen.fingers.length > 0) {
    const { grid, cost, medial } = seen;
    const rootPoint = (f: Seen): Vec3[] => {
      // The medial path from the tip toward the wrist, smoothed a little, cut where it crosses the web.
      const cells = pathTo(medial, f.tip);
      const points = cells.map((c) => cellCentre(grid, c));
      const smooth = points.map((_, i) => {
        const s: Vec3 = [0, 0, 0];
        for (let d = -1; d <= 1; d++) {
          const p = points[Math.max(0, Math.min(points.length - 1, i + d))];
          for (let a = 0; a < 3; a++) s[a] += p[a] / 3;
        }
        return s;
      });
      smooth[0] = points[0];
      let end = cells.findIndex((c) => cost[c] <= f.root);
      if (end < 0) end = cells.length - 1;
      return smooth.slice(0, end + 1).reverse(); // root first
    };
    // The thumb is the finger reaching farthest forward (palm down or in, the thumb leads); the others follow
    // in order of their roots' distance from its root (index, middle, ring, little).
    const order = seen.fingers;
    const paths = new Map(order.map((f) => [f, rootPoint(f)]));
    const from = (f: Seen, g: Seen) => Math.hypot(...sub(paths.get(f)![0], paths.get(g)![0]));
    const lead = (f: Seen) => dot(sub(cellCentre(seen.grid, f.tip), wrist), side);
    if (names[0] === 'Thumb') {
      const thumb = order.reduce((a, b) => (lead(b) > lead(a) ? b : a));
      const rest = order.filter((f) => f !== thumb).sort((a, b) => from(a, thumb) - from(b, thumb));
      names.forEach((name, i) => {
        const f = i === 0 ? thumb : rest[i - 1];
        if (f) found.set(name, paths.get(f)!);
      });
    } else found.set(names[0], paths.get(seen.fingers[0])!); // one finger: the most persistent
  }

  const template = fingerTemplate(names.length);
  for (const name of names) {
    const path = found.get(name);
    if (path && path.length >= 2) {
      const arc = arcLengths(path);
      const total = arc[arc.length - 1];
      // The thumb's first joint is its metacarpal's base, inside the palm: behind the web by the metacarpal's
      // share of the thumb (0.45 of it, the free thumb being the rest), along the path on toward the wrist.
      const shares = FINGER_SEGMENTS.map((s) => s * total);
      const points = shares.map((s) => pointAt(path, arc, s));
      if (name === 'Thumb') {
        const free = total;
        const metacarpal = (FINGER_SEGMENTS[1] / (1 - FINGER_SEGMENTS[1])) * free;
        const inward = seen!.towardWrist(path[0], metacarpal);
        points[0] = inward;
        points[1] = path[0];
        points[2] = pointAt(path, arc, ((FINGER_SEGMENTS[2] - FINGER_SEGMENTS[1]) / (1 - FINGER_SEGMENTS[1])) * total);
      }
      points.forEach((p, s) => {
        at.set(`${name}${s + 1}`, p);
        confidence.set(`${name}${s + 1}`, 0.7);
      });
    } else {
      // Not seen: the template's layout, scaled to this hand and turned to its frame.
      for (let s = 0; s < 3; s++) {
        const o = template.get(`${name}${s + 1}`)!;
        const k = length / template.length;
        const guess = [0, 1, 2].map((a) => wrist[a] + k * (o[0] * along[a] + o[1] * back[a] + o[2] * side[a])) as Vec3;
        // Inside the hand all the same (a mitten is thinner than the template's spread fingers).
        at.set(`${name}${s + 1}`, seen ? deepNearest(seen.grid, seen.distance, guess) : guess);
        confidence.set(`${name}${s + 1}`, 0.2);
      }
    }
  }
  return { at, confidence };
}

/** The template's finger joints relative to its hand joint, and the hand's length to the longest tip. */
function fingerTemplate(count: number): Map<string, Vec3> & { length: number } {
  const joints = humanoidJoints({ fingers: count });
  const hand = joints.find((j) => j.name === 'Hand')!.at;
  const out = new Map<string, Vec3>() as Map<string, Vec3> & { length: number };
  for (const j of joints)
    if (j.parent !== null && /^(Thumb|Index|Middle|Ring|Little)\d$/.test(j.name)) out.set(j.name, sub(j.at, hand));
  out.length = 0.112; // Hand (x = 0.42) to the middle finger's tip (x = 0.532) in the template
  return out;
}

function arcLengths(points: readonly Vec3[]): number[] {
  const arc = [0];
  for (let i = 1; i < points.length; i++) arc.push(arc[i - 1] + Math.hypot(...sub(points[i], points[i - 1])));
  return arc;
}

function pointAt(points: readonly Vec3[], arc: readonly number[], s: number): Vec3 {
  for (let i = 1; i < points.length; i++)
    if (arc[i] >= s) {
      const t = arc[i] > arc[i - 1] ? (s - arc[i - 1]) / (arc[i] - arc[i - 1]) : 0;
      return [0, 1, 2].map((a) => points[i - 1][a] + t * (points[i][a] - points[i - 1][a])) as Vec3;
    }
  return points[points.length - 1];
}

/**
 * The hand on its own fine grid: the geodesic distance from the wrist, its medial tree, and the fingers seen
 * (null when the hand is too small or not found).
 */
function seeFingers(
  surfaces: readonly FitSurface[],
  frame: CharacterFrame,
  wrist: Vec3,
  tip: Vec3,
  length: number,
  height: number,
) {
  // Wide enough for a thumb spread at right angles to the hand (it reaches about 0.55 of the hand's length).
  const margin = 0.85 * length;
  const lo: Vec3 = [0, 1, 2].map((a) => Math.min(wrist[a], tip[a]) - margin) as Vec3;
  const hi: Vec3 = [0, 1, 2].map((a) => Math.max(wrist[a], tip[a]) + margin) as Vec3;
  // About 36 cells along the hand, and never more than ~600k cells.
  const volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  const cell = Math.max(length / 36, height / 1000, Math.cbrt(volume / 6e5));
  const grid = voxelize(surfaces, lo, hi, cell, (x, y, z, out) => toFrame(frame, x, y, z, out));
  const distance = distanceToOutside(grid);
  // The source: the deepest inside cell near the wrist.
  const source = deepestNear(grid, distance, wrist, 0.25 * length);
  if (source < 0) return null;
  const geodesic = shortestPaths(grid, source);
  const medial = shortestPaths(grid, source, medialWeight(distance));
  const cost = geodesic.cost;
  // Only the hand ahead of the wrist's cross-section through the source: the forearm cut by the grid's box
  // would be one more peak, and a cut ahead of the source could sever the thumb's root from the hand.
  const along = norm(sub(tip, wrist));
  const c: Vec3 = [0, 0, 0];
  const cut = Math.min(0, dot(sub(cellCentre(grid, source, c), wrist), along)) - 1.5 * cell;
  const hand = new Uint8Array(cost.length);
  for (let q = 0; q < cost.length; q++)
    if (grid.solid[q] && Number.isFinite(cost[q]) && dot(sub(cellCentre(grid, q, c), wrist), along) > cut) hand[q] = 1;
  const fingers = mergeTree(hand, cost, Math.max(3, (0.08 * length) / cell), grid);
  // Geodesic costs are in cells; the web levels compare with them.
  const towardWrist = (from: Vec3, distanceIn: number): Vec3 => {
    // From a point on a finger's path on along the medial tree toward the wrist, by a distance in world units.
    let c = nearestInside(grid, from);
    if (c < 0) return from;
    let walked = 0;
    let p = cellCentre(grid, c);
    while (c >= 0 && medial.previous[c] >= 0 && walked < distanceIn) {
      const next = medial.previous[c];
      const q = cellCentre(grid, next);
      walked += Math.hypot(...sub(q, p));
      p = q;
      c = next;
    }
    return p;
  };
  return {
    grid,
    distance,
    medial,
    cost,
    fingers: fingers.slice(0, 5),
    towardWrist,
  };
}

/**
 * The peaks of `cost` over the inside cells, by the elder rule: cells are added from the highest cost down,
 * and where two pieces meet the one with the lower peak ends there. A peak that ends at least `persistence`
 * below itself is a finger; the piece that never ends is the hand's main branch (its web is where the first
 * finger joins it). Most persistent first.
 */
function mergeTree(hand: Uint8Array, cost: Float64Array, persistence: number, v: Voxels): Seen[] {
  const cells: number[] = [];
  for (let q = 0; q < cost.length; q++) if (hand[q]) cells.push(q);
  cells.sort((a, b) => cost[b] - cost[a]);
  const parent = new Int32Array(cost.length).fill(-1);
  const peak = new Int32Array(cost.length).fill(-1);
  const find = (q: number): number => {
    while (parent[q] !== q) q = parent[q] = parent[parent[q]];
    return q;
  };
  const steps: number[] = [];
  for (let dk = -1; dk <= 1; dk++)
    for (let dj = -1; dj <= 1; dj++)
      for (let di = -1; di <= 1; di++) if (di || dj || dk) steps.push(di + v.nx * (dj + v.ny * dk));
  const ended: Seen[] = [];
  const joinedInto = new Map<number, number[]>(); // a surviving peak → the web levels of fingers ending into it
  for (const q of cells) {
    const roots = new Set<number>();
    for (const s of steps) {
      const n = q + s;
      if (n >= 0 && n < parent.length && parent[n] >= 0) roots.add(find(n));
    }
    parent[q] = q;
    if (roots.size === 0) {
      peak[q] = q;
      continue;
    }
    let elder = -1;
    for (const r of roots) if (elder < 0 || cost[peak[r]] > cost[peak[elder]]) elder = r;
    for (const r of roots) {
      if (r === elder) continue;
      const p = cost[peak[r]] - cost[q];
      if (p >= persistence) {
        ended.push({ tip: peak[r], root: cost[q], persistence: p });
        const list = joinedInto.get(peak[elder]) ?? [];
        list.push(cost[q]);
        joinedInto.set(peak[elder], list);
      }
      parent[r] = elder;
    }
    parent[q] = elder;
  }
  // The main branch: the highest peak overall; its web is the highest level at which a finger joined it.
  let main = -1;
  for (const q of cells) if (peak[q] === q && (main < 0 || cost[q] > cost[main])) main = q;
  const seen = [...ended];
  if (main >= 0) {
    const webs = joinedInto.get(main) ?? [];
    if (webs.length) seen.push({ tip: main, root: Math.max(...webs), persistence: Infinity });
  }
  return seen.sort((a, b) => b.persistence - a.persistence);
}

function deepestNear(v: Voxels, distance: Float32Array, p: Vec3, radius: number): number {
  const r = Math.ceil(radius / v.cell);
  const i0 = Math.floor((p[0] - v.min[0]) / v.cell),
    j0 = Math.floor((p[1] - v.min[1]) / v.cell),
    k0 = Math.floor((p[2] - v.min[2]) / v.cell);
  let best = -1,
    bestScore = -Infinity;
  for (let k = Math.max(1, k0 - r); k <= Math.min(v.nz - 2, k0 + r); k++)
    for (let j = Math.max(1, j0 - r); j <= Math.min(v.ny - 2, j0 + r); j++)
      for (let i = Math.max(1, i0 - r); i <= Math.min(v.nx - 2, i0 + r); i++) {
        const q = i + v.nx * (j + v.ny * k);
        if (!v.solid[q]) continue;
        // Deep, and near the wrist: the nearest of the deep cells.
        const score = distance[q] - 0.5 * Math.hypot(i - i0, j - j0, k - k0);
        if (score > bestScore) {
          bestScore = score;
          best = q;
        }
      }
  return best;
}

function nearestInside(v: Voxels, p: Vec3): number {
  let best = -1,
    bestD = Infinity;
  const c: Vec3 = [0, 0, 0];
  const i0 = Math.floor((p[0] - v.min[0]) / v.cell),
    j0 = Math.floor((p[1] - v.min[1]) / v.cell),
    k0 = Math.floor((p[2] - v.min[2]) / v.cell);
  for (let r = 0; r < 6 && best < 0; r++)
    for (let k = k0 - r; k <= k0 + r; k++)
      for (let j = j0 - r; j <= j0 + r; j++)
        for (let i = i0 - r; i <= i0 + r; i++) {
          if (i < 0 || j < 0 || k < 0 || i >= v.nx || j >= v.ny || k >= v.nz) continue;
          const q = i + v.nx * (j + v.ny * k);
          if (!v.solid[q]) continue;
          cellCentre(v, q, c);
          const d = Math.hypot(...sub(c, p));
          if (d < bestD) {
            bestD = d;
            best = q;
          }
        }
  return best;
}

/** The point itself if it is more than a cell inside, else the centre of the nearest cell that is. */
function deepNearest(v: Voxels, distance: Float32Array, p: Vec3): Vec3 {
  const i0 = Math.floor((p[0] - v.min[0]) / v.cell),
    j0 = Math.floor((p[1] - v.min[1]) / v.cell),
    k0 = Math.floor((p[2] - v.min[2]) / v.cell);
  const inGrid = (i: number, j: number, k: number) => i >= 0 && j >= 0 && k >= 0 && i < v.nx && j < v.ny && k < v.nz;
  if (inGrid(i0, j0, k0) && distance[i0 + v.nx * (j0 + v.ny * k0)] >= 1) return p;
  let best = -1,
    bestD = Infinity;
  for (let r = 1; r < Math.max(v.nx, v.ny, v.nz) && best < 0; r++)
    for (let k = k0 - r; k <= k0 + r; k++)
      for (let j = j0 - r; j <= j0 + r; j++)
        for (let i = i0 - r; i <= i0 + r; i++) {
          if (!inGrid(i, j, k)) continue;
          const q = i + v.nx * (j + v.ny * k);
          if (distance[q] < 1) continue;
          const d = (i - i0) ** 2 + (j - j0) ** 2 + (k - k0) ** 2;
          if (d < bestD) {
            bestD = d;
            best = q;
          }
        }
  return best < 0 ? p : cellCentre(v, best);
}
