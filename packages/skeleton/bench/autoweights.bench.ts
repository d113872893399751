// Automatic weights: time on synthetic meshes, and quality against artist weights on sample models.
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import type { SkinWeights } from '../src/mesh/mesh.types';
import type { Vec3 } from '../src/rig/transform';
import {
  boneSegmentsFromSkeleton,
  computeAutomaticWeights,
  computeNearestBoneWeights,
  type BindInput,
  type BoneSegment,
} from '../src/weights';

/**
 * A starfish: `arms` tubes radiating from the origin, overlapping there (separate, interpenetrating
 * parts, as many game characters are built), each bent and tapered, with `bonesPerArm` bones along it.
 * UV-style seams are split (the first column is duplicated) so that welding is exercised.
 */
export function starfish(arms: number, bonesPerArm: number, around: number, rings: number): BindInput {
  const positions: number[] = [];
  const indices: number[] = [];
  const bones: BoneSegment[] = [];
  const length = 1;
  const centre = (a: number, s: number): Vec3 => {
    const angle = (2 * Math.PI * a) / arms;
    const r = 0.05 + s * length;
    const lift = 0.15 * Math.sin(3 * s);
    return [r * Math.cos(angle), lift, r * Math.sin(angle)];
  };
  for (let a = 0; a < arms; a++) {
    const base = positions.length / 3;
    const angle = (2 * Math.PI * a) / arms;
    const side: Vec3 = [-Math.sin(angle), 0, Math.cos(angle)];
    for (let r = 0; r <= rings; r++) {
      const s = r / rings;
      const c = centre(a, s);
      const radius = 0.08 * (1 - 0.6 * s);
      for (let k = 0; k <= around; k++) {
        const t = (2 * Math.PI * k) / around;
        const u = Math.cos(t) * radius,
          w = Math.sin(t) * radius;
        positions.push(c[0] + side[0] * u, c[1] + w, c[2] + side[2] * u);
      }
    }
    const cols = around + 1;
    for (let r = 0; r < rings; r++) {
      for (let k = 0; k < around; k++) {
        const i = base + r * cols + k;
        indices.push(i, i + cols, i + 1, i + 1, i + cols, i + cols + 1);
      }
    }
    const start = positions.length / 3;
    positions.push(...centre(a, 0));
    const end = positions.length / 3;
    positions.push(...centre(a, 1));
    for (let k = 0; k < around; k++) {
      indices.push(start, base + k + 1, base + k);
      indices.push(end, base + rings * cols + k, base + rings * cols + k + 1);
    }
    for (let b = 0; b < bonesPerArm; b++) {
      bones.push({ name: `arm${a}.${b}`, head: centre(a, b / bonesPerArm), tail: centre(a, (b + 1) / bonesPerArm) });
    }
  }
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices), bones };
}

/** Best wall-clock and CPU time (ms) of `repeats` binds after a warm-up. CPU time shows the cost when others share the machine. */
function timeBind(input: BindInput, repeats: number): { wall: number; cpu: number } {
  computeAutomaticWeights(input); // warm-up (JIT)
  let wall = Infinity,
    cpu = Infinity;
  for (let i = 0; i < repeats; i++) {
    const t0 = performance.now();
    const c0 = process.cpuUsage();
    computeAutomaticWeights(input);
    const c1 = process.cpuUsage(c0);
    wall = Math.min(wall, performance.now() - t0);
    cpu = Math.min(cpu, (c1.user + c1.system) / 1000);
  }
  return { wall, cpu };
}

function speedBench(name: string, around: number, rings: number, target: string): Benchmark {
  return {
    name,
    run(): BenchResult {
      const input = starfish(5, 10, around, rings);
      const { wall, cpu } = timeBind(input, 2);
      return {
        ours: wall,
        peer: null,
        unit: 'ms',
        higherIsBetter: false,
        note: `${input.positions.length / 3} vertices, ${input.bones.length} bones, best of 2 (CPU ${cpu.toFixed(0)} ms); target ${target}`,
      };
    },
  };
}

export const benchmarks: Benchmark[] = [
  speedBench('autoweights.synthetic-20k', 32, 124, '≤ 1500 ms'),
  speedBench('autoweights.synthetic-100k', 64, 311, '≤ 6000 ms'),
];

// ---- Quality against artist weights -------------------------------------------------------------

interface SkinnedSample {
  input: BindInput;
  /** Artist weights as a dense vertex × joint table. */
  artist: Float32Array;
  jointCount: number;
}

