// Procedural test characters for the skeleton fit (tests and `npm run bench -- autorig`): a humanoid or a
// quadruped built as a smooth union of tapered capsules around a known skeleton, meshed into one closed skin
// by surface nets. Random height, proportions, thickness, T- to A-pose, stance, slight bends, position and a
// small turn about the up axis; the joint centres are the truth the fit is scored against.
import type { Primitive } from '../src/mesh/mesh.types';
import { fingersOf } from '../src/templates/humanoid';

export type V3 = [number, number, number];

export interface CharacterOptions {
  /** Seed of the random proportions (same seed, same character). */
  readonly seed?: number;
  /** Arm angle below the horizontal in degrees: 0 is a T-pose, 45 an A-pose. Random 0–45 by default. */
  readonly armDrop?: number;
  /** Grid cells along the height: ~64 for tests, ~150 gives ~30k vertices. */
  readonly resolution?: number;
  /** Character height (feet to crown) in metres; random 1.2–2.2 by default. */
  readonly height?: number;
  /** Kind of character; humanoid by default. */
  readonly kind?: 'humanoid' | 'quadruped';
  /** Humanoid fingers per hand (0: a mitten; 1–5 as the template names them, spread apart). Default 0. */
  readonly fingers?: number;
}

export interface Character {
  readonly primitive: Primitive;
  /** Truth: joint centres by template bone name, in the mesh's space. */
  readonly joints: ReadonlyMap<string, V3>;
  readonly height: number;
  /** The mirror plane: unit normal (the character's left) and a point on it. */
  readonly mirrorNormal: V3;
  readonly mirrorPoint: V3;
}

/** Mulberry32: a small seeded generator, so a character is the same on every run. */
function random(seed: number): (lo: number, hi: number) => number {
  let a = seed >>> 0 || 1;
  return (lo, hi) => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    const u = ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    return lo + (hi - lo) * u;
  };
}

interface Capsule {
  readonly a: V3;
  readonly b: V3;
  readonly ra: number;
  readonly rb: number;
}

const add = (p: V3, q: V3): V3 => [p[0] + q[0], p[1] + q[1], p[2] + q[2]];
const scale = (p: V3, s: number): V3 => [p[0] * s, p[1] * s, p[2] * s];
const mirrorX = (p: V3): V3 => [-p[0], p[1], p[2]];
const lerp = (p: V3, q: V3, t: number): V3 => [
  p[0] + (q[0] - p[0]) * t,
  p[1] + (q[1] - p[1]) * t,
  p[2] + (q[2] - p[2]) * t,
];

