// A character as they come from the wild, for the bleed tests and `npm run bench -- weights.bleed` (issue 19):
// a closed body skin (legs touching at the thighs, hands resting on the hips), a jacket shell over it (open at
// the hem, neck and sleeves), two separate eyes sunk into the head, a hair cap (one open sheet) and a belt that
// intersects the waist. Deterministic: the same options give the same mesh. 1.8 tall, feet on y = 0, facing
// +Z, its left on +X, bones named as the humanoid template names them.
import { createSkeleton, type BoneSpec, type Limb, type Primitive, type RigDocument, type Vec3 } from '../src/index';
import { surfaceNets, type V3 } from './characters';

export interface MessyOptions {
  /** Grid cells along the height for the body and the jacket: 64 for tests, ~200 gives ~50k vertices. */
  readonly resolution?: number;
  /** Leave out the jacket, eyes, hair and belt: the closed body alone. */
  readonly bodyOnly?: boolean;
  /** 'hips' (default): the hands rest on the hips; 'a-pose': straight arms 45° below the horizontal. */
  readonly arms?: 'hips' | 'a-pose';
}

export interface MessyCharacter {
  readonly document: RigDocument;
  /** The parts in primitive order, and where each starts in the merged bind input. */
  readonly parts: readonly { readonly name: string; readonly firstVertex: number; readonly vertexCount: number }[];
  /**
   * The limb a point of the character belongs to by construction (the limb of the nearest capsule it was built
   * from; eyes and hair are the head's, the belt the lower torso's), and how much nearer that capsule is than
   * the nearest capsule of any limb that does not border it: an oracle independent of every bind.
   */
  readonly limbAt: (p: V3) => { readonly limb: Limb; readonly clearance: number };
}

interface Capsule {
  readonly a: V3;
  readonly b: V3;
  readonly ra: number;
  readonly rb: number;
}

const JOINTS: [string, string | null, V3][] = [
  ['Hips', 'Armature', [0, 0.95, 0]],
  ['Spine', 'Hips', [0, 1.1, 0]],
  ['Chest', 'Spine', [0, 1.28, 0]],
  ['Neck', 'Chest', [0, 1.5, 0]],
  ['Head', 'Neck', [0, 1.6, 0]],
];
// Arms hang with the elbows out and the hands on the hips; the thighs touch at the crotch.
const LEFT: [string, string, V3][] = [
  ['Shoulder', 'Chest', [0.04, 1.45, 0]],
  ['UpperArm', 'Shoulder', [0.19, 1.45, 0]],
  ['LowerArm', 'UpperArm', [0.31, 1.2, -0.03]],
  ['Hand', 'LowerArm', [0.25, 0.99, 0.02]],
  ['UpperLeg', 'Hips', [0.09, 0.92, 0]],
  ['LowerLeg', 'UpperLeg', [0.09, 0.5, 0.01]],
  ['Foot', 'LowerLeg', [0.09, 0.08, 0]],
  ['Toe', 'Foot', [0.09, 0.02, 0.13]],
];
const HAND_TIP: V3 = [0.215, 0.88, 0.04];
/** A-pose: from the upper arm joint, 45° down and out; elbow, wrist and finger tips along that line. */
const A_POSE: Record<string, V3> = {
  LowerArm: [0.19 + 0.28 * Math.SQRT1_2, 1.45 - 0.28 * Math.SQRT1_2, 0],
  Hand: [0.19 + 0.53 * Math.SQRT1_2, 1.45 - 0.53 * Math.SQRT1_2, 0],
  tip: [0.19 + 0.63 * Math.SQRT1_2, 1.45 - 0.63 * Math.SQRT1_2, 0],
};
const HEAD_CENTRE: V3 = [0, 1.7, 0.01];
const HEAD_RADIUS = 0.11;

const mirror = (p: V3): V3 => [-p[0], p[1], p[2]];
/** Where the joints are (the arms set by the pose), and the left hand's finger tips. */
let at = new Map<string, V3>();
let handTip = HAND_TIP;
function place(arms: 'hips' | 'a-pose'): void {
  const left = (n: string, p: V3): V3 => (arms === 'a-pose' && A_POSE[n] ? A_POSE[n] : p);
  at = new Map<string, V3>([
    ...JOINTS.map(([n, , p]): [string, V3] => [n, p]),
    ...LEFT.flatMap(([n, , p]): [string, V3][] => [
      [`${n}.L`, left(n, p)],
      [`${n}.R`, mirror(left(n, p))],
    ]),
  ]);
  handTip = arms === 'a-pose' ? A_POSE.tip : HAND_TIP;
}
const j = (name: string): V3 => at.get(name)!;

