// Per frame: pose evaluation (clip sampling + world matrices) and CPU skinning of every vertex.
// Ours: RigRuntime.evaluate + skinPrimitive (LBS, positions, world space). Peer of skinning.lbs.*, in the same
// run: what a three.js user skinning on the CPU would write — AnimationMixer.update + updateMatrixWorld +
// skeleton.update(), then their own loop over skeleton.boneMatrices (each bone's matrix folded once per frame
// with the mesh's bind matrices, then one affine 3×4 transform per influence), not three's slowest API.
// Before timing, both are set to the same clip time and their world positions compared (max difference in the
// note). skinning.lbs-getvertexposition.* keeps the older comparison with SkinnedMesh.getVertexPosition (a full
// 4×4 multiply per influence per vertex; it reads bone.matrixWorld directly, so skeleton.update() is not needed).
//
// skinning.lbs.* runs the production skinLinear (the wasm SIMD kernel where it is used, see
// linearSkinningKernel). skinning.kernel.* times the skinning alone (no pose evaluation) on the
// synthetic mesh, skinLinear against our own JS loop skinLinearJs, for 4 and 8 influences with and
// without normals; the 8-influence skin adds a second set of 4 small weights to every vertex.
//
// skinning.kernel.wasm-vs-c.* is the kernel's reference: the wasm kernel on resident arrays (ResidentSkin:
// inputs and outputs in wasm memory, only the matrices copied per call), relaxed SIMD's fused multiply-add
// turned on (Node 20 has it behind a V8 flag, Chromium 114+ by default), against the same algorithm in C with
// 128-bit FMA intrinsics (bench/c/lbs128.c, gcc -O3 -march=native), built and run in the same bench run and
// interleaved batch by batch; both outputs are compared. Skipped with a note where no C compiler is found.
//
// Allocation check (skinning.alloc.*): with no GC between two readings, the growth of
// process.memoryUsage().heapUsed over many frames bounds what a frame allocates. A PerformanceObserver
// counts GCs during the loop; if one ran, the reading is discarded and the loop retried shorter.
// The peer is three.js doing the same frame (AnimationMixer + getVertexPosition), measured the same way.
// Our figure settles at one of two levels from run to run (56 or ~3,100 B/frame on the 100k mesh, 56–73 or
// ~585 on CesiumMan), with GC-free windows either way: what the JIT makes of the frame, not a missed GC.
import { spawnSync } from 'node:child_process';
import { readFileSync, existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { PerformanceObserver } from 'node:perf_hooks';
import { setFlagsFromString } from 'node:v8';
import { quat, vec3 } from 'gl-matrix';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { importGltf } from '../../gltf-io/src/index';
import {
  createSkeleton,
  restWorldMatrices,
  RigRuntime,
  skinFromRest,
  type Clip,
  type RigDocument,
  type SkinningMethod,
  type SkinWeights,
  skinLinear,
  skinLinearJs,
  type Track,
} from '../src/index';
import { WasmSkinner } from '../src/skin/wasm/wasmSkinner';

const ASSETS = resolve(import.meta.dirname, '../../..', '../shared/assets/gltf');
const FRAME = 1 / 60;

/**
 * Frames per CPU second of `frame` (process.cpuUsage, user + system), after a warm-up, over at least
 * `ms` of wall time. CPU time rather than wall time because the machine is shared: another process
 * taking the core would otherwise count against whichever side happened to run then.
 */
function framesPerSecond(frame: (i: number) => void, ms = 1500): number {
  let i = 0;
  const warmUp = performance.now() + 300;
  while (performance.now() < warmUp) frame(i++);
  const start = performance.now();
  const cpu = process.cpuUsage();
  let frames = 0;
  while (performance.now() - start < ms) {
    frame(i++);
    frames++;
  }
  const used = process.cpuUsage(cpu);
  return frames / ((used.user + used.system) / 1e6);
}

// ---- ours -----------------------------------------------------------------------------------

interface OursCase {
  readonly vertices: number;
  frame(i: number): void;
}

function oursCase(doc: RigDocument, clip: number, method: SkinningMethod = 'linear'): OursCase {
  const runtime = new RigRuntime(doc);
  const duration = doc.clips[clip].duration || 1;
  const jobs: { instance: number; primitive: number; out: Float32Array }[] = [];
  doc.instances.forEach((instance, i) => {
    doc.meshes[instance.mesh].primitives.forEach((p, k) =>
      jobs.push({ instance: i, primitive: k, out: new Float32Array(3 * p.vertexCount) }),
    );
  });
  return {
    vertices: jobs.reduce((sum, j) => sum + j.out.length / 3, 0),
    frame(i) {
      runtime.evaluate(clip, (i * FRAME) % duration);
      for (let j = 0; j < jobs.length; j++)
        runtime.skinPrimitive(jobs[j].instance, jobs[j].primitive, jobs[j].out, null, method);
    },
  };
}

function gcCounter(): { readonly count: () => Promise<number>; stop(): void } {
  let count = 0;
  const observer = new PerformanceObserver((list) => (count += list.getEntries().length));
  observer.observe({ entryTypes: ['gc'] });
  return {
    count: async () => {
      // GC entries reach the observer two setImmediate hops after the GC. A bare timer is not enough: on a
      // loaded machine the timer can already be due when the loop resumes, and timers run before immediates.
      await new Promise((r) => setTimeout(r, 10));
      for (let hop = 0; hop < 3; hop++) await new Promise((r) => setImmediate(r));
      return count;
    },
    stop: () => observer.disconnect(),
  };
}

class GcInEveryWindow extends Error {
  constructor() {
    super('a GC ran in every measuring window');
  }
}

/**
 * Bytes allocated per frame in the steady state: after a warm-up long enough for the JIT to settle,
 * the smallest heap growth per frame over three GC-free windows (see the header comment).
 */
async function bytesPerFrame(c: { frame(i: number): void }): Promise<number> {
  let i = 0;
  const warmUp = performance.now() + 1500;
  while (performance.now() < warmUp) c.frame(i++);
  let best = Infinity;
  for (let window = 0, frames = 400; window < 3 && frames >= 25;) {
    const gc = gcCounter();
    const before = await gc.count();
    const heapBefore = process.memoryUsage().heapUsed;
    for (let k = 0; k < frames; k++) c.frame(i++);
    const heapAfter = process.memoryUsage().heapUsed;
    const after = await gc.count();
    gc.stop();
    // A GC ran (seen by the observer, or the heap shrank): the reading means nothing, try a shorter window.
    if (after !== before || heapAfter < heapBefore) {
      frames = Math.floor(frames / 2);
      continue;
    }
    best = Math.min(best, (heapAfter - heapBefore) / frames);
    window++;
  }
  if (best === Infinity) throw new GcInEveryWindow();
  return best;
}

// ---- peer: three.js -------------------------------------------------------------------------

interface PeerCase {
  readonly vertices: number;
  frame(): void;
}

function peerCase(root: THREE.Object3D, clip: THREE.AnimationClip): PeerCase {
  const meshes: THREE.SkinnedMesh[] = [];
  root.traverse((o) => {
    if ((o as THREE.SkinnedMesh).isSkinnedMesh) meshes.push(o as THREE.SkinnedMesh);
  });
  const mixer = new THREE.AnimationMixer(root);
  mixer.clipAction(clip).play();
  const target = new THREE.Vector3();
  return {
    vertices: meshes.reduce((sum, m) => sum + m.geometry.attributes.position.count, 0),
    frame() {
      mixer.update(FRAME);
      root.updateMatrixWorld(true);
      for (const mesh of meshes) {
        const count = mesh.geometry.attributes.position.count;
        for (let v = 0; v < count; v++) mesh.getVertexPosition(v, target);
      }
    },
  };
}

/**
 * The fastest CPU skinning a three.js user would write: per frame, the mixer, the world matrices and
 * skeleton.update() (boneMatrices = matrixWorld · boneInverse), then per bone one matrix
 * M = mesh.matrixWorld · bindMatrixInverse · boneMatrix · bindMatrix (what three's shader applies, folded), and
 * per vertex Σ w · M_j · p in world space, with M as 3×4 affine in one Float32Array.
 */
interface LoopPeer extends PeerCase {
  readonly meshes: readonly { readonly rest: ArrayLike<number>; readonly out: Float32Array }[];
  setTime(seconds: number): void;
}

function loopPeerCase(root: THREE.Object3D, clip: THREE.AnimationClip): LoopPeer {
  const meshes: THREE.SkinnedMesh[] = [];
  root.traverse((o) => {
    if ((o as THREE.SkinnedMesh).isSkinnedMesh) meshes.push(o as THREE.SkinnedMesh);
  });
  const mixer = new THREE.AnimationMixer(root);
  const action = mixer.clipAction(clip);
  action.play();
  const folded = new THREE.Matrix4();
  const jobs = meshes.map((mesh) => ({
    mesh,
    positions: mesh.geometry.attributes.position.array,
    joints: mesh.geometry.attributes.skinIndex.array,
    weights: mesh.geometry.attributes.skinWeight.array,
    affine: new Float32Array(12 * mesh.skeleton.bones.length),
    out: new Float32Array(3 * mesh.geometry.attributes.position.count),
  }));
  const skin = () => {
    root.updateMatrixWorld(true);
    for (const job of jobs) {
      const { mesh, positions, joints, weights, affine, out } = job;
      mesh.skeleton.update();
      const bones = mesh.skeleton.boneMatrices;
      for (let b = 0; b < mesh.skeleton.bones.length; b++) {
        folded
          .fromArray(bones!, 16 * b)
          .premultiply(mesh.bindMatrixInverse)
          .premultiply(mesh.matrixWorld);
        folded.multiply(mesh.bindMatrix);
        const e = folded.elements;
        affine.set([e[0], e[1], e[2], e[4], e[5], e[6], e[8], e[9], e[10], e[12], e[13], e[14]], 12 * b);
      }
      for (let v = 0, n = out.length / 3; v < n; v++) {
        const x = positions[3 * v],
          y = positions[3 * v + 1],
          z = positions[3 * v + 2];
        let ox = 0,
          oy = 0,
          oz = 0;
        for (let k = 0; k < 4; k++) {
          const w = weights[4 * v + k];
          if (w === 0) continue;
          const m = 12 * joints[4 * v + k];
          ox += w * (affine[m] * x + affine[m + 3] * y + affine[m + 6] * z + affine[m + 9]);
          oy += w * (affine[m + 1] * x + affine[m + 4] * y + affine[m + 7] * z + affine[m + 10]);
          oz += w * (affine[m + 2] * x + affine[m + 5] * y + affine[m + 8] * z + affine[m + 11]);
        }
        out[3 * v] = ox;
        out[3 * v + 1] = oy;
        out[3 * v + 2] = oz;
      }
    }
  };
  return {
    vertices: jobs.reduce((sum, j) => sum + j.out.length / 3, 0),
    meshes: jobs.map((j) => ({ rest: j.positions, out: j.out })),
    frame() {
      mixer.update(FRAME);
      skin();
    },
    setTime(seconds) {
      mixer.setTime(seconds);
      skin();
    },
  };
}

/**
 * The largest distance between ours and the peer's world positions at the same clip time, as a share of the
 * model's size. Three.js makes one SkinnedMesh per primitive: each is matched to our primitive with the same
 * rest positions.
 */
function maxDifference(doc: RigDocument, peer: LoopPeer, seconds: number): number {
  const runtime = new RigRuntime(doc).evaluate(0, seconds);
  peer.setTime(seconds);
  let worst = 0;
  let lo = Infinity,
    hi = -Infinity;
  for (const { rest, out } of peer.meshes) {
    let match: Float32Array | null = null;
    doc.instances.forEach((instance, i) =>
      doc.meshes[instance.mesh].primitives.forEach((p, k) => {
        if (match || p.vertexCount * 3 !== out.length) return;
        for (let c = 0; c < Math.min(30, out.length); c++) if (p.positions[c] !== rest[c]) return;
        match = new Float32Array(out.length);
        runtime.skinPrimitive(i, k, match, null, 'linear');
      }),
    );
    if (!match) throw new Error('a three.js skinned mesh has no primitive of ours with the same rest positions');
    const ours: Float32Array = match;
    for (let c = 0; c < out.length; c++) {
      worst = Math.max(worst, Math.abs(ours[c] - out[c]));
      lo = Math.min(lo, out[c]);
      hi = Math.max(hi, out[c]);
    }
  }
  return worst / (hi - lo);
}

/** GLTFLoader in Node cannot decode images: drop textures from the GLB before parsing. */
function withoutTextures(glb: Uint8Array): ArrayBuffer {
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength)));
  delete json.images;
  delete json.textures;
  delete json.samplers;
  for (const m of json.materials ?? []) {
    delete m.normalTexture;
    delete m.occlusionTexture;
    delete m.emissiveTexture;
    delete m.pbrMetallicRoughness?.baseColorTexture;
    delete m.pbrMetallicRoughness?.metallicRoughnessTexture;
  }
  const text = new TextEncoder().encode(
    JSON.stringify(json).padEnd(Math.ceil(JSON.stringify(json).length / 4) * 4, ' '),
  );
  const bin = glb.subarray(20 + jsonLength);
  const out = new Uint8Array(20 + text.length + bin.length);
  const outView = new DataView(out.buffer);
  out.set(glb.subarray(0, 12));
  outView.setUint32(8, out.length, true);
  outView.setUint32(12, text.length, true);
  outView.setUint32(16, 0x4e4f534a, true); // "JSON"
  out.set(text, 20);
  out.set(bin, 20 + text.length);
  return out.buffer;
}

