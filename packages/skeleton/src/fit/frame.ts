// The character's own frame: up is +Y (glTF's convention), the mirror plane is found from the mesh, and the
// fit works with x = distance from the mirror plane (the character's left positive), y = height above the
// lowest point, z = forward. A symmetric solid's mirror normal is one of its principal horizontal axes (PCA);
// which one, and its exact angle and offset, is chosen by reflecting the solid onto itself.
import { cellAt, cellCentre, voxelize, type FitSurface } from './voxels';

export type Vec3 = [number, number, number];

export interface CharacterFrame {
  /** World point of the frame's origin: on the mirror plane, at the height of the lowest vertex. */
  readonly origin: Vec3;
  /** Unit axes in world space: x (the mirror plane's normal, the character's left), y (up), z (forward). */
  readonly x: Vec3;
  readonly y: Vec3;
  readonly z: Vec3;
  /** Share of the solid that lands inside itself when mirrored (1 for a perfectly symmetric body). */
  readonly symmetry: number;
}

export function toFrame(frame: CharacterFrame, x: number, y: number, z: number, out: number[]): void {
  const dx = x - frame.origin[0],
    dy = y - frame.origin[1],
    dz = z - frame.origin[2];
  out[0] = dx * frame.x[0] + dy * frame.x[1] + dz * frame.x[2];
  out[1] = dx * frame.y[0] + dy * frame.y[1] + dz * frame.y[2];
  out[2] = dx * frame.z[0] + dy * frame.z[1] + dz * frame.z[2];
}

export function fromFrame(frame: CharacterFrame, p: readonly number[]): Vec3 {
  const { origin: o, x, y, z } = frame;
  return [
    o[0] + p[0] * x[0] + p[1] * y[0] + p[2] * z[0],
    o[1] + p[0] * x[1] + p[1] * y[1] + p[2] * z[1],
    o[2] + p[0] * x[2] + p[1] * y[2] + p[2] * z[2],
  ];
}

/** Which way the character faces: 'auto' reads it from the feet, else keeps the forward nearer +Z. */
export type FitFacing = 'auto' | '+Z' | '-Z' | '+X' | '-X';

export function findFrame(
  surfaces: readonly FitSurface[],
  min: Vec3,
  max: Vec3,
  facing: FitFacing = 'auto',
  kind: 'humanoid' | 'quadruped' = 'humanoid',
): CharacterFrame {
  const height = max[1] - min[1];
  const extent = Math.max(max[0] - min[0], max[2] - min[2], height);
  const voxels = voxelize(surfaces, min, max, extent / 72);
  const centres: Vec3[] = [];
  for (let q = 0; q < voxels.solid.length; q++) if (voxels.solid[q]) centres.push(cellCentre(voxels, q));
  if (centres.length === 0) throw new Error('the mesh encloses no volume');
  const step = Math.max(1, Math.floor(centres.length / 6000));
  const sample = centres.filter((_, i) => i % step === 0);
  // Centroid and horizontal covariance of the solid.
  let cx = 0,
    cz = 0;
  for (const p of centres) {
    cx += p[0];
    cz += p[2];
  }
  cx /= centres.length;
  cz /= centres.length;
  let sxx = 0,
    sxz = 0,
    szz = 0;
  for (const p of centres) {
    sxx += (p[0] - cx) ** 2;
    sxz += (p[0] - cx) * (p[2] - cz);
    szz += (p[2] - cz) ** 2;
  }
  const principal = 0.5 * Math.atan2(2 * sxz, sxx - szz); // angle of the major axis from +X, about -Y
  const score = (angle: number, offset: number) => {
    const nx = Math.cos(angle),
      nz = Math.sin(angle);
    let inside = 0;
    for (const p of sample) {
      const d = 2 * (p[0] * nx + p[2] * nz - offset);
      const c = cellAt(voxels, p[0] - d * nx, p[1], p[2] - d * nz);
      if (c >= 0 && voxels.solid[c]) inside++;
    }
    return inside / sample.length;
  };
  // Each principal axis is refined in angle and offset before they are compared: an unrefined mirror lands a
  // fraction of a cell off, which on thin slanted arms (an A-pose) loses more than a front-to-back mirror does.
  const refine = (start: number) => {
    let best = { angle: start, offset: 0, score: -1 };
    const consider = (angle: number, offset = cx * Math.cos(angle) + cz * Math.sin(angle)) => {
      const s = score(angle, offset);
      if (s > best.score) best = { angle, offset, score: s };
    };
    consider(start);
    for (let i = 0; i < 2; i++) {
      const around = best.angle;
      for (let a = -6; a <= 6; a++) consider(around + (a * Math.PI) / 180 / (i + 1));
    }
    const around = best.offset;
    for (let d = -4; d <= 4; d++) consider(best.angle, around + (d * voxels.cell) / 4);
    return best;
  };
  // A body is wider than it is deep: the major axis is the mirror normal unless the other mirrors the solid
  // clearly better (a character symmetric front to back as well, as capsule figures are, ties).
  const major = refine(principal),
    minor = refine(principal + Math.PI / 2);
  const best = minor.score > major.score + 0.02 ? minor : major;

  let nx = Math.cos(best.angle),
    nz = Math.sin(best.angle);
  // Forward is x × up = (-nz, 0, nx). Turn to the asked facing, or to the one nearer +Z.
  const wanted: Record<Exclude<FitFacing, 'auto'>, Vec3> = {
    '+Z': [0, 0, 1],
    '-Z': [0, 0, -1],
    '+X': [1, 0, 0],
    '-X': [-1, 0, 0],
  };
  // Auto: a humanoid faces the way its feet point (the floor's slice of the solid reaches farther forward
  // than the shins above it: toes lead, heels barely trail), a quadruped the way its head is (the higher end);
  // else the side nearer +Z.
  const lead = kind === 'humanoid' ? feetLead : headLead;
  const feet = facing === 'auto' ? lead(centres, -nz, nx, min[1], height) : 0;
  const target =
    facing === 'auto' ? (feet !== 0 ? ([-nz * feet, 0, nx * feet] as Vec3) : wanted['+Z']) : wanted[facing];
  if (-nz * target[0] + nx * target[2] < 0) {
    nx = -nx;
    nz = -nz;
  }
  const offset = best.offset * (nx * Math.cos(best.angle) + nz * Math.sin(best.angle));
  // The origin: the point of the plane nearest the centroid, at the floor.
  const along = cx * nx + cz * nz - offset;
  return {
    origin: [cx - along * nx, min[1], cz - along * nz],
    x: [nx, 0, nz],
    y: [0, 1, 0],
    z: [-nz, 0, nx],
    symmetry: best.score,
  };
}

