// Writes public/models/layered-humanoid.glb: an unrigged A-posed humanoid in layers, as characters come from
// the wild: a closed body, a jacket shell over it (open at the hem, neck and sleeves) and two separate eyes sunk
// into the head, as three meshes on nodes of their own (Body, Jacket, Eyes), as a modelling tool exports separate
// objects. For binding messy meshes (issue 19): the editor binds them together. Our own work, CC0.
// Run: npx tsx scripts/make-layered-sample.ts
import { writeFileSync } from 'node:fs';
import { exportGltf } from '@bonework/gltf-io';
import { createSkeleton, type Primitive, type RigDocument } from '@bonework/skeleton';
import { makeMessyCharacter } from '../packages/skeleton/test/messyCharacter';

/** Area-weighted vertex normals, so the sample shades smoothly. */
function normals(positions: Float32Array, indices: Uint32Array): Float32Array {
  const n = new Float32Array(positions.length);
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]].map((v) => 3 * v);
    const u = [0, 1, 2].map((k) => positions[b + k] - positions[a + k]);
    const w = [0, 1, 2].map((k) => positions[c + k] - positions[a + k]);
    const cross = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    for (const v of [a, b, c]) for (let k = 0; k < 3; k++) n[v + k] += cross[k];
  }
  for (let v = 0; v < n.length; v += 3) {
    const l = Math.hypot(n[v], n[v + 1], n[v + 2]) || 1;
    for (let k = 0; k < 3; k++) n[v + k] /= l;
  }
  return n;
}

/** Eyes in one primitive: the two spheres' triangles, the second's indices shifted. */
function merge(a: Primitive, b: Primitive): Primitive {
  const positions = new Float32Array(3 * (a.vertexCount + b.vertexCount));
  positions.set(a.positions);
  positions.set(b.positions, 3 * a.vertexCount);
  const indices = new Uint32Array(a.indices!.length + b.indices!.length);
  indices.set(a.indices!);
  indices.set(
    b.indices!.map((i) => i + a.vertexCount),
    a.indices!.length,
  );
  return { ...a, vertexCount: a.vertexCount + b.vertexCount, positions, indices };
}

export function layeredHumanoid(): RigDocument {
  const { document, parts } = makeMessyCharacter({ arms: 'a-pose', resolution: 72 });
  const byName = new Map(parts.map((p, i) => [p.name, document.meshes[0].primitives[i]]));
  const body = byName.get('body')!;
  const jacket = byName.get('jacket')!;
  const eyes = merge(byName.get('eye.L')!, byName.get('eye.R')!);
  const primitives = [body, jacket, eyes].map((p, i): Primitive => ({
    ...p,
    normals: normals(p.positions, p.indices!),
    material: i,
  }));
  const names = ['Body', 'Jacket', 'Eyes'];
  return {
    name: 'Layered humanoid',
    skeleton: createSkeleton([
      { name: 'LayeredHumanoid', parent: null },
      ...names.map((name) => ({ name, parent: 'LayeredHumanoid' })),
    ]),
    skins: [],
    meshes: primitives.map((p, i) => ({ name: names[i], primitives: [p], morphWeights: [] })),
    instances: names.map((node, mesh) => ({ node, mesh, skin: -1, morphWeights: null })),
    materials: [
      { name: 'Skin', baseColorFactor: [0.85, 0.68, 0.55, 1], baseColorTexture: -1, doubleSided: false },
      { name: 'Jacket', baseColorFactor: [0.3, 0.4, 0.6, 1], baseColorTexture: -1, doubleSided: true },
      { name: 'Eyes', baseColorFactor: [0.1, 0.1, 0.12, 1], baseColorTexture: -1, doubleSided: false },
    ],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['LayeredHumanoid'] }],
    scene: 0,
  };
}

async function main(): Promise<void> {
  const out = new URL('../public/models/layered-humanoid.glb', import.meta.url);
  const doc = layeredHumanoid();
  const result = await exportGltf(doc, null, { format: 'glb', basename: 'layered-humanoid' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  writeFileSync(out, result.glb);
  const vertices = doc.meshes.reduce((n, m) => n + m.primitives[0].vertexCount, 0);
  console.log(`wrote ${out.pathname}: ${vertices} vertices, ${result.glb.length} bytes`);
}

if (process.argv[1] && import.meta.url.endsWith(process.argv[1].replace(/^.*\//, ''))) await main();
