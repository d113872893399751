// Automatic skeleton fitting: the template's joints placed inside a character from its meshes alone (or from
// a few markers). Pure and synchronous: plain data in, plain data out, so it runs in a Web Worker as it is.
import { boundingBox } from '../mesh/bounds';
import { findFrame, fromFrame, toFrame, type CharacterFrame, type FitFacing, type Vec3 } from './frame';
import { placeHumanoid, type PlacedJoints } from './humanoid';
import { placeQuadruped } from './quadruped';
import { distanceToOutside, voxelize, type FitSurface } from './voxels';
import { pullInside } from './inside';
import { FitError } from './errors';
import { placeFingers } from './fingers';
import { humanoidJoints, type HumanoidOptions } from '../templates/humanoid';

export { FitError };

export type FitKind = 'humanoid' | 'quadruped';

/** Mixamo's markers: where the user says these are (world space; either side, the other is mirrored). */
export interface FitMarkers {
  readonly chin?: Vec3;
  readonly groin?: Vec3;
  readonly wristL?: Vec3;
  readonly wristR?: Vec3;
  readonly elbowL?: Vec3;
  readonly elbowR?: Vec3;
  readonly kneeL?: Vec3;
  readonly kneeR?: Vec3;
}

export interface FitOptions extends HumanoidOptions {
  /** Which way the character faces; by default the side of the mirror plane nearer +Z. */
  readonly facing?: FitFacing;
  /** Grid cells along the height (default 96): finer is slower and a little more exact. */
  readonly resolution?: number;
  readonly markers?: FitMarkers;
  /** Called with a share of the work done (0–1). */
  readonly onProgress?: (done: number) => void;
}

export interface FittedJoint {
  readonly name: string;
  readonly parent: string | null;
  /** World-space joint position. */
  readonly at: Vec3;
  /** 0 (a guess by proportion) … 1 (clearly seen in the mesh, or placed by a marker). */
  readonly confidence: number;
}

export interface SkeletonFit {
  readonly kind: FitKind;
  /** Parents before children, in the template's order and with its names. */
  readonly joints: readonly FittedJoint[];
  readonly frame: CharacterFrame;
  /** Feet (lowest point) to the top, along up. */
  readonly height: number;
}

/** The quadruped template's bones: centre bones, then each left bone and its right twin (`.L`, `.R`). */
const QUADRUPED: readonly [string, string | null, boolean][] = [
  ['Hips', null, false],
  ['Spine', 'Hips', false],
  ['Chest', 'Spine', false],
  ['Neck', 'Chest', false],
  ['Head', 'Neck', false],
  ['Tail', 'Hips', false],
  ['Tail.001', 'Tail', false],
  ['FrontUpperLeg', 'Chest', true],
  ['FrontLowerLeg', 'FrontUpperLeg', true],
  ['FrontFoot', 'FrontLowerLeg', true],
  ['BackUpperLeg', 'Hips', true],
  ['BackLowerLeg', 'BackUpperLeg', true],
  ['BackFoot', 'BackLowerLeg', true],
];