/** A humanoid 1 unit tall in canonical space: feet on y = 0, facing +Z, left on +X. */
function humanoid(rand: (lo: number, hi: number) => number, armDrop: number, fingers = 0) {
  const k = rand(0.85, 1.2); // thickness
  const hipY = rand(0.47, 0.52);
  const hipX = rand(0.05, 0.058);
  const ankleY = rand(0.04, 0.05);
  const stance = (rand(0, 8) * Math.PI) / 180;
  const kneeBend = rand(0, 0.02);
  const neckY = rand(0.8, 0.84);
  const shoulderY = neckY - rand(0.025, 0.04);
  const shoulderX = rand(0.1, 0.13);
  const upper = rand(0.15, 0.18);
  const fore = rand(0.13, 0.15);
  const hand = rand(0.08, 0.1);
  const elbowBend = (rand(0, 15) * Math.PI) / 180;
  const drop = (armDrop * Math.PI) / 180;

  const joints = new Map<string, V3>();
  const hips: V3 = [0, hipY + 0.03, 0];
  const neck: V3 = [0, neckY, 0];
  joints.set('Hips', hips);
  joints.set('Spine', lerp(hips, neck, 0.3));
  joints.set('Chest', lerp(hips, neck, 0.63));
  joints.set('Neck', neck);
  const head: V3 = [0, neckY + rand(0.045, 0.055), 0.005];
  joints.set('Head', head);
  const headRadius = rand(0.06, 0.068);
  const crown = head[1] + 0.05 + headRadius;

  const upperLeg: V3 = [hipX, hipY, 0];
  const legLength = hipY - ankleY;
  const down: V3 = [Math.sin(stance), -Math.cos(stance), 0];
  const kneeT = rand(0.48, 0.52);
  const lowerLeg = add(add(upperLeg, scale(down, legLength * kneeT)), [0, 0, kneeBend]);
  const foot = add(upperLeg, scale(down, legLength));
  const toe = add(foot, [0, -foot[1] + 0.018, rand(0.08, 0.09)]);
  const shoulder: V3 = [0.03, shoulderY - 0.01, 0];
  const upperArm: V3 = [shoulderX, shoulderY, 0];
  const armDir: V3 = [Math.cos(drop), -Math.sin(drop), 0];
  const lowerArm = add(upperArm, scale(armDir, upper));
  const foreDir: V3 = [
    Math.cos(drop) * Math.cos(elbowBend),
    -Math.sin(drop) * Math.cos(elbowBend),
    Math.sin(elbowBend),
  ];
  const handJoint = add(lowerArm, scale(foreDir, fore));
  const handTip = add(handJoint, scale(foreDir, hand));
  const left: [string, V3][] = [
    ['Shoulder', shoulder],
    ['UpperArm', upperArm],
    ['LowerArm', lowerArm],
    ['Hand', handJoint],
    ['UpperLeg', upperLeg],
    ['LowerLeg', lowerLeg],
    ['Foot', foot],
    ['Toe', toe],
  ];

  const heel = add(foot, [0, -foot[1] + 0.024 * k, -0.035]);
  const sideCapsules: Capsule[] = [
    { a: [hipX * 0.6, hipY + 0.03, 0], b: [0.07, neckY - 0.06, -0.005], ra: 0.085 * k, rb: 0.08 * k },
    { a: shoulder, b: upperArm, ra: 0.045 * k, rb: 0.045 * k },
    { a: upperArm, b: lowerArm, ra: 0.042 * k, rb: 0.032 * k },
    { a: lowerArm, b: handJoint, ra: 0.032 * k, rb: 0.022 * k },
    { a: add(upperLeg, [0, 0.03, 0]), b: lowerLeg, ra: 0.058 * k, rb: 0.042 * k },
    { a: lowerLeg, b: foot, ra: 0.042 * k, rb: 0.03 * k },
    { a: heel, b: add(toe, [0, 0.004, 0.015]), ra: 0.024 * k, rb: 0.018 * k },
  ];
  // The hand: a mitten, or a palm with fingers (their truth joints added to the left list).
  const hands = fingers > 0 ? fingeredHand(handJoint, foreDir, hand, fingers) : null;
  if (hands) {
    sideCapsules.push(...hands.palm);
    for (const [name, at] of hands.joints) left.push([name, at]);
  } else
    sideCapsules.push({
      a: add(handJoint, scale(foreDir, 0.025)),
      b: add(handTip, scale(foreDir, -0.025)),
      ra: 0.027,
      rb: 0.024,
    });
  for (const [name, at] of left) {
    joints.set(`${name}.L`, at);
    joints.set(`${name}.R`, mirrorX(at));
  }
  const capsules: Capsule[] = [
    ...sideCapsules,
    ...sideCapsules.map((c) => ({ ...c, a: mirrorX(c.a), b: mirrorX(c.b) })),
    { a: [0, neckY - 0.03, 0], b: head, ra: 0.032 * k, rb: 0.03 * k },
    { a: add(head, [0, 0.05, 0.01]), b: add(head, [0, 0.055, 0.015]), ra: headRadius, rb: headRadius },
  ];
  const fine = hands
    ? [...hands.fingers, ...hands.fingers.map((c) => ({ ...c, a: mirrorX(c.a), b: mirrorX(c.b) }))]
    : [];
  return { joints, capsules, fine, crown };
}

const unit = (p: V3): V3 => scale(p, 1 / Math.hypot(p[0], p[1], p[2]));
const dot = (p: V3, q: V3) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
const cross = (p: V3, q: V3): V3 => [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];

/**
 * A left hand with `count` fingers (as the template's `fingersOf` names them), the wrist at `wrist`, pointing
 * along `along`, `length` from the wrist to the longest finger's tip. Palm down, thumb forward; the fingers
 * spread 12° apart so that a mesh can tell them apart. Each finger's joints: its root (the knuckle, or the
 * thumb's metacarpal base), then 0.45 and 0.75 of the way to its tip.
 */
