// Writes public/models/unrigged-humanoid.glb: a low-poly humanoid with no skeleton and no skin, for the
// Edit-mode → Bind flow, and unrigged-humanoid-apose.glb, the same figure with its arms lowered 45° (the
// A-pose the automatic fit must handle). Our own work, CC0. Run: npx tsx scripts/make-unrigged-sample.ts
//
// Each part is a capsule (a cylinder with hemispherical caps). Every ring repeats its first vertex at
// the end (a seam with split normals, as a UV seam would make), and the parts overlap without sharing
// vertices, so welding and disconnected parts are both exercised by the bind. Body and head are two
// primitives with two materials.
import { writeFileSync } from 'node:fs';
import { quat, vec3 } from 'gl-matrix';
import { exportGltf } from '@bonework/gltf-io';
import { createSkeleton, type Primitive, type RigDocument } from '@bonework/skeleton';

type V3 = [number, number, number];

interface Part {
  readonly from: V3;
  readonly to: V3;
  readonly radius: number;
}

const SEGMENTS = 20;
const CAP_RINGS = 5;

/** Appends a capsule from `from` to `to` to the lists. */
function capsule({ from, to, radius }: Part, positions: number[], normals: number[], indices: number[]): void {
  const axis = vec3.sub(vec3.create(), to, from);
  const length = vec3.length(axis);
  // `as quat`: gl-matrix types rotationTo's result as any.
  const turn = quat.rotationTo(quat.create(), [0, 1, 0], vec3.normalize(vec3.create(), axis)) as quat;
  // Profile: (height along the axis, ring radius, normal's axial part), bottom pole to top pole.
  const profile: [number, number, number][] = [];
  for (let i = 0; i <= CAP_RINGS; i++) {
    const a = -Math.PI / 2 + (i / CAP_RINGS) * (Math.PI / 2);
    profile.push([radius * Math.sin(a), radius * Math.cos(a), Math.sin(a)]);
  }
  const bodyRings = Math.max(2, Math.round(length / (radius * 0.5)));
  for (let i = 1; i < bodyRings; i++) profile.push([(i / bodyRings) * length, radius, 0]);
  for (let i = 0; i <= CAP_RINGS; i++) {
    const a = (i / CAP_RINGS) * (Math.PI / 2);
    profile.push([length + radius * Math.sin(a), radius * Math.cos(a), Math.sin(a)]);
  }
  const first = positions.length / 3;
  const p = vec3.create();
  const n = vec3.create();
  for (const [h, r, ny] of profile) {
    const nr = Math.sqrt(Math.max(0, 1 - ny * ny));
    for (let s = 0; s <= SEGMENTS; s++) {
      const a = (s / SEGMENTS) * 2 * Math.PI;
      vec3.transformQuat(p, [r * Math.cos(a), h, r * Math.sin(a)], turn);
      vec3.transformQuat(n, [nr * Math.cos(a), ny, nr * Math.sin(a)], turn);
      positions.push(p[0] + from[0], p[1] + from[1], p[2] + from[2]);
      normals.push(n[0], n[1], n[2]);
    }
  }
  const row = SEGMENTS + 1;
  for (let ring = 0; ring + 1 < profile.length; ring++) {
    for (let s = 0; s < SEGMENTS; s++) {
      const a = first + ring * row + s,
        b = a + 1,
        c = a + row,
        d = c + 1;
      // Rings of radius 0 (the poles) would give degenerate triangles: leave those out.
      if (profile[ring][1] > 1e-9) indices.push(a, c, b);
      if (profile[ring + 1][1] > 1e-9) indices.push(b, c, d);
    }
  }
}

function primitive(parts: readonly Part[], material: number): Primitive {
  const positions: number[] = [],
    normals: number[] = [],
    indices: number[] = [];
  for (const part of parts) capsule(part, positions, normals, indices);
  return {
    vertexCount: positions.length / 3,
    positions: Float32Array.from(positions),
    normals: Float32Array.from(normals),
    uvs: null,
    indices: Uint32Array.from(indices),
    skin: null,
    morphTargets: [],
    material,
  };
}

/** The arm from the shoulder `from`, `length` long, lowered by `drop` degrees from the horizontal. */
function arm(from: V3, length: number, drop: number): V3 {
  const a = (drop * Math.PI) / 180;
  return [from[0] + Math.sign(from[0]) * length * Math.cos(a), from[1] - length * Math.sin(a), from[2]];
}

/** A figure 1.8 units tall, feet on y = 0, facing +Z, its left on +X; T-posed, or its arms lowered `armDrop`°. */
export function unriggedHumanoid(armDrop = 0): RigDocument {
  const body: Part[] = [
    { from: [0, 0.95, 0], to: [0, 1.4, 0], radius: 0.17 }, // torso
    { from: [0.1, 0.08, 0], to: [0.1, 0.88, 0], radius: 0.075 }, // left leg
    { from: [-0.1, 0.08, 0], to: [-0.1, 0.88, 0], radius: 0.075 }, // right leg
    { from: [0.2, 1.42, 0], to: arm([0.2, 1.42, 0], 0.65, armDrop), radius: 0.055 }, // left arm
    { from: [-0.2, 1.42, 0], to: arm([-0.2, 1.42, 0], 0.65, armDrop), radius: 0.055 }, // right arm
  ];
  const head: Part[] = [{ from: [0, 1.6, 0], to: [0, 1.68, 0], radius: 0.11 }];
  return {
    name: armDrop ? 'Unrigged A-pose humanoid' : 'Unrigged humanoid',
    skeleton: createSkeleton([{ name: 'Humanoid', parent: null }]),
    skins: [],
    meshes: [{ name: 'Humanoid', primitives: [primitive(body, 0), primitive(head, 1)], morphWeights: [] }],
    instances: [{ node: 'Humanoid', mesh: 0, skin: -1, morphWeights: null }],
    materials: [
      { name: 'Body', baseColorFactor: [0.55, 0.62, 0.75, 1], baseColorTexture: -1, doubleSided: false },
      { name: 'Head', baseColorFactor: [0.85, 0.68, 0.55, 1], baseColorTexture: -1, doubleSided: false },
    ],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Humanoid'] }],
    scene: 0,
  };
}

/** The A-pose sample's arm drop: 45°, the "arms down to 45°". */
export const A_POSE_DROP = 45;

async function main(): Promise<void> {
  for (const [basename, armDrop] of [
    ['unrigged-humanoid', 0],
    ['unrigged-humanoid-apose', A_POSE_DROP],
  ] as const) {
    const out = new URL(`../public/models/${basename}.glb`, import.meta.url);
    const doc = unriggedHumanoid(armDrop);
    const result = await exportGltf(doc, null, { format: 'glb', basename });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    writeFileSync(out, result.glb);
    const vertices = doc.meshes[0].primitives.reduce((n, p) => n + p.vertexCount, 0);
    console.log(`wrote ${out.pathname}: ${vertices} vertices, ${result.glb.length} bytes`);
  }
}

if (process.argv[1] && import.meta.url.endsWith(process.argv[1].replace(/^.*\//, ''))) await main();