/**
 * Which way along the horizontal direction (fx, 0, fz) the feet point: +1, -1, or 0 when the solid does not
 * say (no clear feet: a robe, a blob). The floor slice's centre against the shins' centre, as a share of the
 * height; a foot puts it a few per cent ahead (half a per cent is enough: the box-centred grid can cut a
 * foot a cell shorter than the next grid phase would).
 */
function feetLead(centres: readonly Vec3[], fx: number, fz: number, floor: number, height: number): number {
  let footSum = 0,
    footCount = 0,
    shinSum = 0,
    shinCount = 0;
  for (const p of centres) {
    const y = (p[1] - floor) / height;
    const along = p[0] * fx + p[2] * fz;
    if (y < 0.035) {
      footSum += along;
      footCount++;
    } else if (y > 0.1 && y < 0.2) {
      shinSum += along;
      shinCount++;
    }
  }
  if (footCount < 4 || shinCount < 4) return 0;
  const lead = (footSum / footCount - shinSum / shinCount) / height;
  return Math.abs(lead) < 0.005 ? 0 : Math.sign(lead);
}

/**
 * Which end of a quadruped along (fx, 0, fz) is its head: the end whose top stands clearly higher (the head
 * is carried above the back, a tail hangs at or below it); 0 when the ends are about as high.
 */
function headLead(centres: readonly Vec3[], fx: number, fz: number, floor: number, height: number): number {
  let lo = Infinity,
    hi = -Infinity;
  for (const p of centres) {
    const along = p[0] * fx + p[2] * fz;
    lo = Math.min(lo, along);
    hi = Math.max(hi, along);
  }
  let front = floor,
    back = floor;
  for (const p of centres) {
    const t = (p[0] * fx + p[2] * fz - lo) / (hi - lo || 1);
    if (t > 0.8) front = Math.max(front, p[1]);
    else if (t < 0.2) back = Math.max(back, p[1]);
  }
  const lead = (front - back) / height;
  return Math.abs(lead) < 0.1 ? 0 : Math.sign(lead);
}

/** The same frame turned half a turn about up (the character faces the other way). */
export function turned(frame: CharacterFrame): CharacterFrame {
  return {
    ...frame,
    x: [-frame.x[0], -frame.x[1], -frame.x[2]],
    z: [-frame.z[0], -frame.z[1], -frame.z[2]],
  };
}