function fingeredHand(wrist: V3, along: V3, length: number, count: number) {
  const side = unit(add([0, 0, 1], scale(along, -dot([0, 0, 1], along))));
  const back = cross(side, along);
  const names = fingersOf(count);
  const long = names.filter((n) => n !== 'Thumb');
  const palmLength = 0.5 * length;
  const spacing = 0.018,
    radius = 0.0065;
  const palm: Capsule[] = [];
  const fingers: Capsule[] = [];
  const joints: [string, V3][] = [];
  const segments = (name: string, root: V3, dir: V3, reach: number) => {
    for (const [s, share] of [0, 0.45, 0.75].entries())
      joints.push([`${name}${s + 1}`, add(root, scale(dir, share * reach))]);
  };
  const mid = (long.length - 1) / 2;
  const share: Record<string, number> = { Index: 0.95, Middle: 1, Ring: 0.95, Little: 0.8 };
  long.forEach((name, i) => {
    const offset = (mid - i) * spacing;
    const knuckle = add(
      add(wrist, scale(along, palmLength * (1 - (0.15 * Math.abs(mid - i)) / 2))),
      scale(side, offset),
    );
    const angle = ((mid - i) * 12 * Math.PI) / 180;
    const dir = add(scale(along, Math.cos(angle)), scale(side, Math.sin(angle)));
    const reach = (length - palmLength) * share[name];
    palm.push({
      a: add(add(wrist, scale(along, 0.12 * length)), scale(side, 0.4 * offset)),
      b: knuckle,
      ra: 0.012,
      rb: 0.01,
    });
    fingers.push({ a: knuckle, b: add(knuckle, scale(dir, reach - radius)), ra: radius, rb: 0.9 * radius });
    segments(name, knuckle, dir, reach);
  });
  if (names[0] === 'Thumb') {
    const root = add(
      add(add(wrist, scale(along, 0.12 * length)), scale(side, mid * spacing + 0.006)),
      scale(back, -0.004),
    );
    const dir = unit(add(add(scale(along, Math.cos(0.75)), scale(side, Math.sin(0.75))), scale(back, -0.15)));
    const reach = 0.55 * length;
    palm.push({ a: root, b: add(root, scale(dir, 0.45 * reach)), ra: 0.011, rb: 0.009 });
    fingers.push({
      a: add(root, scale(dir, 0.45 * reach)),
      b: add(root, scale(dir, reach - 0.007)),
      ra: 0.0075,
      rb: 0.007,
    });
    segments('Thumb', root, dir, reach);
  }
  return { palm, fingers, joints };
}

/** A quadruped 1 unit long (nose to tail root) in canonical space: feet on y = 0, facing +Z, left on +X. */
function quadruped(rand: (lo: number, hi: number) => number) {
  const k = rand(0.9, 1.15);
  const backY = rand(0.42, 0.5);
  const legX = rand(0.06, 0.08);
  const joints = new Map<string, V3>();
  const hips: V3 = [0, backY, -0.3];
  const chest: V3 = [0, backY + 0.01, 0.2];
  const neck: V3 = [0, backY + 0.05, 0.3];
  const head: V3 = [0, backY + 0.15, 0.38];
  joints.set('Hips', hips);
  joints.set('Spine', lerp(hips, chest, 0.5));
  joints.set('Chest', chest);
  joints.set('Neck', neck);
  joints.set('Head', head);
  const tail: V3 = [0, backY - 0.035, -0.42];
  joints.set('Tail', tail);
  joints.set('Tail.001', [0, backY - 0.06, -0.58]);
  const legs = (prefix: string, top: V3, bend: number) => {
    const upper: V3 = [legX, top[1] - 0.07, top[2]];
    const lower: V3 = [legX, upper[1] * 0.5, top[2] + bend];
    const foot: V3 = [legX, 0.04, top[2]];
    joints.set(`${prefix}UpperLeg.L`, upper);
    joints.set(`${prefix}LowerLeg.L`, lower);
    joints.set(`${prefix}Foot.L`, foot);
    return [
      { a: upper, b: lower, ra: 0.05 * k, rb: 0.035 * k },
      { a: lower, b: foot, ra: 0.035 * k, rb: 0.025 * k },
      { a: add(foot, [0, -0.015, -0.01]), b: add(foot, [0, -0.015, 0.04]), ra: 0.025 * k, rb: 0.022 * k },
    ];
  };
  const side: Capsule[] = [
    ...legs('Front', chest, -0.02),
    ...legs('Back', hips, 0.02),
    { a: [0.03, backY - 0.03, -0.3], b: [0.03, backY - 0.03, 0.2], ra: 0.1 * k, rb: 0.1 * k },
  ];
  for (const name of [...joints.keys()]) {
    if (name.endsWith('.L')) joints.set(name.replace(/\.L$/, '.R'), mirrorX(joints.get(name)!));
  }
  const capsules: Capsule[] = [
    ...side,
    ...side.map((c) => ({ ...c, a: mirrorX(c.a), b: mirrorX(c.b) })),
    { a: chest, b: head, ra: 0.06 * k, rb: 0.05 * k },
    { a: head, b: add(head, [0, -0.02, 0.12]), ra: 0.065 * k, rb: 0.03 * k },
    { a: [0, backY - 0.02, -0.35], b: [0, backY - 0.1, -0.7], ra: 0.035 * k, rb: 0.015 },
  ];
  return { joints, capsules, fine: [] as Capsule[], crown: 0 };
}

