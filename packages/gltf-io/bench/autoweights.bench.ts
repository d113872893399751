// Automatic weights against the artist's, and against Blender's automatic weights on the same input:
// strip the weights of RiggedFigure, CesiumMan, Fox and BrainStem, recompute them from the skeleton, and
// measure how far the model's own animation then moves the vertices from where the artist's weights put them.
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { RigRuntime, type Primitive, type RigDocument, type SkinWeights } from '@bonework/skeleton';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { recomputeSkinWeights, type AutoWeightsOptions } from '../src/autoweights';
import { importGltfFile } from '../src/node';

const ROOT = resolve(import.meta.dirname, '../../..');
const ASSETS = resolve(ROOT, '../shared/assets/gltf');
const BLENDER_SCRIPT = join(ROOT, 'scripts/blender/autoweights.py');
const BLENDER_CACHE = join(tmpdir(), 'bonework-blender-autoweights');
/** Animation samples over the first clip, its ends included. */
const SAMPLES = 20;

const MODELS: Record<string, string> = {
  RiggedFigure: 'RiggedFigure/glTF-Binary/RiggedFigure.glb',
  CesiumMan: 'CesiumMan/glTF-Binary/CesiumMan.glb',
  Fox: 'Fox/glTF-Binary/Fox.glb',
  BrainStem: 'BrainStem/glTF-Binary/BrainStem.glb',
};

/** One set of weights for every skinned primitive (in document order), in its skin's joint indices. */
interface WeightSet {
  readonly skins: readonly SkinWeights[];
  /** Per primitive, 1 where a vertex has no weight at all (it then stays at rest, as in Blender). */
  readonly unweighted: readonly Uint8Array[];
}

interface Quality {
  /** Mean ½·L1 distance per vertex to the artist weights. */
  readonly weightError: number;
  /** Share of vertices whose strongest joint is the artist's. */
  readonly match: number;
  readonly unweighted: number;
  /** Mean and max vertex distance to the artist-weight skinning over the clip, / bounding-box diagonal. */
  readonly meanDeform: number;
  readonly maxDeform: number;
}

interface ModelEvaluation {
  readonly vertices: number;
  readonly joints: number;
  readonly ours: Quality;
  readonly nearest: Quality;
  readonly blender: Quality | null;
  readonly blenderNote: string;
  readonly oursSeconds: number;
  readonly blenderSeconds: number | null;
}

/** The skinned primitives of a document, with their instance, in document order. */
function skinnedPrimitives(
  document: RigDocument,
): { instance: number; primitive: number; data: Primitive; joints: number }[] {
  const seen = new Set<number>();
  const out: { instance: number; primitive: number; data: Primitive; joints: number }[] = [];
  document.instances.forEach((instance, i) => {
    if (instance.skin < 0 || seen.has(instance.mesh)) return;
    seen.add(instance.mesh);
    document.meshes[instance.mesh].primitives.forEach((data, p) => {
      if (data.skin) out.push({ instance: i, primitive: p, data, joints: document.skins[instance.skin].joints.length });
    });
  });
  return out;
}

function withWeights(document: RigDocument, set: WeightSet): RigDocument {
  const replaced = new Map<Primitive, SkinWeights>();
  skinnedPrimitives(document).forEach((p, k) => replaced.set(p.data, set.skins[k]));
  return {
    ...document,
    meshes: document.meshes.map((mesh) => ({
      ...mesh,
      primitives: mesh.primitives.map((p) => (replaced.has(p) ? { ...p, skin: replaced.get(p)! } : p)),
    })),
  };
}

function weightSetOf(document: RigDocument): WeightSet {
  const primitives = skinnedPrimitives(document);
  return {
    skins: primitives.map((p) => p.data.skin!),
    unweighted: primitives.map((p) => new Uint8Array(p.data.vertexCount)),
  };
}

/** World positions of every skinned primitive for each animation sample (rest pose at index 0 when no clip). */
function skinnedFrames(
  document: RigDocument,
  set: WeightSet | null,
  rest: readonly Float32Array[] | null,
): Float32Array[][] {
  const runtime = new RigRuntime(document);
  const primitives = skinnedPrimitives(document);
  const clip = document.clips.length > 0 ? 0 : null;
  const duration = clip === null ? 0 : document.clips[clip].duration;
  const frames: Float32Array[][] = [];
  for (let s = 0; s < (clip === null ? 1 : SAMPLES); s++) {
    runtime.evaluate(clip, (duration * s) / (SAMPLES - 1));
    frames.push(
      primitives.map((p, k) => {
        const out = new Float32Array(3 * p.data.vertexCount);
        runtime.skinPrimitive(p.instance, p.primitive, out, null);
        const unweighted = set?.unweighted[k];
        if (unweighted && rest)
          for (let v = 0; v < p.data.vertexCount; v++)
            if (unweighted[v]) out.set(rest[k].subarray(3 * v, 3 * v + 3), 3 * v);
        return out;
      }),
    );
  }
  return frames;
}