function sideCapsules(s: '.L' | '.R'): Capsule[] {
  const m = s === '.L' ? (p: V3) => p : mirror;
  return [
    { a: j(`Shoulder${s}`), b: j(`UpperArm${s}`), ra: 0.05, rb: 0.05 },
    { a: j(`UpperArm${s}`), b: j(`LowerArm${s}`), ra: 0.048, rb: 0.038 },
    { a: j(`LowerArm${s}`), b: j(`Hand${s}`), ra: 0.038, rb: 0.03 },
    { a: j(`Hand${s}`), b: m(handTip), ra: 0.03, rb: 0.025 },
    { a: j(`UpperLeg${s}`), b: j(`LowerLeg${s}`), ra: 0.095, rb: 0.06 },
    { a: j(`LowerLeg${s}`), b: j(`Foot${s}`), ra: 0.06, rb: 0.04 },
    { a: j(`Foot${s}`), b: j(`Toe${s}`), ra: 0.04, rb: 0.03 },
  ];
}

const TORSO: Capsule[] = [
  { a: [-0.06, 0.92, 0], b: [0.06, 0.92, 0], ra: 0.13, rb: 0.13 }, // pelvis
  { a: [0, 0.95, 0], b: [0, 1.3, 0], ra: 0.15, rb: 0.15 }, // belly, the belt's waist
  { a: [-0.06, 1.32, 0], b: [0.06, 1.32, 0], ra: 0.13, rb: 0.13 }, // chest
];
const NECK_HEAD: Capsule[] = [
  { a: [0, 1.42, 0], b: [0, 1.6, 0], ra: 0.05, rb: 0.05 },
  { a: HEAD_CENTRE, b: HEAD_CENTRE, ra: HEAD_RADIUS, rb: HEAD_RADIUS },
];

function capsuleDistance(c: Capsule, x: number, y: number, z: number): number {
  const b = [c.b[0] - c.a[0], c.b[1] - c.a[1], c.b[2] - c.a[2]];
  const p = [x - c.a[0], y - c.a[1], z - c.a[2]];
  const len2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
  const t = len2 > 0 ? Math.min(1, Math.max(0, (p[0] * b[0] + p[1] * b[1] + p[2] * b[2]) / len2)) : 0;
  return Math.hypot(p[0] - b[0] * t, p[1] - b[1] * t, p[2] - b[2] * t) - (c.ra + (c.rb - c.ra) * t);
}

function smoothMin(a: number, b: number, k: number): number {
  const h = Math.max(k - Math.abs(a - b), 0) / k;
  return Math.min(a, b) - h * h * k * 0.25;
}

function union(capsules: readonly Capsule[], offset: number, blend: number) {
  return (x: number, y: number, z: number) => {
    let d = 1e9;
    for (const c of capsules) d = smoothMin(d, capsuleDistance(c, x, y, z) - offset, blend);
    return d;
  };
}

/** Keeps the triangles whose three vertices pass `keep`, and only the vertices they use. */
function cut(mesh: { positions: Float32Array; indices: Uint32Array }, keep: (p: V3) => boolean) {
  const P = mesh.positions;
  const kept = new Uint8Array(P.length / 3);
  for (let v = 0; v < kept.length; v++) kept[v] = keep([P[3 * v], P[3 * v + 1], P[3 * v + 2]]) ? 1 : 0;
  const remap = new Int32Array(kept.length).fill(-1);
  const positions: number[] = [];
  const indices: number[] = [];
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const tri = [mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]];
    if (!tri.every((v) => kept[v])) continue;
    for (const v of tri) {
      if (remap[v] < 0) {
        remap[v] = positions.length / 3;
        positions.push(P[3 * v], P[3 * v + 1], P[3 * v + 2]);
      }
      indices.push(remap[v]);
    }
  }
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
}