/** Polynomial smooth minimum (Quílez): a blend of width `k` between the capsules. */
function smoothMin(a: number, b: number, k: number): number {
  const h = Math.max(k - Math.abs(a - b), 0) / k;
  return Math.min(a, b) - h * h * k * 0.25;
}

function capsuleDistance(c: Capsule, x: number, y: number, z: number): number {
  const bx = c.b[0] - c.a[0],
    by = c.b[1] - c.a[1],
    bz = c.b[2] - c.a[2];
  const px = x - c.a[0],
    py = y - c.a[1],
    pz = z - c.a[2];
  const len2 = bx * bx + by * by + bz * bz;
  const t = len2 > 0 ? Math.min(1, Math.max(0, (px * bx + py * by + pz * bz) / len2)) : 0;
  const dx = px - bx * t,
    dy = py - by * t,
    dz = pz - bz * t;
  return Math.sqrt(dx * dx + dy * dy + dz * dz) - (c.ra + (c.rb - c.ra) * t);
}

/**
 * The zero set of `field` on a grid, as a closed triangle mesh (naive surface nets: one vertex per cell the
 * surface crosses, at the mean of its edge crossings; one quad per crossed grid edge, facing outwards).
 */
export function surfaceNets(
  field: (x: number, y: number, z: number) => number,
  min: V3,
  size: V3,
  cell: number,
): { positions: Float32Array; indices: Uint32Array } {
  const nx = Math.ceil(size[0] / cell) + 1,
    ny = Math.ceil(size[1] / cell) + 1,
    nz = Math.ceil(size[2] / cell) + 1;
  const at = (i: number, j: number, k: number) => i + nx * (j + ny * k);
  const values = new Float64Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) values[at(i, j, k)] = field(min[0] + i * cell, min[1] + j * cell, min[2] + k * cell);
  const vertexOf = new Int32Array(nx * ny * nz).fill(-1);
  const positions: number[] = [];
  const corner = [0, 0, 0];
  for (let k = 0; k + 1 < nz; k++)
    for (let j = 0; j + 1 < ny; j++)
      for (let i = 0; i + 1 < nx; i++) {
        let sx = 0,
          sy = 0,
          sz = 0,
          n = 0;
        for (let e = 0; e < 12; e++) {
          // Edge e: along axis e >> 2, at the corner given by the two other bits of e & 3.
          const axis = e >> 2;
          const u = e & 1,
            v = (e >> 1) & 1;
          corner[axis] = 0;
          corner[(axis + 1) % 3] = u;
          corner[(axis + 2) % 3] = v;
          const a = values[at(i + corner[0], j + corner[1], k + corner[2])];
          corner[axis] = 1;
          const b = values[at(i + corner[0], j + corner[1], k + corner[2])];
          if (a < 0 === b < 0) continue;
          const t = a / (a - b);
          corner[axis] = t;
          sx += i + corner[0];
          sy += j + corner[1];
          sz += k + corner[2];
          n++;
        }
        if (n === 0) continue;
        vertexOf[at(i, j, k)] = positions.length / 3;
        positions.push(min[0] + (sx / n) * cell, min[1] + (sy / n) * cell, min[2] + (sz / n) * cell);
      }
  const indices: number[] = [];
  const quad = (a: number, b: number, c: number, d: number, flip: boolean) => {
    if (flip) indices.push(a, c, b, a, d, c);
    else indices.push(a, b, c, a, c, d);
  };
  for (let k = 1; k + 1 < nz; k++)
    for (let j = 1; j + 1 < ny; j++)
      for (let i = 1; i + 1 < nx; i++) {
        const inside = values[at(i, j, k)] < 0;
        const v = (a: number, b: number, c: number) => vertexOf[at(a, b, c)];
        if (inside !== values[at(i + 1, j, k)] < 0)
          quad(v(i, j - 1, k - 1), v(i, j, k - 1), v(i, j, k), v(i, j - 1, k), !inside);
        if (inside !== values[at(i, j + 1, k)] < 0)
          quad(v(i - 1, j, k - 1), v(i - 1, j, k), v(i, j, k), v(i, j, k - 1), !inside);
        if (inside !== values[at(i, j, k + 1)] < 0)
          quad(v(i - 1, j - 1, k), v(i, j - 1, k), v(i, j, k), v(i - 1, j, k), !inside);
      }
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
}

