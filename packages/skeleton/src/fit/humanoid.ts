// Where a humanoid's joints are, read from its solid in the character's frame (x left, y up, z forward, the
// mirror plane at x = 0, the lowest point at y = 0). Only the centre line and the left side are placed; the
// right side is their mirror image.
// - Legs: horizontal slices below the crotch (the lowest height where the middle of the body is solid); the
//   leg is the slice's piece on the left, followed from the crotch down; the ankle is where the slice stops
//   reaching forward over the foot, the knee halfway down the leg's centre line.
// - Spine: the torso's centre line; the neck is the narrowest point between chest and head.
// - Arms: the medial path from the hand's tip (the left cell farthest from the chest along the inside) back
//   to the chest; the wrist is the path's narrowest point behind the hand, the shoulder where the path enters
//   the torso, the elbow between them.
import { pathTo, shortestPaths, medialWeight } from './paths';
import { cellCentre, voxelIndex, type Voxels } from './voxels';
import type { Vec3 } from './frame';
import { FitError } from './errors';
import { SPINE_SHARES, humanoidJoints, spineCount } from '../templates/humanoid';

export interface PlacedJoints {
  /** Centre and left joints by template name without side, in the character's frame. */
  readonly at: Map<string, Vec3>;
  readonly confidence: Map<string, number>;
  /** Joints a marker placed (world space, with side): kept exactly where the marker is. */
  marked?: Map<string, Vec3>;
  /** Joints each side places on its own (world space, with side): the fingers, too fine to mirror. */
  ownSide?: Map<string, Vec3>;
  /** The left hand's farthest tip (humanoid), where the fingers are looked for. */
  handTip?: Vec3;
}

interface Slice {
  /** Cells of the piece followed, as (i, k) pairs. */
  readonly cells: number[];
  readonly centre: Vec3;
  /** Front-to-back extent in world units. */
  readonly depth: number;
}

/** The 4-connected piece of slice j on the left (x > 0) that overlaps `seed` cells, or the nearest one. */
function pieces(v: Voxels, j: number, iMin: number): number[][] {
  const seen = new Uint8Array(v.nx * v.nz);
  const out: number[][] = [];
  for (let k = 0; k < v.nz; k++)
    for (let i = iMin; i < v.nx; i++) {
      if (seen[i + v.nx * k] || !v.solid[voxelIndex(v, i, j, k)]) continue;
      const piece: number[] = [];
      const stack = [i + v.nx * k];
      seen[i + v.nx * k] = 1;
      while (stack.length) {
        const c = stack.pop()!;
        piece.push(c);
        const ci = c % v.nx,
          ck = Math.floor(c / v.nx);
        for (const [a, b] of [
          [ci + 1, ck],
          [ci - 1, ck],
          [ci, ck + 1],
          [ci, ck - 1],
        ]) {
          if (a < iMin || b < 0 || a >= v.nx || b >= v.nz) continue;
          const n = a + v.nx * b;
          if (seen[n] || !v.solid[voxelIndex(v, a, j, b)]) continue;
          seen[n] = 1;
          stack.push(n);
        }
      }
      out.push(piece);
    }
  return out;
}

function sliceOf(v: Voxels, j: number, cells: number[]): Slice {
  let x = 0,
    z = 0,
    kMin = Infinity,
    kMax = -Infinity;
  for (const c of cells) {
    const i = c % v.nx,
      k = Math.floor(c / v.nx);
    x += i;
    z += k;
    kMin = Math.min(kMin, k);
    kMax = Math.max(kMax, k);
  }
  const n = cells.length;
  return {
    cells,
    centre: [v.min[0] + (x / n + 0.5) * v.cell, v.min[1] + (j + 0.5) * v.cell, v.min[2] + (z / n + 0.5) * v.cell],
    depth: (kMax - kMin + 1) * v.cell,
  };
}

const lerp3 = (a: Vec3, b: Vec3, t: number): Vec3 => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
  a[2] + (b[2] - a[2]) * t,
];

