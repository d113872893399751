// Synthetic rigs for the renderer tests: a skinned capped cylinder (bend joint, 4 or 8 influences, morph
// targets), a long chain of many bones, and a rigid box under a bone.
import {
  createSkeleton,
  skinFromRest,
  IDENTITY_TRANSFORM,
  type RigDocument,
  type Primitive,
  type Transform,
  type Vec3,
} from '@bonework/skeleton';

const at = (translation: Vec3): Transform => ({ ...IDENTITY_TRANSFORM, translation });

function documentOf(
  parts: Pick<RigDocument, 'skeleton' | 'skins' | 'meshes' | 'instances'>,
  name: string,
): RigDocument {
  const roots = parts.skeleton.bones.filter((b) => b.parent < 0).map((b) => b.name);
  return { name, materials: [], images: [], clips: [], scenes: [{ name, roots }], scene: 0, ...parts };
}

interface Tube {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
  /** Height (y) of each vertex, for weights. */
  heights: Float32Array;
}

/** A capped cylinder along +Y from 0 to `height`, counter-clockwise seen from outside. */
export function tube(radius: number, height: number, segments: number, rings: number): Tube {
  const ringVerts = segments;
  const side = ringVerts * (rings + 1);
  const count = side + 2 * (segments + 1);
  const positions = new Float32Array(3 * count);
  const normals = new Float32Array(3 * count);
  const heights = new Float32Array(count);
  const indices: number[] = [];
  for (let r = 0; r <= rings; r++) {
    const y = (height * r) / rings;
    for (let s = 0; s < segments; s++) {
      const a = (2 * Math.PI * s) / segments;
      const v = r * ringVerts + s;
      positions.set([radius * Math.sin(a), y, radius * Math.cos(a)], 3 * v);
      normals.set([Math.sin(a), 0, Math.cos(a)], 3 * v);
      heights[v] = y;
    }
  }
  for (let r = 0; r < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = r * ringVerts + s,
        b = r * ringVerts + ((s + 1) % segments);
      const c = a + ringVerts,
        d = b + ringVerts;
      indices.push(a, b, d, a, d, c);
    }
  }
  // Caps: a centre vertex and its own ring (flat normals).
  for (let cap = 0; cap < 2; cap++) {
    const y = cap ? height : 0;
    const ny = cap ? 1 : -1;
    const centre = side + cap * (segments + 1);
    positions.set([0, y, 0], 3 * centre);
    normals.set([0, ny, 0], 3 * centre);
    heights[centre] = y;
    for (let s = 0; s < segments; s++) {
      const a = (2 * Math.PI * s) / segments;
      const v = centre + 1 + s;
      positions.set([radius * Math.sin(a), y, radius * Math.cos(a)], 3 * v);
      normals.set([0, ny, 0], 3 * v);
      heights[v] = y;
    }
    for (let s = 0; s < segments; s++) {
      const a = centre + 1 + s,
        b = centre + 1 + ((s + 1) % segments);
      if (cap) indices.push(centre, a, b);
      else indices.push(centre, b, a);
    }
  }
  return { positions, normals, indices: new Uint32Array(indices), heights };
}

export interface CylinderOptions {
  /** Joint count along the cylinder (≥ 2), each bone `height / bones` long. */
  readonly bones?: number;
  readonly influences?: 4 | 8;
  /** Height over which a vertex blends between neighbouring bones (in bone lengths). */
  readonly blend?: number;
  readonly morphTargets?: number;
  readonly segments?: number;
  readonly rings?: number;
}

/**
 * A cylinder of height 2 and radius 0.25 skinned to a chain "B0".."B{n-1}" along +Y. Each vertex blends
 * between the two bones nearest its height (linear ramp of width `blend` around each joint); with 8
 * influences, weight spreads over up to 8 bones (a wider ramp). Morph target t pushes ring band t outwards.
 */
export function cylinder(options: CylinderOptions = {}): RigDocument {
  const n = options.bones ?? 2;
  const influences = options.influences ?? 4;
  const blend = options.blend ?? 0.4;
  const height = 2;
  const length = height / n;
  const t = tube(0.25, height, options.segments ?? 24, options.rings ?? 32);
  const names = Array.from({ length: n }, (_, i) => `B${i}`);
  const skeleton = createSkeleton([
    { name: 'Root', parent: null, rest: at([0, 0, 0]) },
    { name: 'Body', parent: 'Root', rest: at([0, 0, 0]) },
    ...names.map((name, i) => ({ name, parent: i ? names[i - 1] : 'Root', rest: at([0, i ? length : 0, 0]) })),
  ]);
  const skin = skinFromRest(skeleton, 'skin', names);
  const count = t.heights.length;
  const joints = new Uint16Array(count * influences);
  const weights = new Float32Array(count * influences);
  for (let v = 0; v < count; v++) {
    const x = Math.min(n - 1e-6, Math.max(0, t.heights[v] / length)); // position in bone units
    const pairs: [number, number][] = [];
    if (influences === 8) {
      // A wide tent over the bones nearest x: up to 8 non-zero influences.
      for (let j = 0; j < n; j++) pairs.push([Math.max(0, 1 - Math.abs(x - (j + 0.5)) / 4.5), j]);
    } else {
      // One bone, except within blend/2 of a joint k where bones k-1 and k ramp linearly.
      const k = Math.round(x);
      const s = (x - (k - blend / 2)) / blend;
      if (k > 0 && k < n && s > 0 && s < 1) pairs.push([s, k], [1 - s, k - 1]);
      else pairs.push([1, Math.floor(x)]);
    }
    const ranked = pairs
      .filter(([w]) => w > 0)
      .sort((a, b) => b[0] - a[0])
      .slice(0, influences);
    const sum = ranked.reduce((total, [w]) => total + w, 0);
    ranked.forEach(([w, j], k) => {
      joints[v * influences + k] = j;
      weights[v * influences + k] = w / sum;
    });
  }
  const morphTargets = Array.from({ length: options.morphTargets ?? 0 }, (_, target) => {
    const positions = new Float32Array(3 * count);
    const bands = options.morphTargets!;
    for (let v = 0; v < count; v++) {
      const band = Math.floor((t.heights[v] / height) * bands - 1e-6);
      if (band !== target) continue;
      const x = t.positions[3 * v],
        z = t.positions[3 * v + 2];
      positions[3 * v] = x * 1.2;
      positions[3 * v + 2] = z * 1.2;
    }
    return { positions, normals: null };
  });
  const primitive: Primitive = {
    vertexCount: count,
    positions: t.positions,
    normals: t.normals,
    uvs: null,
    indices: t.indices,
    skin: { influences, joints, weights },
    morphTargets,
    material: -1,
  };
  return documentOf(
    {
      skeleton,
      skins: [skin],
      meshes: [{ name: 'cylinder', primitives: [primitive], morphWeights: morphTargets.map(() => 0) }],
      instances: [{ node: 'Body', mesh: 0, skin: 0, morphWeights: null }],
    },
    `cylinder-${n}`,
  );
}