/** Positions, triangles, rest skeleton (from the inverse bind matrices) and artist weights of each skinned primitive. */
async function loadSkinned(file: string): Promise<SkinnedSample[]> {
  const { NodeIO } = await import('@gltf-transform/core');
  const { mat4 } = await import('gl-matrix');
  const document = await new NodeIO().read(file);
  const root = document.getRoot();
  const samples: SkinnedSample[] = [];
  for (const node of root.listNodes()) {
    const skin = node.getSkin();
    const mesh = node.getMesh();
    if (!skin || !mesh) continue;
    const joints = skin.listJoints();
    const ibm = skin.getInverseBindMatrices()?.getArray();
    const bind = new Float64Array(16 * joints.length);
    const m = new Float64Array(16);
    joints.forEach((_, j) => {
      if (ibm) m.set(ibm.subarray(16 * j, 16 * j + 16));
      else mat4.identity(m);
      mat4.invert(bind.subarray(16 * j, 16 * j + 16), m);
    });
    const parents = joints.map((joint) => {
      for (let p = joint.getParentNode(); p; p = p.getParentNode()) {
        const index = joints.indexOf(p);
        if (index >= 0) return index;
      }
      return -1;
    });
    // All primitives of the mesh as one bind input, as Blender joins them into one object.
    const positions: number[] = [];
    const indices: number[] = [];
    const artist: number[] = [];
    for (const primitive of mesh.listPrimitives()) {
      const position = primitive.getAttribute('POSITION');
      const jointsAttr = primitive.getAttribute('JOINTS_0');
      const weightsAttr = primitive.getAttribute('WEIGHTS_0');
      if (!position || !jointsAttr || !weightsAttr) continue;
      const base = positions.length / 3;
      const n = position.getCount();
      const p: number[] = [0, 0, 0],
        jv: number[] = [0, 0, 0, 0],
        wv: number[] = [0, 0, 0, 0];
      for (let v = 0; v < n; v++) {
        position.getElement(v, p);
        positions.push(...p);
        jointsAttr.getElement(v, jv);
        weightsAttr.getElement(v, wv);
        const row = new Array(joints.length).fill(0);
        const sum = wv.reduce((a, b) => a + b, 0) || 1;
        for (let k = 0; k < 4; k++) row[jv[k]] += wv[k] / sum;
        artist.push(...row);
      }
      const primitiveIndices = primitive.getIndices()?.getArray();
      if (primitiveIndices) for (const i of primitiveIndices) indices.push(base + i);
      else for (let i = 0; i < n; i++) indices.push(base + i);
    }
    const meshPositions = Float32Array.from(positions);
    const bones = boneSegmentsFromSkeleton(
      bind,
      parents,
      joints.map((j) => j.getName()),
      { fitLeavesTo: meshPositions },
    );
    samples.push({
      input: { positions: meshPositions, indices: Uint32Array.from(indices), bones },
      artist: Float32Array.from(artist),
      jointCount: joints.length,
    });
  }
  return samples;
}

/** Mean ½·L1 distance per vertex to the artist weights, and the share of vertices whose strongest joint matches. */
function compare(sample: SkinnedSample, ours: SkinWeights): { error: number; match: number } {
  const J = sample.jointCount;
  const n = sample.input.positions.length / 3;
  const row = new Float32Array(J);
  let error = 0,
    match = 0;
  for (let v = 0; v < n; v++) {
    row.fill(0);
    for (let k = 0; k < ours.influences; k++)
      row[ours.joints[ours.influences * v + k]] += ours.weights[ours.influences * v + k];
    let l1 = 0,
      bestOurs = 0,
      bestArtist = 0;
    for (let j = 0; j < J; j++) {
      const a = sample.artist[v * J + j];
      l1 += Math.abs(row[j] - a);
      if (row[j] > row[bestOurs]) bestOurs = j;
      if (a > sample.artist[v * J + bestArtist]) bestArtist = j;
    }
    error += 0.5 * l1;
    if (bestOurs === bestArtist) match++;
  }
  return { error: error / n, match: match / n };
}

const assets = resolve(import.meta.dirname, '../../../../shared/assets/gltf');

function qualityBench(model: string, file: string): Benchmark {
  return {
    name: `autoweights.quality.${model}`,
    async run(): Promise<BenchResult> {
      const path = resolve(assets, file);
      if (!existsSync(path)) throw new Error(`missing sample ${path}`);
      const samples = await loadSkinned(path);
      let ours = 0,
        nearest = 0,
        oursMatch = 0,
        nearestMatch = 0,
        vertices = 0,
        ms = 0;
      for (const sample of samples) {
        const n = sample.input.positions.length / 3;
        const t0 = performance.now();
        const auto = compare(sample, computeAutomaticWeights(sample.input));
        ms += performance.now() - t0;
        const near = compare(sample, computeNearestBoneWeights(sample.input));
        ours += auto.error * n;
        oursMatch += auto.match * n;
        nearest += near.error * n;
        nearestMatch += near.match * n;
        vertices += n;
      }
      return {
        ours: ours / vertices,
        peer: nearest / vertices,
        unit: '½L1',
        higherIsBetter: false,
        note:
          `mean weight error vs artist; peer = nearest-bone baseline (Blender: autoweights.deform.*); strongest bone matches ` +
          `${((100 * oursMatch) / vertices).toFixed(1)}% ours vs ${((100 * nearestMatch) / vertices).toFixed(1)}% nearest; ` +
          `${vertices} vertices, bind ${ms.toFixed(0)} ms`,
      };
    },
  };
}

benchmarks.push(
  qualityBench('CesiumMan', 'CesiumMan/glTF-Binary/CesiumMan.glb'),
  qualityBench('Fox', 'Fox/glTF-Binary/Fox.glb'),
  qualityBench('RiggedFigure', 'RiggedFigure/glTF-Binary/RiggedFigure.glb'),
  qualityBench('BrainStem', 'BrainStem/glTF-Binary/BrainStem.glb'),
  qualityBench('RiggedSimple', 'RiggedSimple/glTF-Binary/RiggedSimple.glb'),
);