/** A UV sphere (or, with `maxPolar` < π, a cap of one: an open sheet). */
function sphere(centre: V3, radius: number, rings: number, segments: number, maxPolar = Math.PI) {
  const positions: number[] = [];
  const indices: number[] = [];
  const closed = maxPolar >= Math.PI;
  positions.push(centre[0], centre[1] + radius, centre[2]);
  for (let r = 1; r <= rings; r++) {
    const polar = (r / (closed ? rings + 1 : rings)) * maxPolar;
    for (let s = 0; s < segments; s++) {
      const a = (2 * Math.PI * s) / segments;
      positions.push(
        centre[0] + radius * Math.sin(polar) * Math.cos(a),
        centre[1] + radius * Math.cos(polar),
        centre[2] + radius * Math.sin(polar) * Math.sin(a),
      );
    }
  }
  const ring = (r: number, s: number) => 1 + (r - 1) * segments + (s % segments);
  for (let s = 0; s < segments; s++) indices.push(0, ring(1, s + 1), ring(1, s));
  for (let r = 1; r < rings; r++)
    for (let s = 0; s < segments; s++) {
      indices.push(ring(r, s), ring(r, s + 1), ring(r + 1, s + 1), ring(r, s), ring(r + 1, s + 1), ring(r + 1, s));
    }
  if (closed) {
    const bottom = positions.length / 3;
    positions.push(centre[0], centre[1] - radius, centre[2]);
    for (let s = 0; s < segments; s++) indices.push(bottom, ring(rings, s), ring(rings, s + 1));
  }
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
}

/** A torus around the vertical axis through `centre`. */
function torus(centre: V3, major: number, minor: number, around: number, tube: number) {
  const positions: number[] = [];
  const indices: number[] = [];
  for (let i = 0; i < around; i++) {
    const a = (2 * Math.PI * i) / around;
    for (let k = 0; k < tube; k++) {
      const b = (2 * Math.PI * k) / tube;
      const r = major + minor * Math.cos(b);
      positions.push(centre[0] + r * Math.cos(a), centre[1] + minor * Math.sin(b), centre[2] + r * Math.sin(a));
    }
  }
  const v = (i: number, k: number) => (i % around) * tube + (k % tube);
  for (let i = 0; i < around; i++)
    for (let k = 0; k < tube; k++)
      indices.push(v(i, k), v(i + 1, k), v(i + 1, k + 1), v(i, k), v(i + 1, k + 1), v(i, k + 1));
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
}

function grid(capsules: readonly Capsule[], offset: number, cell: number) {
  const lo: V3 = [Infinity, Infinity, Infinity];
  const hi: V3 = [-Infinity, -Infinity, -Infinity];
  for (const c of capsules)
    for (const [p, r] of [
      [c.a, c.ra],
      [c.b, c.rb],
    ] as const)
      for (let a = 0; a < 3; a++) {
        lo[a] = Math.min(lo[a], p[a] - r - offset - 2 * cell);
        hi[a] = Math.max(hi[a], p[a] + r + offset + 2 * cell);
      }
  return surfaceNets(union(capsules, offset, 0.015), lo, [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]], cell);
}

function primitive(mesh: { positions: Float32Array; indices: Uint32Array }, material: number): Primitive {
  return {
    vertexCount: mesh.positions.length / 3,
    positions: mesh.positions,
    normals: null,
    uvs: null,
    indices: mesh.indices,
    skin: null,
    morphTargets: [],
    material,
  };
}

/** The character's skeleton: an `Armature` root node (no limb), the template's humanoid bones under it. */
function skeleton() {
  const specs: BoneSpec[] = [{ name: 'Armature', parent: null }];
  const names = [...JOINTS.map(([n, p]) => [n, p] as const)];
  for (const [n, p] of LEFT)
    for (const s of ['.L', '.R']) names.push([n + s, p === 'Chest' || p === 'Hips' ? p : p + s] as const);
  for (const [name, parent] of names) {
    const here = j(name);
    const there = parent === 'Armature' || parent === null ? ([0, 0, 0] as V3) : j(parent);
    const translation: Vec3 = [here[0] - there[0], here[1] - there[1], here[2] - there[2]];
    specs.push({ name, parent, rest: { translation, rotation: [0, 0, 0, 1], scale: [1, 1, 1] } });
  }
  return createSkeleton(specs);
}

/** The body's capsules, each with the limb it is part of (the belly split at the chest joint, y = 1.28). */
function limbCapsules(): { capsule: Capsule; limb: (p: V3) => Limb }[] {
  const chest = j('Chest')[1];
  const torso = (p: V3): Limb => (p[1] < chest ? 'lowerTorso' : 'upperTorso');
  const side = (s: '.L' | '.R') =>
    sideCapsules(s).map((capsule, i) => ({
      capsule,
      limb: (): Limb => (i < 4 ? (s === '.L' ? 'leftArm' : 'rightArm') : s === '.L' ? 'leftLeg' : 'rightLeg'),
    }));
  return [
    { capsule: TORSO[0], limb: () => 'lowerTorso' },
    { capsule: TORSO[1], limb: torso },
    { capsule: TORSO[2], limb: () => 'upperTorso' },
    ...NECK_HEAD.map((capsule) => ({ capsule, limb: (): Limb => 'head' })),
    ...side('.L'),
    ...side('.R'),
  ];
}

