// Import of BrainStem.glb and Fox.glb into the Bonework model (preflight + direct read) against
// three.js GLTFLoader.parse of the same bytes, in the same run. Lower is better; target ratio ≤ 1.0.
// Each import is timed in CPU time (process.cpuUsage: the machine is shared, and another process taking the
// core would count against whichever side ran then), ours and the peer alternating, and both are checked to
// have read the same vertices.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { importGltf } from '../src/index';
import { preflight } from '../src/preflight';
import { checkInput } from '../src/read';
import { readDirectly } from '../src/import/direct';
import type { RigDocument } from '@bonework/skeleton';
import type { BufferGeometry, Object3D } from 'three';

const ASSETS = fileURLToPath(new URL('../../../../shared/assets/gltf/', import.meta.url));
const RUNS = 61;
const WARMUP = 10;

/**
 * Medians of ours and the peer, run alternately (after a warm-up) so that both see the same load on a
 * shared machine.
 */
async function medians(ours: () => Promise<unknown>, peer: () => Promise<unknown>): Promise<[number, number]> {
  for (let i = 0; i < WARMUP; i++) {
    await ours();
    await peer();
  }
  const times: [number[], number[]] = [[], []];
  for (let i = 0; i < RUNS; i++) {
    for (const [k, run] of [ours, peer].entries()) {
      const start = process.cpuUsage();
      await run();
      const used = process.cpuUsage(start);
      times[k].push((used.user + used.system) / 1000);
    }
  }
  const median = (t: number[]) => t.sort((a, b) => a - b)[t.length >> 1];
  return [median(times[0]), median(times[1])];
}

/**
 * three.js cannot decode images in Node; both sides get the file without its images so that the peer does
 * the same work it does in a browser minus the image decode (which Bonework does not do at import either).
 */
function withoutImages(glb: Uint8Array): Uint8Array {
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength)));
  if (!json.images) return glb;
  delete json.images;
  delete json.textures;
  delete json.samplers;
  for (const material of json.materials ?? []) {
    for (const key of Object.keys(material)) if (/Texture$/.test(key)) delete material[key];
    for (const key of Object.keys(material.pbrMetallicRoughness ?? {}))
      if (/Texture$/.test(key)) delete material.pbrMetallicRoughness[key];
  }
  const text = new TextEncoder().encode(JSON.stringify(json));
  const padded = Math.ceil(text.length / 4) * 4;
  const rest = glb.subarray(20 + jsonLength);
  const out = new Uint8Array(20 + padded + rest.length);
  const outView = new DataView(out.buffer);
  out.set(glb.subarray(0, 20));
  out.fill(0x20, 20, 20 + padded);
  out.set(text, 20);
  out.set(rest, 20 + padded);
  outView.setUint32(8, out.length, true);
  outView.setUint32(12, padded, true);
  return out;
}

/** Where our time goes: the broken-file preflight, and the direct read into the rig model. */
async function breakdown(bytes: Uint8Array): Promise<string> {
  const checked = checkInput(bytes);
  const [checks, reading] = await medians(
    async () => preflight(bytes),
    async () => readDirectly(checked.json, checked.bin, checked.resources, 'bench'),
  );
  return `preflight ${checks.toFixed(1)} + reading ${reading.toFixed(1)} ms`;
}

/** Vertex count and the sum of every position, over all primitives: equal when both read the same geometry. */
function oursGeometry(doc: RigDocument): [number, number] {
  let count = 0,
    sum = 0;
  for (const mesh of doc.meshes)
    for (const p of mesh.primitives) {
      count += p.vertexCount;
      for (const x of p.positions) sum += x;
    }
  return [count, sum];
}

function peerGeometry(scene: Object3D): [number, number] {
  let count = 0,
    sum = 0;
  const seen = new Set<BufferGeometry>();
  scene.traverse((o) => {
    const geometry = (o as { geometry?: BufferGeometry }).geometry;
    if (!geometry || seen.has(geometry)) return;
    seen.add(geometry);
    const position = geometry.attributes.position;
    count += position.count;
    for (let i = 0; i < position.count; i++) sum += position.getX(i) + position.getY(i) + position.getZ(i);
  });
  return [count, sum];
}

async function sameGeometry(bytes: Uint8Array, loader: GLTFLoader, buffer: ArrayBuffer): Promise<string> {
  const [count, sum] = oursGeometry((await importGltf(bytes)).document);
  const [peerCount, peerSum] = peerGeometry((await loader.parseAsync(buffer, '')).scene);
  if (count !== peerCount || Math.abs(sum - peerSum) > 1e-6 * Math.max(1, Math.abs(sum)))
    throw new Error(`ours read ${count} vertices (sum ${sum}), three.js ${peerCount} (sum ${peerSum})`);
  return `both read ${count} vertices`;
}

function importBench(model: string): Benchmark {
  return {
    name: `gltf-io.import.${model.toLowerCase()}`,
    async run(): Promise<BenchResult> {
      const bytes = withoutImages(new Uint8Array(readFileSync(`${ASSETS}${model}/glTF-Binary/${model}.glb`)));
      const loader = new GLTFLoader();
      const buffer = bytes.slice().buffer;
      const same = await sameGeometry(bytes, loader, buffer);
      const [ours, peer] = await medians(
        () => importGltf(bytes),
        () => loader.parseAsync(buffer, ''),
      );
      return {
        ours,
        peer,
        unit: 'ms',
        higherIsBetter: false,
        note: `${await breakdown(bytes)}; ${model}.glb (${(bytes.length / 1024).toFixed(0)} KiB, images stripped), ${same}; median CPU time of ${RUNS}, alternating; peer: three.js GLTFLoader.parse; target ratio ≤ 1.0`,
      };
    },
  };
}

export const benchmarks: Benchmark[] = [importBench('BrainStem'), importBench('Fox')];
