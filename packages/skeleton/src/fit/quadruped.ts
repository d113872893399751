// Where a quadruped's joints are, in the character's frame (x left, y up, z forward, mirror plane x = 0,
// feet at y = 0). The left legs are the two pieces of the low horizontal slices on the left, followed up
// until they join the body; the spine is the middle of the body's slices across z between the legs; the
// head and the tail are the body's front and back ends on the centre line.
import type { Vec3 } from './frame';
import { FitError } from './errors';
import type { PlacedJoints } from './humanoid';
import { voxelIndex, type Voxels } from './voxels';

interface Piece {
  readonly x: number;
  readonly z: number;
  readonly zMin: number;
  readonly zMax: number;
  readonly count: number;
}

function leftPieces(v: Voxels, j: number, i0: number): Piece[] {
  const seen = new Uint8Array(v.nx * v.nz);
  const out: Piece[] = [];
  for (let k = 0; k < v.nz; k++)
    for (let i = i0; i < v.nx; i++) {
      if (seen[i + v.nx * k] || !v.solid[voxelIndex(v, i, j, k)]) continue;
      let sx = 0,
        sz = 0,
        n = 0,
        zMin = Infinity,
        zMax = -Infinity;
      const stack = [i + v.nx * k];
      seen[i + v.nx * k] = 1;
      while (stack.length) {
        const c = stack.pop()!;
        const ci = c % v.nx,
          ck = Math.floor(c / v.nx);
        sx += ci;
        sz += ck;
        n++;
        zMin = Math.min(zMin, ck);
        zMax = Math.max(zMax, ck);
        for (const [a, b] of [
          [ci + 1, ck],
          [ci - 1, ck],
          [ci, ck + 1],
          [ci, ck - 1],
        ]) {
          if (a < i0 || b < 0 || a >= v.nx || b >= v.nz || seen[a + v.nx * b]) continue;
          if (!v.solid[voxelIndex(v, a, j, b)]) continue;
          seen[a + v.nx * b] = 1;
          stack.push(a + v.nx * b);
        }
      }
      const h = v.cell;
      out.push({
        x: v.min[0] + (sx / n + 0.5) * h,
        z: v.min[2] + (sz / n + 0.5) * h,
        zMin: v.min[2] + zMin * h,
        zMax: v.min[2] + (zMax + 1) * h,
        count: n,
      });
    }
  return out;
}

/** The template's leg top over its back height (0.48 / 0.55). */
const LEG_TOP_SHARE = 0.875;
/** The neck joint's share of the way from the chest to the skull base. */
const NECK_SHARE = 0.55;