/** The point of a polyline at arc-length share `t` (0 at its first point). */
function alongPolyline(points: readonly Vec3[], t: number): Vec3 {
  const lengths = [0];
  for (let i = 1; i < points.length; i++)
    lengths.push(lengths[i - 1] + Math.hypot(...([0, 1, 2].map((a) => points[i][a] - points[i - 1][a]) as Vec3)));
  const target = t * lengths[lengths.length - 1];
  for (let i = 1; i < points.length; i++)
    if (lengths[i] >= target) {
      const span = lengths[i] - lengths[i - 1];
      return lerp3(points[i - 1], points[i], span > 0 ? (target - lengths[i - 1]) / span : 0);
    }
  return points[points.length - 1];
}

/** Tuning of the placement, as shares of the height (measured on the generated characters and CesiumMan). */
const HIP_ABOVE_CROTCH = 0.005;
const HIPS_ABOVE_HIP = 0.03;

/** `spine`: the bones between hips and neck (2–4), named as the template names them. */
export function placeHumanoid(v: Voxels, distance: Float32Array, height: number, spine = 2): PlacedJoints {
  const at = new Map<string, Vec3>();
  const confidence = new Map<string, number>();
  const h = v.cell;
  const row = (y: number) => Math.min(v.ny - 1, Math.max(0, Math.floor((y - v.min[1]) / h)));
  const i0 = Math.floor((0 - v.min[0]) / h); // the column holding x = 0
  const yOf = (j: number) => v.min[1] + (j + 0.5) * h;
  const middleSolid = (j: number) => {
    for (let k = 0; k < v.nz; k++)
      if (v.solid[voxelIndex(v, i0, j, k)] || v.solid[voxelIndex(v, i0 - 1, j, k)]) return true;
    return false;
  };

  // Crotch: walking down from the waist, the first height where the middle is empty or, where the thighs
  // touch, only a thin contact (its depth inside well under the waist's).
  const middleDepth = (j: number) => {
    let best = 0;
    for (let k = 0; k < v.nz; k++)
      best = Math.max(best, distance[voxelIndex(v, i0, j, k)], distance[voxelIndex(v, i0 - 1, j, k)]);
    return best;
  };
  const waist = middleDepth(row(0.58 * height));
  let crotch = -1;
  for (let j = row(0.58 * height); j > row(0.2 * height); j--)
    if (!middleSolid(j) || middleDepth(j) < 0.5 * waist) {
      crotch = j;
      break;
    }
  const crotchFound = crotch >= 0;
  if (!crotchFound) crotch = row(0.45 * height);

  // The left leg, slice by slice from the crotch down.
  const leg: Slice[] = [];
  const legCells = new Set<number>();
  let previous: Vec3 | null = null;
  for (let j = crotch; j >= 0; j--) {
    const found = pieces(v, j, i0);
    if (found.length === 0) break;
    const slices = found.map((cells) => sliceOf(v, j, cells));
    const pick = slices.reduce((best, s) => {
      const score = previous ? Math.hypot(s.centre[0] - previous[0], s.centre[2] - previous[2]) : s.centre[0];
      const bestScore = previous
        ? Math.hypot(best.centre[0] - previous[0], best.centre[2] - previous[2])
        : best.centre[0];
      return score < bestScore ? s : best;
    });
    leg.push(pick);
    for (const c of pick.cells) legCells.add(voxelIndex(v, c % v.nx, j, Math.floor(c / v.nx)));
    previous = pick.centre;
  }
  leg.reverse(); // from the floor up

  // Ankle: the lowest slice above the foot that no longer reaches forward over it.
  const footDepth = Math.max(...leg.slice(0, Math.max(1, Math.round((0.06 * height) / h))).map((s) => s.depth));
  let ankleRow = leg.findIndex((s, i) => i > 0 && s.depth < 0.62 * footDepth);
  const ankleFound = ankleRow > 0;
  if (!ankleFound) ankleRow = Math.round((0.045 * height) / h);
  const ankleY = yOf(ankleRow) + 0.006 * height;
  // Where thick thighs touch far down, the crotch seen is too low: a hip is within a standard chart's range.
  const hipY = Math.min(0.55 * height, Math.max(0.4 * height, yOf(crotch) + HIP_ABOVE_CROTCH * height));
  const centreAt = (y: number) => leg[Math.max(0, Math.min(leg.length - 1, row(y)))]?.centre ?? [0.06 * height, y, 0];
  // The leg's centre line from just below the crotch to the ankle, and the hip straight above its top.
  const top = centreAt(yOf(crotch) - 0.03 * height);
  const upperLeg: Vec3 = [top[0], hipY, top[2]];
  const shin = centreAt(ankleY + 0.05 * height);
  const shinUp = centreAt(ankleY + 0.12 * height);
  const slope = (ankleY - shin[1]) / (shinUp[1] - shin[1]);
  const foot: Vec3 = lerp3(shin, shinUp, slope);
  foot[1] = ankleY;
  const line: Vec3[] = [];
  for (let j = row(ankleY); j <= row(top[1]); j++) line.push(centreAt(yOf(j)));
  const lowerLeg = alongPolyline([foot, ...line, upperLeg], 0.5);
  // The toe: forward along the floor, at the front third of the foot.
  let front = -Infinity;
  for (const slice of leg.slice(0, Math.max(1, ankleRow)))
    for (const c of slice.cells) front = Math.max(front, v.min[2] + (Math.floor(c / v.nx) + 1) * h);
  const toe: Vec3 = [
    foot[0],
    0.015 * height,
    Number.isFinite(front) ? foot[2] + 0.8 * (front - foot[2]) : foot[2] + 0.08 * height,
  ];
  at.set('UpperLeg', upperLeg);
  at.set('LowerLeg', lowerLeg);
  at.set('Foot', foot);
  at.set('Toe', toe);
  const legConfidence = crotchFound ? 0.9 : 0.3;
  for (const name of ['UpperLeg', 'LowerLeg']) confidence.set(name, legConfidence);
  confidence.set('Foot', ankleFound ? legConfidence : 0.3);
  confidence.set('Toe', ankleFound ? legConfidence : 0.3);

  // Centre line: per height, the middle of the solid on x = 0 (front to back), and how thick it is.
  const middle = (j: number): { z: number; radius: number } | null => {
    let best = -1,
      zSum = 0,
      n = 0;
    for (let k = 0; k < v.nz; k++) {
      const q = voxelIndex(v, i0, j, k);
      if (!v.solid[q]) continue;
      best = Math.max(best, distance[q]);
      zSum += k;
      n++;
    }
    return n ? { z: v.min[2] + (zSum / n + 0.5) * h, radius: best * h } : null;
  };
  // Neck: the narrowest centre between the shoulders' height and the crown.
  let crown = v.ny - 1;
  while (crown > 0 && !middleSolid(crown)) crown--;
  const crownY = yOf(crown) + 0.5 * h;
  let neckRow = row(0.85 * height),
    narrowest = Infinity;
  for (let j = row(crownY - 0.3 * height); j <= row(crownY - 0.1 * height); j++) {
    const m = middle(j);
    if (m && m.radius < narrowest) {
      narrowest = m.radius;
      neckRow = j;
    }
  }
  const neckNarrow = yOf(neckRow);
  const centre = (y: number): Vec3 => [0, y, middle(row(y))?.z ?? 0];
  const hips = centre(hipY + HIPS_ABOVE_HIP * height);
  const neck = centre(neckNarrow - 0.022 * height);
  const head = centre(neckNarrow + 0.03 * height);
  at.set('Hips', hips);
  // The spine joints at the template's shares of the way from hips to neck, on the centre line.
  const count = spineCount({ spine });
  const spineNames = humanoidJoints({ spine: count })
    .filter((j) => !j.sided)
    .map((j) => j.name)
    .slice(1, 1 + count);
  spineNames.forEach((name, i) => {
    at.set(name, centre(hips[1] + SPINE_SHARES[count][i] * (neck[1] - hips[1])));
    confidence.set(name, legConfidence);
  });
  // The chest as the arms see it: where the two-bone spine puts it, whatever the count.
  const chestPoint = centre(hips[1] + SPINE_SHARES[2][1] * (neck[1] - hips[1]));
  at.set('Neck', neck);
  at.set('Head', head);
  confidence.set('Hips', legConfidence);
  for (const name of ['Neck', 'Head']) confidence.set(name, narrowest < Infinity ? 0.8 : 0.3);

  // Arms: the chest's middle cell is the source of the paths.
  const chestRow = row(chestPoint[1]);
  let source = -1;
  for (let k = 0; k < v.nz; k++) {
    const q = voxelIndex(v, i0, chestRow, k);
    if (v.solid[q] && (source < 0 || distance[q] > distance[source])) source = q;
  }
  if (source < 0) throw new FitError('no-limbs', 'the body has no chest on its mirror plane');
  const geodesic = shortestPaths(v, source);
  let tip = -1;
  const minY = row(ankleY);
  for (let q = 0; q < v.solid.length; q++) {
    if (!v.solid[q] || !Number.isFinite(geodesic.cost[q])) continue;
    const i = q % v.nx,
      j = Math.floor(q / v.nx) % v.ny;
    if (i <= i0 + 1 || j < minY || legCells.has(q)) continue;
    if (tip < 0 || geodesic.cost[q] > geodesic.cost[tip]) tip = q;
  }
  const medial = shortestPaths(v, source, medialWeight(distance));
  const cells = pathTo(medial, tip); // from the tip to the chest
  const points = cells.map((c) => cellCentre(v, c));
  const radii = cells.map((c) => distance[c] * h);
  const smooth = points.map((_, i) => {
    const s: Vec3 = [0, 0, 0];
    let n = 0;
    for (let d = -2; d <= 2; d++) {
      const p = points[Math.max(0, Math.min(points.length - 1, i + d))];
      s[0] += p[0];
      s[1] += p[1];
      s[2] += p[2];
      n++;
    }
    return [s[0] / n, s[1] / n, s[2] / n] as Vec3;
  });
  const arc = [0];
  for (let i = 1; i < smooth.length; i++)
    arc.push(
      arc[i - 1] +
        Math.hypot(smooth[i][0] - smooth[i - 1][0], smooth[i][1] - smooth[i - 1][1], smooth[i][2] - smooth[i - 1][2]),
    );
  const indexAt = (s: number) =>
    Math.max(
      0,
      arc.findIndex((a) => a >= s),
    );
  // Wrist: the narrowest point 0.05–0.16 of the height behind the tip.
  let thinnest = Infinity;
  for (let i = indexAt(0.07 * height); i <= indexAt(0.15 * height); i++) thinnest = Math.min(thinnest, radii[i]);
  const thin: number[] = [];
  for (let i = indexAt(0.07 * height); i <= indexAt(0.15 * height); i++)
    if (radii[i] <= thinnest + 0.25 * h) thin.push(i);
  const wrist = thin.length ? thin[0] : indexAt(0.1 * height);
  // Shoulder: the first point past the elbow's reach whose x is within the torso's side.
  const torsoSide = (() => {
    const m = middle(chestRow);
    let i = i0;
    const kz = m ? Math.floor((m.z - v.min[2]) / h) : 0;
    while (i < v.nx && v.solid[voxelIndex(v, i, row(hipY + 0.1 * height), kz)]) i++;
    return v.min[0] + i * h;
  })();
  let shoulder = cells.length - 1;
  for (let i = wrist; i < cells.length; i++)
    if (smooth[i][0] <= torsoSide) {
      shoulder = i;
      break;
    }
  // A limb reaches far from the chest for the body's thickness; a blob (a sphere, a box) does not.
  const reach = geodesic.cost[tip] / Math.max(1e-9, distance[source]);
  if (!(reach > 2.5)) throw new FitError('no-limbs', 'no arms or legs found: the mesh does not look like a humanoid');
  const elbow = indexAt(arc[wrist] + 0.47 * (arc[shoulder] - arc[wrist]));
  at.set('Hand', smooth[wrist]);
  at.set('LowerArm', smooth[elbow]);
  // An arm lowered to an A-pose meets the torso's side below the shoulder: the shoulder is at least as high
  // as a little under the neck.
  const upperArm: Vec3 = [
    smooth[shoulder][0],
    Math.max(smooth[shoulder][1], neck[1] - 0.035 * height),
    smooth[shoulder][2],
  ];
  at.set('UpperArm', upperArm);
  at.set('Shoulder', [0.25 * upperArm[0], upperArm[1] - 0.01 * height, chestPoint[2]]);
  for (const name of ['Hand', 'LowerArm', 'UpperArm', 'Shoulder']) confidence.set(name, 0.8);
  return { at, confidence, handTip: points[0] };
}