const BORDERING: Record<Limb, readonly Limb[]> = {
  leftArm: ['upperTorso'],
  rightArm: ['upperTorso'],
  leftLeg: ['lowerTorso'],
  rightLeg: ['lowerTorso'],
  head: ['upperTorso'],
  upperTorso: ['leftArm', 'rightArm', 'head', 'lowerTorso'],
  lowerTorso: ['leftLeg', 'rightLeg', 'upperTorso'],
};

function limbOracle(): MessyCharacter['limbAt'] {
  const capsules = limbCapsules();
  return (p: V3) => {
    const d = capsules.map((c) => ({ d: capsuleDistance(c.capsule, p[0], p[1], p[2]), limb: c.limb(p) }));
    const best = d.reduce((a, b) => (b.d < a.d ? b : a));
    let other = Infinity;
    for (const e of d) if (e.limb !== best.limb && !BORDERING[best.limb].includes(e.limb)) other = Math.min(other, e.d);
    return { limb: best.limb, clearance: other - best.d };
  };
}

export function makeMessyCharacter(options: MessyOptions = {}): MessyCharacter {
  place(options.arms ?? 'hips');
  const cell = 1.8 / (options.resolution ?? 64);
  const body = grid([...TORSO, ...NECK_HEAD, ...sideCapsules('.L'), ...sideCapsules('.R')], 0, cell);
  const meshes: [string, { positions: Float32Array; indices: Uint32Array }][] = [['body', body]];
  if (!options.bodyOnly) {
    // The jacket: the torso and arms grown by 2 cm, cut above the belt, round the neck and half-way down the forearm.
    const arms = (s: '.L' | '.R') => sideCapsules(s).slice(0, 3);
    const shell = grid([...TORSO, ...arms('.L'), ...arms('.R')], 0.02, cell);
    const sleeveEnd = (p: V3) => {
      const [e, h] = p[0] > 0 ? [j('LowerArm.L'), j('Hand.L')] : [j('LowerArm.R'), j('Hand.R')];
      const d = [h[0] - e[0], h[1] - e[1], h[2] - e[2]];
      const t =
        ((p[0] - e[0]) * d[0] + (p[1] - e[1]) * d[1] + (p[2] - e[2]) * d[2]) / (d[0] ** 2 + d[1] ** 2 + d[2] ** 2);
      return Math.abs(p[0]) > 0.22 && t > 0.55;
    };
    meshes.push(['jacket', cut(shell, (p) => p[1] > 1.02 && !(p[1] > 1.44 && Math.abs(p[0]) < 0.1) && !sleeveEnd(p))]);
    const eyes = [sphere([0.04, 1.72, 0.105], 0.018, 6, 10), sphere([-0.04, 1.72, 0.105], 0.018, 6, 10)];
    meshes.push(['eye.L', eyes[0]], ['eye.R', eyes[1]]);
    meshes.push(['hair', sphere([0, 1.715, 0.0], HEAD_RADIUS + 0.012, 10, 32, (75 * Math.PI) / 180)]);
    meshes.push(['belt', torus([0, 1.0, 0], 0.15, 0.02, 48, 8)]);
  }
  let first = 0;
  const parts = meshes.map(([name, m]) => {
    const part = { name, firstVertex: first, vertexCount: m.positions.length / 3 };
    first += part.vertexCount;
    return part;
  });
  const document: RigDocument = {
    name: 'Messy character',
    skeleton: skeleton(),
    skins: [],
    meshes: [
      { name: 'Character', primitives: meshes.map(([, m], i) => primitive(m, i === 0 ? 0 : 1)), morphWeights: [] },
    ],
    instances: [{ node: 'Armature', mesh: 0, skin: -1, morphWeights: null }],
    materials: [
      { name: 'Skin', baseColorFactor: [0.85, 0.68, 0.55, 1], baseColorTexture: -1, doubleSided: false },
      { name: 'Cloth', baseColorFactor: [0.3, 0.4, 0.6, 1], baseColorTexture: -1, doubleSided: true },
    ],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Armature'] }],
    scene: 0,
  };
  return { document, parts, limbAt: limbOracle() };
}