export function placeQuadruped(v: Voxels, distance: Float32Array, height: number): PlacedJoints {
  const at = new Map<string, Vec3>();
  const confidence = new Map<string, number>();
  const h = v.cell;
  const i0 = Math.floor((0 - v.min[0]) / h);
  const yOf = (j: number) => v.min[1] + (j + 0.5) * h;
  const row = (y: number) => Math.min(v.ny - 1, Math.max(0, Math.floor((y - v.min[1]) / h)));

  // Legs: at a tenth of the height the left side shows two pieces, the front and back feet's legs.
  const start = row(0.15 * height);
  const feet = leftPieces(v, start, i0)
    .sort((a, b) => b.count - a.count)
    .slice(0, 2)
    .sort((a, b) => b.z - a.z);
  if (feet.length < 2) throw new FitError('no-limbs', 'no four legs found: the mesh does not look like a quadruped');
  const legs = feet.map((foot) => {
    const track: Piece[] = [foot];
    for (let j = start + 1; j < v.ny; j++) {
      const last = track[track.length - 1];
      const next = leftPieces(v, j, i0).find((p) => p.zMax > last.zMin && p.zMin < last.zMax);
      // The leg ends where its piece reaches much farther along the body than the leg is thick.
      if (!next || next.zMax - next.zMin > 2.2 * (foot.zMax - foot.zMin)) break;
      track.push(next);
    }
    return { track, top: start + track.length - 1 };
  });
  const bodyMiddle = (k: number): { y: number; top: number; bottom: number } | null => {
    let lo = -1,
      hi = -1;
    for (let j = 0; j < v.ny; j++)
      if (v.solid[voxelIndex(v, i0, j, k)] && distance[voxelIndex(v, i0, j, k)] > 0) {
        if (lo < 0) lo = j;
        hi = j;
      }
    // The spine runs in the upper part of the body, over its middle.
    return lo < 0 ? null : { y: yOf(lo) + 0.62 * (yOf(hi) - yOf(lo)), top: yOf(hi), bottom: yOf(lo) };
  };
  const kOf = (z: number) => Math.min(v.nz - 1, Math.max(0, Math.floor((z - v.min[2]) / h)));
  const names = ['Front', 'Back'] as const;
  const shoulders: Vec3[] = [];
  const pieceAt = (track: Piece[], y: number) => track[Math.max(0, Math.min(track.length - 1, row(y) - start))];
  legs.forEach((leg, n) => {
    const topPiece = leg.track[leg.track.length - 1];
    const body = bodyMiddle(kOf(topPiece.z));
    // The leg's top joint (shoulder or hip) at the template's share of the back's height above the ground
    // (0.48 of 0.55): a leg meets the body at its underside, but the joint sits deep inside it (the Fox's
    // artist put it there too), whatever the body's depth.
    const upperY = body ? Math.max(yOf(leg.top), LEG_TOP_SHARE * body.y) : yOf(leg.top);
    const upper: Vec3 = [topPiece.x, upperY, topPiece.z];
    const footPiece = leg.track[Math.min(leg.track.length - 1, 1)];
    const foot: Vec3 = [footPiece.x, 0.06 * height, footPiece.z];
    // The knee halfway down, on the leg's own centre line at that height (a hind leg slants, so the middle
    // of its tracked piece is not at the knee's height).
    const kneeY = (upper[1] + foot[1]) / 2;
    const knee = pieceAt(leg.track, kneeY);
    const lower: Vec3 = [knee.x, kneeY, knee.z];
    at.set(`${names[n]}UpperLeg`, upper);
    at.set(`${names[n]}LowerLeg`, lower);
    at.set(`${names[n]}Foot`, foot);
    shoulders.push(upper);
    for (const part of ['UpperLeg', 'LowerLeg', 'Foot']) confidence.set(`${names[n]}${part}`, 0.7);
  });
  const [front, back] = shoulders;
  const spineAt = (z: number): Vec3 => [0, bodyMiddle(kOf(z))?.y ?? front[1], z];
  const hips = spineAt(back[2]);
  const chest = spineAt(front[2]);
  at.set('Hips', hips);
  at.set('Chest', chest);
  at.set('Spine', spineAt((hips[2] + chest[2]) / 2));
  // Head and tail: the farthest solid on the centre line ahead of the chest and behind the hips.
  let noseK = kOf(chest[2]),
    tailK = kOf(hips[2]);
  for (let k = noseK; k < v.nz; k++) if (bodyMiddle(k)) noseK = k;
  for (let k = tailK; k >= 0; k--) if (bodyMiddle(k)) tailK = k;
  const zOf = (k: number) => v.min[2] + (k + 0.5) * h;
  // The skull base under the crown: the first slice ahead of the chest whose top is within a cell of the
  // highest (a long snout or ears put a fixed share of the reach too far forward); the neck between it and
  // the chest, a little nearer the head.
  let crown = -Infinity;
  for (let k = kOf(chest[2]); k <= noseK; k++) crown = Math.max(crown, bodyMiddle(k)?.top ?? -Infinity);
  let crownK = kOf(chest[2]);
  while (crownK < noseK && (bodyMiddle(crownK)?.top ?? -Infinity) < crown - h) crownK++;
  const headZ = zOf(crownK);
  const neckZ = chest[2] + NECK_SHARE * (headZ - chest[2]);
  at.set('Neck', [0, bodyMiddle(kOf(neckZ))?.y ?? chest[1], neckZ]);
  at.set('Head', [0, bodyMiddle(kOf(headZ))?.y ?? chest[1], headZ]);
  const tailReach = hips[2] - zOf(tailK);
  const tailZ = hips[2] - 0.3 * tailReach,
    tail1Z = hips[2] - 0.7 * tailReach;
  at.set('Tail', [0, bodyMiddle(kOf(tailZ))?.y ?? hips[1], tailZ]);
  at.set('Tail.001', [0, bodyMiddle(kOf(tail1Z))?.y ?? hips[1], tail1Z]);
  for (const name of ['Hips', 'Spine', 'Chest', 'Neck', 'Head', 'Tail', 'Tail.001']) confidence.set(name, 0.6);
  return { at, confidence };
}