/** A random character with its true joint centres. */
export function makeCharacter(options: CharacterOptions = {}): Character {
  const rand = random(options.seed ?? 1);
  const kind = options.kind ?? 'humanoid';
  const armDrop = options.armDrop ?? rand(0, 45);
  const built = kind === 'humanoid' ? humanoid(rand, armDrop, options.fingers ?? 0) : quadruped(rand);
  const { capsules } = built;
  const { fine } = built;
  const blend = 0.02;
  const field = (x: number, y: number, z: number) => {
    let d = Infinity;
    for (const c of capsules) d = smoothMin(d === Infinity ? 1e9 : d, capsuleDistance(c, x, y, z), blend);
    // Fingers join with a narrow blend: a wide one would web them together.
    for (const c of fine) d = smoothMin(d, capsuleDistance(c, x, y, z), 0.003);
    return d;
  };
  // Bounds of the union, a cell of margin around it.
  const lo: V3 = [Infinity, Infinity, Infinity],
    hi: V3 = [-Infinity, -Infinity, -Infinity];
  for (const c of [...capsules, ...fine])
    for (const [p, r] of [
      [c.a, c.ra],
      [c.b, c.rb],
    ] as const)
      for (let a = 0; a < 3; a++) {
        lo[a] = Math.min(lo[a], p[a] - r);
        hi[a] = Math.max(hi[a], p[a] + r);
      }
  const unitHeight = hi[1] - lo[1];
  const cell = unitHeight / (options.resolution ?? 64);
  const min: V3 = [lo[0] - 2 * cell, lo[1] - 2 * cell, lo[2] - 2 * cell];
  const size: V3 = [hi[0] - lo[0] + 4 * cell, hi[1] - lo[1] + 4 * cell, hi[2] - lo[2] + 4 * cell];
  const mesh = surfaceNets(field, min, size, cell);

  // Place it: real height, feet (or the lowest point) on a floor somewhere, a small turn about +Y.
  const height = options.height ?? rand(1.2, 2.2);
  const s = height / unitHeight;
  const turn = (rand(-12, 12) * Math.PI) / 180;
  const offset: V3 = [rand(-3, 3), rand(-1, 1), rand(-3, 3)];
  const c = Math.cos(turn),
    sn = Math.sin(turn);
  const place = (p: V3): V3 => {
    const x = p[0] * s,
      y = (p[1] - lo[1]) * s,
      z = p[2] * s;
    return [c * x + sn * z + offset[0], y + offset[1], -sn * x + c * z + offset[2]];
  };
  const positions = mesh.positions;
  for (let v = 0; v < positions.length; v += 3) {
    const p = place([positions[v], positions[v + 1], positions[v + 2]]);
    positions.set(p, v);
  }
  const joints = new Map<string, V3>();
  for (const [name, at] of built.joints) joints.set(name, place(at));
  const primitive: Primitive = {
    vertexCount: positions.length / 3,
    positions,
    normals: null,
    uvs: null,
    indices: mesh.indices,
    skin: null,
    morphTargets: [],
    material: -1,
  };
  return { primitive, joints, height, mirrorNormal: [c, 0, -sn], mirrorPoint: place([0, 0, 0]) };
}