// ---- cases ----------------------------------------------------------------------------------

interface Case {
  readonly label: string;
  document(): Promise<RigDocument>;
  ours(method?: SkinningMethod): Promise<OursCase>;
  peer(): Promise<PeerCase>;
  loopPeer(): Promise<LoopPeer>;
}

function modelCase(model: string): Case {
  const file = resolve(ASSETS, model, 'glTF-Binary', `${model}.glb`);
  const bytes = () => {
    if (!existsSync(file)) throw new Error(`missing ${file}`);
    return new Uint8Array(readFileSync(file));
  };
  const document = async () => (await importGltf(bytes())).document;
  const three = () => new GLTFLoader().parseAsync(withoutTextures(bytes()), '');
  return {
    label: model,
    document,
    async ours(method) {
      return oursCase(await document(), 0, method);
    },
    async peer() {
      const gltf = await three();
      return peerCase(gltf.scene, gltf.animations[0]);
    },
    async loopPeer() {
      const gltf = await three();
      return loopPeerCase(gltf.scene, gltf.animations[0]);
    },
  };
}

/** 100 bones in a branching tree, 100k vertices with 4 influences, every bone animated (5 keys, 2 s). */
function syntheticDocument(): RigDocument {
  let seed = 1;
  const rand = () => ((seed = (seed * 16807) % 2147483647) - 1) / 2147483646;
  const boneCount = 100;
  const vertexCount = 100_000;
  const skeleton = createSkeleton(
    Array.from({ length: boneCount }, (_, i) => ({
      name: `bone${i}`,
      parent: i === 0 ? null : `bone${i % 10 === 0 ? 0 : i - 1}`,
      rest: {
        translation: i === 0 ? [0, 0, 0] : [0.05 * (rand() - 0.5), 0.1, 0.05 * (rand() - 0.5)],
        rotation: [0, 0, 0, 1],
        scale: [1, 1, 1],
      },
    })),
  );
  const names = skeleton.bones.map((b) => b.name);
  const rest = restWorldMatrices(skeleton);
  const positions = new Float32Array(3 * vertexCount);
  const normals = new Float32Array(3 * vertexCount);
  const joints = new Uint16Array(4 * vertexCount);
  const weights = new Float32Array(4 * vertexCount);
  const p = vec3.create();
  for (let v = 0; v < vertexCount; v++) {
    const home = Math.floor(rand() * boneCount);
    vec3.transformMat4(
      p,
      [0.05 * (rand() - 0.5), 0.1 * rand(), 0.05 * (rand() - 0.5)],
      rest.subarray(16 * home, 16 * home + 16),
    );
    positions.set(p, 3 * v);
    normals.set(vec3.normalize(p, [rand() - 0.5, rand() - 0.5, rand() - 0.5]), 3 * v);
    const parent = skeleton.bones[home].parent;
    const near = [home, parent < 0 ? home : parent, Math.min(home + 1, boneCount - 1), Math.floor(rand() * boneCount)];
    const w = [0.55 + rand(), rand() * 0.5, rand() * 0.3, rand() * 0.1];
    const sum = w[0] + w[1] + w[2] + w[3];
    for (let k = 0; k < 4; k++) {
      joints[4 * v + k] = near[k];
      weights[4 * v + k] = w[k] / sum;
    }
  }
  const times = Float32Array.of(0, 0.5, 1, 1.5, 2);
  const tracks: Track[] = names.map((name) => {
    const values = new Float32Array(4 * times.length);
    for (let k = 0; k < times.length; k++) {
      const axis = vec3.normalize(vec3.create(), [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
      values.set(quat.setAxisAngle(quat.create(), axis, k === 0 || k === 4 ? 0 : (rand() - 0.5) * 0.6), 4 * k);
    }
    return { target: name, path: 'rotation', interpolation: 'LINEAR', times, values };
  });
  const clip: Clip = { name: 'wave', duration: 2, tracks };
  return {
    name: 'synthetic',
    skeleton,
    skins: [skinFromRest(skeleton, 'skin', names)],
    meshes: [
      {
        name: 'blob',
        primitives: [
          {
            vertexCount,
            positions,
            normals,
            uvs: null,
            indices: null,
            skin: { influences: 4, joints, weights },
            morphTargets: [],
            material: -1,
          },
        ],
        morphWeights: [],
      },
    ],
    instances: [{ node: 'bone0', mesh: 0, skin: 0, morphWeights: null }],
    materials: [],
    images: [],
    clips: [clip],
    scenes: [{ name: 'scene', roots: ['bone0'] }],
    scene: 0,
  };
}

/** The same synthetic rig rebuilt as a three.js scene, from the same arrays. */
function syntheticThree(doc: RigDocument): { root: THREE.Object3D; clip: THREE.AnimationClip } {
  const bones = doc.skeleton.bones.map((b) => {
    const bone = new THREE.Bone();
    bone.name = b.name;
    bone.position.fromArray(b.rest.translation);
    bone.quaternion.fromArray(b.rest.rotation);
    bone.scale.fromArray(b.rest.scale);
    return bone;
  });
  doc.skeleton.bones.forEach((b, i) => b.parent >= 0 && bones[b.parent].add(bones[i]));
  const primitive = doc.meshes[0].primitives[0];
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(primitive.positions, 3));
  geometry.setAttribute('skinIndex', new THREE.BufferAttribute(primitive.skin!.joints, 4));
  geometry.setAttribute('skinWeight', new THREE.BufferAttribute(primitive.skin!.weights, 4));
  const mesh = new THREE.SkinnedMesh(geometry, new THREE.MeshBasicMaterial());
  const ibm = doc.skins[0].inverseBindMatrices;
  const inverses = bones.map((_, j) => new THREE.Matrix4().fromArray(ibm, 16 * j));
  const root = new THREE.Group();
  root.add(bones[0], mesh);
  mesh.bind(new THREE.Skeleton(bones, inverses), new THREE.Matrix4());
  const tracks = doc.clips[0].tracks.map(
    (t) => new THREE.QuaternionKeyframeTrack(`${t.target}.quaternion`, Array.from(t.times), Array.from(t.values)),
  );
  return { root, clip: new THREE.AnimationClip('wave', doc.clips[0].duration, tracks) };
}

let synthetic: RigDocument | null = null;
const syntheticCase: Case = {
  label: 'synthetic-100k',
  async document() {
    synthetic ??= syntheticDocument();
    return synthetic;
  },
  async ours(method) {
    synthetic ??= syntheticDocument();
    return oursCase(synthetic, 0, method);
  },
  async peer() {
    synthetic ??= syntheticDocument();
    const { root, clip } = syntheticThree(synthetic);
    return peerCase(root, clip);
  },
  async loopPeer() {
    synthetic ??= syntheticDocument();
    const { root, clip } = syntheticThree(synthetic);
    return loopPeerCase(root, clip);
  },
};

/**
 * Ours against three.js with the user's own loop over boneMatrices, after checking both put the vertices in the
 * same place. Measured in interleaved batches (ours, peer, ours, …) so a busy moment of the shared machine falls
 * on both; each side's figure is the median of its batches.
 */
async function lbs(c: Case): Promise<BenchResult> {
  const ours = await c.ours();
  const peer = await c.loopPeer();
  if (ours.vertices !== peer.vertices)
    throw new Error(`vertex counts differ: ours ${ours.vertices}, three.js ${peer.vertices}`);
  const document = await c.document();
  const duration = document.clips[0].duration || 1;
  const difference = Math.max(...[0.25, 0.5, 0.75].map((f) => maxDifference(document, peer, f * duration)));
  if (!(difference < 1e-4)) throw new Error(`ours and the three.js loop differ by ${difference} of the size`);
  const oursRates: number[] = [];
  const peerRates: number[] = [];
  for (let batch = 0; batch < 5; batch++) {
    oursRates.push(framesPerSecond(ours.frame, 600) * ours.vertices);
    peerRates.push(framesPerSecond(() => peer.frame(), 600) * peer.vertices);
  }
  return {
    ours: median(oursRates),
    peer: median(peerRates),
    unit: 'vertices/s',
    higherIsBetter: true,
    note:
      `${ours.vertices} vertices; peer three.js AnimationMixer + skeleton.update + a loop over boneMatrices; ` +
      `max difference ${difference.toExponential(1)} of the size; 5 interleaved batches, CPU time; target ≥ 8×`,
  };
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[sorted.length >> 1];
}

/** The older comparison: three.js's SkinnedMesh.getVertexPosition over every vertex. */
async function lbsGetVertexPosition(c: Case): Promise<BenchResult> {
  const ours = await c.ours();
  const peer = await c.peer();
  if (ours.vertices !== peer.vertices)
    throw new Error(`vertex counts differ: ours ${ours.vertices}, three.js ${peer.vertices}`);
  return {
    ours: framesPerSecond(ours.frame) * ours.vertices,
    peer: framesPerSecond(() => peer.frame()) * peer.vertices,
    unit: 'vertices/s',
    higherIsBetter: true,
    note: `${ours.vertices} vertices; peer three.js AnimationMixer + getVertexPosition (its slowest path)`,
  };
}

/** Skinning only, one variant: ours = skinLinear (wasm where used), peer = the JS loop skinLinearJs. */
function kernelBenchmark(influences: 4 | 8, withNormals: boolean): Benchmark {
  return {
    name: `skinning.kernel.lbs${influences}${withNormals ? '-normals' : ''}.synthetic-100k`,
    run() {
      synthetic ??= syntheticDocument();
      const primitive = synthetic.meshes[0].primitives[0];
      const skin = influences === 4 ? primitive.skin! : eightInfluences(primitive.skin!);
      const matrices = new RigRuntime(synthetic).evaluate(0, 0.5).skinMatrices(0);
      const n = primitive.vertexCount;
      const out = new Float32Array(3 * n);
      const normals = withNormals ? primitive.normals : null;
      const outNormals = withNormals ? new Float32Array(3 * n) : null;
      return {
        ours: framesPerSecond(() => skinLinear(primitive.positions, normals, skin, matrices, out, outNormals)) * n,
        peer: framesPerSecond(() => skinLinearJs(primitive.positions, normals, skin, matrices, out, outNormals)) * n,
        unit: 'vertices/s',
        higherIsBetter: true,
        note: `${n} vertices, skinning only; peer is our JS loop skinLinearJs (the fallback without wasm SIMD)`,
      };
    },
  };
}

/** The first C compiler found (gcc, then cc), or null. */
function cCompiler(): string | null {
  for (const cc of ['gcc', 'cc']) if (!spawnSync(cc, ['--version']).error) return cc;
  return null;
}

/**
 * Resident wasm kernel (relaxed SIMD where the engine has it) against bench/c/lbs128.c, positions only,
 * 5 interleaved batches of CPU time each, after checking both put every vertex in the same place.
 */
function wasmVsCBenchmark(influences: 4 | 8): Benchmark {
  return {
    name: `skinning.kernel.wasm-vs-c.lbs${influences}.synthetic-100k`,
    run(): BenchResult {
      const unit = 'vertices/s';
      const cc = cCompiler();
      if (!cc)
        return { ours: NaN, peer: null, unit, higherIsBetter: true, note: 'skipped: no C compiler (gcc or cc) found' };
      synthetic ??= syntheticDocument();
      const primitive = synthetic.meshes[0].primitives[0];
      const skin = influences === 4 ? primitive.skin! : eightInfluences(primitive.skin!);
      const matrices = new RigRuntime(synthetic).evaluate(0, 0.5).skinMatrices(0);
      const n = primitive.vertexCount;

      const dir = mkdtempSync(join(tmpdir(), 'bonework-lbs128-'));
      const exe = join(dir, 'lbs128');
      const build = spawnSync(cc, ['-O3', '-march=native', '-o', exe, resolve(import.meta.dirname, 'c/lbs128.c')], {
        encoding: 'utf8',
      });
      if (build.status !== 0) throw new Error(`${cc} failed on lbs128.c: ${build.stderr.trim()}`);
      const bytes = (a: Float32Array | Uint16Array) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
      writeFileSync(join(dir, 'matrices.bin'), bytes(matrices));
      writeFileSync(join(dir, 'joints.bin'), bytes(skin.joints));
      writeFileSync(join(dir, 'weights.bin'), bytes(skin.weights));
      writeFileSync(join(dir, 'positions.bin'), bytes(primitive.positions));
      const runC = (ms: number): number => {
        const run = spawnSync(exe, [dir, String(influences), String(ms)], { encoding: 'utf8' });
        if (run.status !== 0) throw new Error(`lbs128 failed: ${run.stderr.trim()}`);
        return Number(run.stdout);
      };

      setFlagsFromString('--experimental-wasm-relaxed-simd');
      const skinner = WasmSkinner.create()!;
      const resident = skinner.residentSkin(skin, n)!;
      resident.positions.set(primitive.positions);
      resident.skin(matrices, false);
      runC(1);
      const c = new Float32Array(readFileSync(join(dir, 'out.bin')).buffer.slice(0));
      let difference = 0;
      const ourOut = resident.outPositions;
      for (let i = 0; i < 3 * n; i++) difference = Math.max(difference, Math.abs(ourOut[i] - c[i]));
      if (!(difference < 1e-4)) throw new Error(`wasm and C differ by ${difference}`);

      const ours: number[] = [];
      const peer: number[] = [];
      for (let batch = 0; batch < 5; batch++) {
        ours.push(framesPerSecond(() => resident.skin(matrices, false), 600) * n);
        peer.push(runC(600));
      }
      // The copying call (skinLinear's contract) and the plain-SIMD build, for the note.
      const out = new Float32Array(3 * n);
      const copying = framesPerSecond(
        () => skinner.skinLinear(primitive.positions, null, skin, matrices, out, null),
        600,
      );
      const plain = WasmSkinner.create({ relaxed: false })!.residentSkin(skin, n)!;
      plain.positions.set(primitive.positions);
      const plainRate = framesPerSecond(() => plain.skin(matrices, false), 600);
      return {
        ours: median(ours),
        peer: median(peer),
        unit,
        higherIsBetter: true,
        note:
          `${n} vertices, ${influences} influences, positions; ours resident wasm, ${skinner.relaxed ? 'relaxed SIMD FMA' : 'plain SIMD (no relaxed SIMD here)'}; ` +
          `peer C 128-bit FMA (${cc} -O3 -march=native); max difference ${difference.toExponential(1)}; ` +
          `plain SIMD resident ${((plainRate * n) / 1e6).toFixed(0)} M/s, copying skinLinear ${((copying * n) / 1e6).toFixed(0)} M/s; ` +
          '5 interleaved batches, CPU time; target ≥ 0.9×',
      };
    },
  };
}

/** The 4-influence skin with a second set of 4 small weights per vertex on other joints, renormalized. */
function eightInfluences(skin: SkinWeights): SkinWeights {
  let seed = 7;
  const rand = () => ((seed = (seed * 16807) % 2147483647) - 1) / 2147483646;
  const n = skin.weights.length / 4;
  const joints = new Uint16Array(8 * n);
  const weights = new Float32Array(8 * n);
  for (let v = 0; v < n; v++) {
    let sum = 0;
    for (let k = 0; k < 8; k++) {
      const w = k < 4 ? skin.weights[4 * v + k] : 0.05 * rand();
      joints[8 * v + k] = k < 4 ? skin.joints[4 * v + k] : Math.floor(rand() * 100);
      weights[8 * v + k] = w;
      sum += w;
    }
    for (let k = 0; k < 8; k++) weights[8 * v + k] /= sum;
  }
  return { influences: 8, joints, weights };
}

export const benchmarks: Benchmark[] = [
  ...[syntheticCase, modelCase('CesiumMan'), modelCase('Fox'), modelCase('BrainStem')].map((c): Benchmark => ({
    name: `skinning.lbs.${c.label.toLowerCase()}`,
    run: () => lbs(c),
  })),
  ...[syntheticCase, modelCase('CesiumMan'), modelCase('Fox'), modelCase('BrainStem')].map((c): Benchmark => ({
    name: `skinning.lbs-getvertexposition.${c.label.toLowerCase()}`,
    run: () => lbsGetVertexPosition(c),
  })),
  {
    name: 'skinning.dqs.synthetic-100k',
    async run() {
      const dqs = await syntheticCase.ours('dualQuaternion');
      const peer = await syntheticCase.peer();
      return {
        ours: framesPerSecond(dqs.frame) * dqs.vertices,
        peer: framesPerSecond(() => peer.frame()) * peer.vertices,
        unit: 'vertices/s',
        higherIsBetter: true,
        note: 'our DQS; three.js has no DQS, so the peer is its LBS',
      };
    },
  },
  kernelBenchmark(4, false),
  kernelBenchmark(4, true),
  kernelBenchmark(8, false),
  kernelBenchmark(8, true),
  wasmVsCBenchmark(4),
  wasmVsCBenchmark(8),
  ...[syntheticCase, modelCase('CesiumMan'), modelCase('BrainStem')].map((c): Benchmark => ({
    name: `skinning.alloc.${c.label.toLowerCase()}`,
    async run() {
      const ours = await bytesPerFrame(await c.ours());
      // three.js frames are 10–30× slower, so its windows last longer and a GC may land in every one:
      // then it has no reading.
      const peer = await bytesPerFrame(await c.peer()).catch((error: unknown) => {
        if (error instanceof GcInEveryWindow) return null;
        throw error;
      });
      return {
        ours,
        peer,
        unit: 'B/frame',
        higherIsBetter: false,
        note:
          'steady-state heapUsed growth per frame, pose evaluation (clip sampling) + LBS; peer three.js AnimationMixer + getVertexPosition' +
          (peer === null ? ' (no reading: a GC ran in every window of ≥ 25 three.js frames)' : ''),
      };
    },
  })),
];