/** The artist-weight world positions at rest (what Blender sees after import). */
function restPositions(document: RigDocument): Float32Array[] {
  const runtime = new RigRuntime(document).evaluate(null, 0);
  return skinnedPrimitives(document).map((p) => {
    const out = new Float32Array(3 * p.data.vertexCount);
    runtime.skinPrimitive(p.instance, p.primitive, out, null);
    return out;
  });
}

function diagonal(positions: readonly Float32Array[]): number {
  const min = [Infinity, Infinity, Infinity],
    max = [-Infinity, -Infinity, -Infinity];
  for (const p of positions) {
    for (let i = 0; i < p.length; i++) {
      min[i % 3] = Math.min(min[i % 3], p[i]);
      max[i % 3] = Math.max(max[i % 3], p[i]);
    }
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

function quality(
  document: RigDocument,
  artistFrames: Float32Array[][],
  set: WeightSet,
  rest: Float32Array[],
  scale: number,
): Quality {
  const artist = weightSetOf(document);
  const primitives = skinnedPrimitives(document);
  let weightError = 0,
    match = 0,
    unweighted = 0,
    vertices = 0;
  primitives.forEach((p, k) => {
    const row = new Float64Array(p.joints),
      artistRow = new Float64Array(p.joints);
    const ours = set.skins[k],
      theirs = artist.skins[k];
    for (let v = 0; v < p.data.vertexCount; v++) {
      row.fill(0);
      artistRow.fill(0);
      let artistSum = 0;
      for (let i = 0; i < theirs.influences; i++) artistSum += theirs.weights[v * theirs.influences + i];
      for (let i = 0; i < theirs.influences; i++)
        artistRow[theirs.joints[v * theirs.influences + i]] +=
          theirs.weights[v * theirs.influences + i] / (artistSum || 1);
      for (let i = 0; i < ours.influences; i++)
        row[ours.joints[v * ours.influences + i]] += ours.weights[v * ours.influences + i];
      let l1 = 0,
        best = 0,
        artistBest = 0;
      for (let j = 0; j < p.joints; j++) {
        l1 += Math.abs(row[j] - artistRow[j]);
        if (row[j] > row[best]) best = j;
        if (artistRow[j] > artistRow[artistBest]) artistBest = j;
      }
      weightError += 0.5 * l1;
      if (!set.unweighted[k][v] && best === artistBest) match++;
      unweighted += set.unweighted[k][v];
    }
    vertices += p.data.vertexCount;
  });

  const frames = skinnedFrames(withWeights(document, set), set, rest);
  let sum = 0,
    max = 0,
    count = 0;
  frames.forEach((frame, s) =>
    frame.forEach((positions, k) => {
      const reference = artistFrames[s][k];
      for (let i = 0; i < positions.length; i += 3) {
        const d = Math.hypot(
          positions[i] - reference[i],
          positions[i + 1] - reference[i + 1],
          positions[i + 2] - reference[i + 2],
        );
        sum += d;
        max = Math.max(max, d);
        count++;
      }
    }),
  );
  return {
    weightError: weightError / vertices,
    match: match / vertices,
    unweighted: unweighted / vertices,
    meanDeform: sum / count / scale,
    maxDeform: max / scale,
  };
}

// ---- Blender ----------------------------------------------------------------------------------------

export interface BlenderReport {
  readonly parentSetSeconds: number;
  readonly meshes: {
    mesh: string;
    vertices: number;
    unweighted: number;
    bones: string[];
    positions: number[];
    weights: number[][];
  }[];
  readonly log?: string;
}

/** Blender's automatic weights on `file` (cached under the temp dir by input and script hash), or why not. */
export function runBlender(file: string): BlenderReport | string {
  const hash = createHash('sha256')
    .update(readFileSync(file))
    .update(readFileSync(BLENDER_SCRIPT))
    .digest('hex')
    .slice(0, 16);
  mkdirSync(BLENDER_CACHE, { recursive: true });
  const report = join(BLENDER_CACHE, `${hash}.json`);
  if (!existsSync(report)) {
    const run = spawnSync(
      'blender',
      ['-b', '--factory-startup', '--python', BLENDER_SCRIPT, '--', file, join(BLENDER_CACHE, `${hash}.glb`), report],
      {
        encoding: 'utf8',
        timeout: 20 * 60 * 1000,
        maxBuffer: 64 << 20,
      },
    );
    if (run.error)
      return `Blender not run (${(run.error as NodeJS.ErrnoException).code ?? run.error.message}); apt-get install blender python3-numpy`;
    if (!existsSync(report))
      return `Blender failed (exit ${run.status}): ${(run.stderr || run.stdout).trim().split('\n').slice(-1)[0]}`;
    // Kept in the cache entry, so that a rerun still knows whether Blender printed its failure message.
    const json = JSON.parse(readFileSync(report, 'utf8'));
    json.log = /failed to find solution/i.test(run.stdout + run.stderr)
      ? 'failed to find solution for one or more bones'
      : '';
    writeFileSync(report, JSON.stringify(json));
  }
  return JSON.parse(readFileSync(report, 'utf8')) as BlenderReport;
}

/**
 * Blender's weights onto our vertices: every vertex of ours takes the weights of Blender's vertex at the same
 * position (Blender splits and reorders vertices), joints by name. Blender's world space is the mesh's bind
 * space for some imports and the glTF scene's rest pose for others: both are tried, the one that finds more
 * vertices wins. A vertex Blender left without any weight, or that has no counterpart, counts as unweighted.
 */
export function blenderWeights(
  document: RigDocument,
  report: BlenderReport,
  rest: Float32Array[],
  scale: number,
): { set: WeightSet; matched: number } {
  const bindSpace = skinnedPrimitives(document).map((p) => p.data.positions);
  const a = blenderWeightsAt(document, report, bindSpace, scale);
  const b = blenderWeightsAt(document, report, rest, scale);
  return a.matched >= b.matched ? a : b;
}

function blenderWeightsAt(
  document: RigDocument,
  report: BlenderReport,
  positions: readonly Float32Array[],
  scale: number,
): { set: WeightSet; matched: number } {
  const primitives = skinnedPrimitives(document);
  const skins = primitives.map((p) => document.skins[document.instances[p.instance].skin]);
  const tolerance = 1e-4 * scale;
  const cell = (x: number) => Math.floor(x / tolerance);
  const grid = new Map<string, { mesh: number; vertex: number }[]>();
  report.meshes.forEach((mesh, m) => {
    for (let v = 0; v < mesh.vertices; v++) {
      const key = `${cell(mesh.positions[3 * v])},${cell(mesh.positions[3 * v + 1])},${cell(mesh.positions[3 * v + 2])}`;
      const bucket = grid.get(key) ?? [];
      bucket.push({ mesh: m, vertex: v });
      grid.set(key, bucket);
    }
  });
  let matched = 0,
    total = 0;
  const set = { skins: [] as SkinWeights[], unweighted: [] as Uint8Array[] };
  primitives.forEach((p, k) => {
    const n = p.data.vertexCount;
    const jointIndex = new Map(skins[k].joints.map((name, j) => [name, j]));
    const joints = new Uint16Array(4 * n),
      weights = new Float32Array(4 * n),
      unweighted = new Uint8Array(n);
    const position = positions[k];
    for (let v = 0; v < n; v++) {
      const x = position[3 * v],
        y = position[3 * v + 1],
        z = position[3 * v + 2];
      let best: { mesh: number; vertex: number } | null = null,
        bestDistance = tolerance;
      for (let dx = -1; dx <= 1; dx++)
        for (let dy = -1; dy <= 1; dy++)
          for (let dz = -1; dz <= 1; dz++) {
            for (const candidate of grid.get(`${cell(x) + dx},${cell(y) + dy},${cell(z) + dz}`) ?? []) {
              const q = report.meshes[candidate.mesh].positions;
              const d = Math.hypot(
                q[3 * candidate.vertex] - x,
                q[3 * candidate.vertex + 1] - y,
                q[3 * candidate.vertex + 2] - z,
              );
              if (d <= bestDistance) {
                bestDistance = d;
                best = candidate;
              }
            }
          }
      total++;
      if (best) matched++;
      const influences: [number, number][] = [];
      if (best) {
        const mesh = report.meshes[best.mesh];
        const pairs = mesh.weights[best.vertex];
        for (let i = 0; i < pairs.length; i += 2) {
          const joint = jointIndex.get(mesh.bones[pairs[i]]);
          if (joint !== undefined) influences.push([joint, pairs[i + 1]]);
        }
      }
      // Blender keeps all influences; its glTF export keeps the 4 largest, renormalized, as here.
      influences.sort((a, b) => b[1] - a[1]);
      const top = influences.slice(0, 4);
      const sum = top.reduce((s, [, w]) => s + w, 0);
      if (sum <= 0) unweighted[v] = 1;
      top.forEach(([j, w], i) => {
        joints[4 * v + i] = j;
        weights[4 * v + i] = sum > 0 ? w / sum : 0;
      });
    }
    set.skins.push({ influences: 4, joints, weights });
    set.unweighted.push(unweighted);
  });
  return { set, matched: matched / total };
}

// ---- The benchmarks ---------------------------------------------------------------------------------

const evaluations = new Map<string, Promise<ModelEvaluation>>();

function evaluate(model: string): Promise<ModelEvaluation> {
  let evaluation = evaluations.get(model);
  if (!evaluation) evaluations.set(model, (evaluation = evaluateModel(model)));
  return evaluation;
}

/** All figures of one model; `heat` tries other bind options (the benchmarks use the defaults). */
export async function evaluateModel(model: string, heat: AutoWeightsOptions['heat'] = {}): Promise<ModelEvaluation> {
  const file = join(ASSETS, MODELS[model]);
  if (!existsSync(file)) throw new Error(`missing sample ${file}`);
  const { document } = await importGltfFile(file);
  const rest = restPositions(document);
  const scale = diagonal(rest);
  const artistFrames = skinnedFrames(document, null, null);
  const primitives = skinnedPrimitives(document);

  const t0 = performance.now();
  const bound = recomputeSkinWeights(document, { method: 'heat', heat });
  const oursSeconds = (performance.now() - t0) / 1000;
  const nearest = recomputeSkinWeights(document, { method: 'nearest' });
  const ours = quality(document, artistFrames, weightSetOf(bound.document), rest, scale);
  const near = quality(document, artistFrames, weightSetOf(nearest.document), rest, scale);

  const report = runBlender(file);
  let blender: Quality | null = null,
    blenderNote: string,
    blenderSeconds: number | null = null;
  if (typeof report === 'string') blenderNote = report;
  else {
    const { set, matched } = blenderWeights(document, report, rest, scale);
    blender = quality(document, artistFrames, set, rest, scale);
    blenderSeconds = report.parentSetSeconds;
    blenderNote =
      `Blender ${(100 * blender.unweighted).toFixed(1)}% unweighted${report.log ? ` ("${report.log}")` : ''}, ` +
      `${(100 * matched).toFixed(1)}% of vertices found in its output`;
  }
  return {
    vertices: primitives.reduce((s, p) => s + p.data.vertexCount, 0),
    joints: Math.max(...primitives.map((p) => p.joints)),
    ours,
    nearest: near,
    blender,
    blenderNote,
    oursSeconds,
    blenderSeconds,
  };
}

const pct = (x: number) => `${(100 * x).toFixed(2)}%`;

function deformBench(model: string): Benchmark {
  return {
    name: `autoweights.deform.${model}`,
    async run(): Promise<BenchResult> {
      const e = await evaluate(model);
      const b = e.blender;
      const three = (f: (q: Quality) => string) => `${f(e.ours)} / ${b ? f(b) : '—'} / ${f(e.nearest)}`;
      return {
        ours: 100 * e.ours.meanDeform,
        peer: b ? 100 * b.meanDeform : null,
        unit: '% diag',
        higherIsBetter: false,
        note:
          `mean skinned-vertex distance to the artist weights over the first clip (${SAMPLES} samples), ours vs Blender bone heat; ` +
          `ours / Blender / nearest bone: mean ${three((q) => pct(q.meanDeform))}, max ${three((q) => pct(q.maxDeform))}, ` +
          `weight error ½L1 ${three((q) => q.weightError.toFixed(3))}, strongest bone matches ${three((q) => pct(q.match))}, ` +
          `unweighted ${three((q) => pct(q.unweighted))}; ${e.blenderNote}; ${e.vertices} vertices, ${e.joints} joints`,
      };
    },
  };
}

function timeBench(model: string): Benchmark {
  return {
    name: `autoweights.time.${model}`,
    async run(): Promise<BenchResult> {
      const e = await evaluate(model); // its bind warmed the JIT up
      const { document } = await importGltfFile(join(ASSETS, MODELS[model]));
      let seconds = e.oursSeconds,
        cpu = Infinity;
      for (let run = 0; run < 2; run++) {
        const t0 = performance.now();
        const c0 = process.cpuUsage();
        recomputeSkinWeights(document, { method: 'heat' });
        const c1 = process.cpuUsage(c0);
        seconds = Math.min(seconds, (performance.now() - t0) / 1000);
        cpu = Math.min(cpu, (c1.user + c1.system) / 1e6);
      }
      return {
        ours: seconds,
        peer: e.blenderSeconds,
        unit: 's',
        higherIsBetter: false,
        note: `recomputeSkinWeights (heat, all meshes), best of 3 (CPU ${cpu.toFixed(2)} s: the machine is shared); peer = Blender's parent_set(ARMATURE_AUTO) alone, timed inside Blender when its result was cached; ${e.vertices} vertices, ${e.joints} joints`,
      };
    },
  };
}

export const benchmarks: Benchmark[] = Object.keys(MODELS).flatMap((model) => [deformBench(model), timeBench(model)]);