/** Fits the template of `kind` to the surfaces (world space, rest pose; all parts of the character). */
export function fitSkeleton(surfaces: readonly FitSurface[], kind: FitKind, options: FitOptions = {}): SkeletonFit {
  const progress = options.onProgress ?? (() => {});
  const parts = surfaces.filter((s) => s.positions.length >= 9);
  if (parts.length === 0) throw new FitError('no-mesh', 'there is no mesh to fit a skeleton to');
  const boxes = parts.map((s) => boundingBox(s.positions));
  const min: Vec3 = [0, 1, 2].map((a) => Math.min(...boxes.map((b) => b.min[a]))) as Vec3;
  const max: Vec3 = [0, 1, 2].map((a) => Math.max(...boxes.map((b) => b.max[a]))) as Vec3;
  const size = [0, 1, 2].map((a) => max[a] - min[a]);
  const largest = Math.max(...size);
  if (!(largest > 0) || Math.min(...size) < 1e-3 * largest)
    throw new FitError('flat', 'the mesh is flat: a skeleton needs a body with volume');

  const frame = findFrame(parts, min, max, options.facing ?? 'auto', kind);
  progress(0.2);
  // The box in the frame, then the solid on a finer grid there.
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity],
    p = [0, 0, 0];
  for (const s of parts)
    for (let v = 0; v + 2 < s.positions.length; v += 3) {
      toFrame(frame, s.positions[v], s.positions[v + 1], s.positions[v + 2], p);
      for (let a = 0; a < 3; a++) {
        lo[a] = Math.min(lo[a], p[a]);
        hi[a] = Math.max(hi[a], p[a]);
      }
    }
  const height = hi[1] - lo[1];
  const resolution = options.resolution ?? 96;
  // At most ~400k cells, whatever the box's shape: a wide or deep body gets coarser cells.
  const volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  const cell = Math.max(height / resolution, Math.cbrt(volume / 4e5));
  const voxels = voxelize(parts, lo as Vec3, hi as Vec3, cell, (x, y, z, out) => toFrame(frame, x, y, z, out));
  progress(0.5);
  const distance = distanceToOutside(voxels);
  let solidCells = 0;
  for (const s of voxels.solid) solidCells += s;
  if (solidCells < 50) throw new FitError('flat', 'the mesh encloses almost no volume');
  const placed =
    kind === 'humanoid'
      ? placeHumanoid(voxels, distance, height, options.spine)
      : placeQuadruped(voxels, distance, height);
  progress(0.8);
  pullInside(placed, voxels, distance);
  applyMarkers(placed, frame, options.markers);
  // Fingers on a grid of their own, from the (possibly marked) wrist: the body's grid is too coarse for them.
  if (kind === 'humanoid' && placed.handTip && (options.fingers ?? 0) > 0) {
    // Each hand on its own: a mirror plane a fraction of a degree off puts a mirrored finger beside the real
    // one. The right hand is read in the mirrored frame, where it is a left hand at the same place.
    const mirrored: CharacterFrame = { ...frame, x: [-frame.x[0], -frame.x[1], -frame.x[2]] };
    const wrist = placed.at.get('Hand')!;
    placed.ownSide = new Map();
    for (const [suffix, sideFrame] of [
      ['.L', frame],
      ['.R', mirrored],
    ] as const) {
      const fingers = placeFingers(parts, sideFrame, wrist, placed.handTip, options.fingers!, height);
      for (const [name, p] of fingers.at) {
        placed.at.set(name, p);
        placed.ownSide.set(name + suffix, fromFrame(sideFrame, p));
      }
      for (const [name, c] of fingers.confidence)
        placed.confidence.set(name, Math.min(c, placed.confidence.get(name) ?? 1));
    }
  }
  progress(0.95);

  const bones: readonly [string, string | null, boolean][] =
    kind === 'humanoid' ? humanoidJoints(options).map((j) => [j.name, j.parent, j.sided]) : QUADRUPED;
  const joints: FittedJoint[] = [];
  for (const [name, parent, sided] of bones) {
    const local = placed.at.get(name);
    if (!local) throw new FitError('no-limbs', `no place found for ${name}`);
    const confidence = placed.confidence.get(name) ?? 0.5;
    if (!sided) {
      joints.push({ name, parent, at: fromFrame(frame, [0, local[1], local[2]]), confidence });
      continue;
    }
    for (const [suffix, sign] of [
      ['.L', 1],
      ['.R', -1],
    ] as const) {
      const parentName = parent === null ? null : bones.find((b) => b[0] === parent)![2] ? parent + suffix : parent;
      const marked = placed.marked?.get(name + suffix) ?? placed.ownSide?.get(name + suffix);
      joints.push({
        name: name + suffix,
        parent: parentName,
        at: marked ?? fromFrame(frame, [sign * local[0], local[1], local[2]]),
        confidence,
      });
    }
  }
  progress(1);
  return { kind, joints: order(joints), frame, height };
}

/** Parents before children: the template's order already is, except that twins follow their parents. */
function order(joints: FittedJoint[]): FittedJoint[] {
  const placed = new Set<string>();
  const out: FittedJoint[] = [];
  let rest = joints;
  while (rest.length) {
    const next = rest.filter((j) => j.parent === null || placed.has(j.parent));
    for (const j of next) {
      placed.add(j.name);
      out.push(j);
    }
    rest = rest.filter((j) => !placed.has(j.name));
    if (next.length === 0) break;
  }
  return out;
}

/** Markers override the joints they mark (in the frame; a marked side's twin follows as its mirror). */
function applyMarkers(placed: PlacedJoints, frame: CharacterFrame, markers?: FitMarkers) {
  if (!markers) return;
  const local = (p: Vec3): Vec3 => {
    const out = [0, 0, 0];
    toFrame(frame, p[0], p[1], p[2], out);
    return out as Vec3;
  };
  const marked = new Map<string, Vec3>();
  const centre = (name: string, p?: Vec3) => {
    if (!p) return;
    const q = local(p);
    placed.at.set(name, [0, q[1], q[2]]);
    placed.confidence.set(name, 1);
  };
  centre('Head', markers.chin);
  if (markers.groin) {
    const g = local(markers.groin);
    const hips = placed.at.get('Hips')!;
    const lift = g[1] - hips[1];
    placed.at.set('Hips', [0, g[1], g[2]]);
    const upperLeg = placed.at.get('UpperLeg');
    if (upperLeg) placed.at.set('UpperLeg', [upperLeg[0], upperLeg[1] + lift, upperLeg[2]]);
    placed.confidence.set('Hips', 1);
  }
  const sided = (name: string, left?: Vec3, right?: Vec3) => {
    if (!left && !right) return;
    const l = left ? local(left) : null,
      r = right ? local(right) : null;
    // The centre-line copy the mirror uses: the marked left, else the mirrored right.
    const use = l ?? [-r![0], r![1], r![2]];
    placed.at.set(name, use);
    placed.confidence.set(name, 1);
    if (left) marked.set(name + '.L', left);
    if (right) marked.set(name + '.R', right);
  };
  sided('Hand', markers.wristL, markers.wristR);
  sided('LowerArm', markers.elbowL, markers.elbowR);
  sided('LowerLeg', markers.kneeL, markers.kneeR);
  placed.marked = marked;
}