/** A unit box centred on its node "Holder", rigid (no skin); the holder hangs under "Arm" at y = 1. */
export function rigidBox(): RigDocument {
  const skeleton = createSkeleton([
    { name: 'Arm', parent: null, rest: at([0, 1, 0]) },
    { name: 'Holder', parent: 'Arm', rest: at([0, 0, 0]) },
  ]);
  const p: number[] = [];
  const n: number[] = [];
  // Faces: +Z, -Z, +X, -X, +Y, -Y; each two triangles, counter-clockwise from outside.
  const faces: [Vec3, Vec3, Vec3][] = [
    [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
    ],
    [
      [0, 0, -1],
      [-1, 0, 0],
      [0, 1, 0],
    ],
    [
      [1, 0, 0],
      [0, 0, -1],
      [0, 1, 0],
    ],
    [
      [-1, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
    ],
    [
      [0, 1, 0],
      [1, 0, 0],
      [0, 0, -1],
    ],
    [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
  ];
  const indices: number[] = [];
  faces.forEach(([normal, u, v], f) => {
    for (const [a, b] of [
      [-1, -1],
      [1, -1],
      [1, 1],
      [-1, 1],
    ]) {
      p.push(
        0.5 * (normal[0] + a * u[0] + b * v[0]),
        0.5 * (normal[1] + a * u[1] + b * v[1]),
        0.5 * (normal[2] + a * u[2] + b * v[2]),
      );
      n.push(...normal);
    }
    indices.push(4 * f, 4 * f + 1, 4 * f + 2, 4 * f, 4 * f + 2, 4 * f + 3);
  });
  const primitive: Primitive = {
    vertexCount: 24,
    positions: new Float32Array(p),
    normals: new Float32Array(n),
    uvs: null,
    indices: new Uint32Array(indices),
    skin: null,
    morphTargets: [],
    material: -1,
  };
  return documentOf(
    {
      skeleton,
      skins: [],
      meshes: [{ name: 'box', primitives: [primitive], morphWeights: [] }],
      instances: [{ node: 'Holder', mesh: 0, skin: -1, morphWeights: null }],
    },
    'box',
  );
}

/**
 * A unit quad at the origin facing +Z (counter-clockwise seen from +Z), its material single- or double-sided,
 * on a node that may mirror it (scale x −1: the same quad, its triangles now clockwise seen from +Z).
 */
/**
 * A unit quad facing +Z under bone Holder. `mirrored` gives Holder the scale (-1, 1, 1); `skinned` binds the
 * quad to Holder instead, and with `mirrored` the mirror is in its inverse bind matrix (Holder itself is not):
 * B·IBM places the vertices mirrored while the node's matrix does not mirror.
 */
export function quad(options: { doubleSided: boolean; mirrored: boolean; skinned?: boolean }): RigDocument {
  const skinned = options.skinned ?? false;
  const skeleton = createSkeleton([
    {
      name: 'Holder',
      parent: null,
      rest: { ...IDENTITY_TRANSFORM, scale: options.mirrored && !skinned ? [-1, 1, 1] : [1, 1, 1] },
    },
  ]);
  const ibm = Float32Array.of(options.mirrored ? -1 : 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
  const primitive: Primitive = {
    vertexCount: 4,
    positions: Float32Array.of(-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0),
    normals: Float32Array.of(0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1),
    uvs: null,
    indices: Uint32Array.of(0, 1, 2, 0, 2, 3),
    skin: skinned
      ? {
          influences: 4,
          joints: new Uint16Array(16),
          weights: Float32Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0),
        }
      : null,
    morphTargets: [],
    material: 0,
  };
  return {
    ...documentOf(
      {
        skeleton,
        skins: skinned ? [{ name: 'quad', joints: ['Holder'], inverseBindMatrices: ibm, skeletonRoot: 'Holder' }] : [],
        meshes: [{ name: 'quad', primitives: [primitive], morphWeights: [] }],
        instances: [{ node: 'Holder', mesh: 0, skin: skinned ? 0 : -1, morphWeights: null }],
      },
      'quad',
    ),
    materials: [
      { name: 'quad', baseColorFactor: [1, 1, 1, 1], baseColorTexture: -1, doubleSided: options.doubleSided },
    ],
  };
}
