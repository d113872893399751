// Weight bleed on a messy character (issue 19): a closed body with a jacket shell, separate eyes, a hair cap, a
// belt through the waist, thighs touching and hands on the hips. One row per method, ours = the share of
// vertices that bleed (bleed.ts: > 0.05 of their weight from a limb that neither is nor borders their own), peer =
// Blender's automatic weights on the same mesh and skeleton in the same run (where Blender runs). And the voxel
// bind's time for 50k vertices / 60 bones on one core, against bone heat's on the same mesh. Each row also says on
// how many vertices the strongest bone is of a limb the vertex was not built from (the character's limbAt).
import { mkdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import {
  computeAutomaticWeights,
  computeVoxelWeights,
  edits,
  limbsBorder,
  limbsOfJoints,
  measureBleed,
  type Limb,
  type BindMethod,
  type RigDocument,
  type SkinWeights,
} from '@bonework/skeleton';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { starfish } from '../../skeleton/bench/autoweights.bench';
import { makeMessyCharacter } from '../../skeleton/test/messyCharacter';
import { exportGltf } from '../src/export/exportGltf';
import { blenderWeights, runBlender } from './autoweights.bench';

/** Grid cells along the height of the body and jacket: about 20k vertices in all. */
const RESOLUTION = 110;
const TARGET = '≤ 0.5 %';

interface Measured {
  readonly share: number;
  /** Per cent of the vertices clear of a contact whose strongest bone is of a limb they were not built from. */
  readonly wrongLimb: number;
  readonly unweighted: number;
  readonly vertices: number;
  readonly cpu?: number;
}

let character: Promise<{ target: edits.BindTarget; bound: RigDocument; rows: Map<string, Measured> }> | null = null;

function cpuOf<T>(run: () => T): { value: T; cpu: number } {
  const c0 = process.cpuUsage();
  const value = run();
  const c = process.cpuUsage(c0);
  return { value, cpu: (c.user + c.system) / 1000 };
}

/** Every method once on the same character (Blender's from its cache when the mesh has not changed). */
function measureAll() {
  character ??= (async () => {
    const { document, limbAt } = makeMessyCharacter({ resolution: RESOLUTION });
    const target = edits.bindTarget(document, 0);
    const limbs = limbsOfJoints(document.skeleton, target.joints);
    // The limbs by construction: no bleed is easy (one bone per vertex), the right limb per vertex is the other half.
    const P = target.input.positions;
    const truth = Array.from({ length: P.length / 3 }, (_, v) => limbAt([P[3 * v], P[3 * v + 1], P[3 * v + 2]]));
    const wrongLimb = (w: SkinWeights) => {
      let counted = 0,
        wrong = 0;
      truth.forEach((t, v) => {
        if (t.clearance < 0.01) return; // where two limbs touch, either may be meant
        counted++;
        let own: Limb | null = null,
          best = 0;
        for (let s = w.influences * v; s < w.influences * (v + 1); s++) {
          const limb = limbs[w.joints[s]];
          if (limb && w.weights[s] > best) [best, own] = [w.weights[s], limb];
        }
        if (!own || !limbsBorder(own, t.limb)) wrong++;
      });
      return (100 * wrong) / counted;
    };
    const measure = (w: SkinWeights, cpu?: number): Measured => {
      const r = measureBleed(w, limbs);
      return { share: 100 * r.share, wrongLimb: wrongLimb(w), unweighted: r.unweighted, vertices: r.vertexCount, cpu };
    };
    const rows = new Map<string, Measured>();
    for (const method of ['voxel', 'heat', 'automatic', 'nearest'] as BindMethod[]) {
      const { value, cpu } = cpuOf(() => edits.bindWeights(target, method));
      rows.set(method, measure(value, cpu));
    }
    // Blender binds the character as a skinned glTF (any weights: its script clears them and binds again).
    const bound = edits.bind(document, { method: 'nearest' });
    const out = await exportGltf(bound, null, { format: 'glb', basename: 'messy-character' });
    if (out.format !== 'glb') throw new Error('expected a GLB');
    const dir = join(tmpdir(), 'bonework-bleed');
    mkdirSync(dir, { recursive: true });
    const file = join(dir, 'messy-character.glb');
    writeFileSync(file, out.glb);
    const report = runBlender(file);
    if (typeof report !== 'string') {
      const primitives = bound.meshes[0].primitives;
      const { set, matched } = blenderWeights(
        bound,
        report,
        primitives.map((p) => p.positions),
        1.8,
      );
      if (matched < 0.99) throw new Error(`only ${(100 * matched).toFixed(1)} % of Blender's vertices matched ours`);
      const n = primitives.reduce((s, p) => s + p.vertexCount, 0);
      const merged = { influences: 4 as const, joints: new Uint16Array(4 * n), weights: new Float32Array(4 * n) };
      primitives.forEach((_, k) => {
        merged.joints.set(set.skins[k].joints, 4 * target.firstVertex[k]);
        merged.weights.set(set.skins[k].weights, 4 * target.firstVertex[k]);
      });
      const blender = measure(merged, 1000 * report.parentSetSeconds);
      rows.set('blender', {
        ...blender,
        unweighted: set.unweighted.reduce((s, u) => s + u.reduce((a, b) => a + b, 0), 0),
      });
    } else rows.set('blender-missing', { share: NaN, wrongLimb: NaN, unweighted: 0, vertices: 0, cpu: undefined });
    return { target, bound, rows };
  })();
  return character;
}

const LABELS: Record<string, string> = {
  voxel: 'geodesic voxel binding',
  heat: 'bone heat alone',
  automatic: 'the automatic choice (heat, voxels where it bleeds)',
  nearest: 'nearest bone (one bone per vertex: it cannot bleed, and deforms worst)',
  blender: "Blender's automatic weights (bone heat)",
};

function bleedBench(method: string): Benchmark {
  return {
    name: `weights.bleed.${method}`,
    async run(): Promise<BenchResult> {
      const { rows } = await measureAll();
      const blender = rows.get('blender');
      const row = method === 'blender' ? blender : rows.get(method);
      if (!row) throw new Error('Blender not run (apt-get install blender python3-numpy)');
      return {
        ours: row.share,
        peer: method === 'blender' || !blender ? null : blender.share,
        unit: '% bleeding',
        higherIsBetter: false,
        note:
          `${LABELS[method]}; ${row.vertices} vertices, ${row.unweighted} unweighted, ` +
          `${row.wrongLimb.toFixed(2)} % on a limb they were not built from` +
          (row.cpu === undefined ? '' : `, ${row.cpu.toFixed(0)} ms CPU`) +
          `; peer Blender; target ${TARGET}`,
      };
    },
  };
}

/** The voxel bind on 50k vertices / 60 bones (a starfish of 12 arms of 5 bones), one core, CPU time. */
const timeBench: Benchmark = {
  name: 'weights.bleed.voxel-time-50k',
  run(): BenchResult {
    const input = starfish(12, 5, 32, 130);
    const vertices = input.positions.length / 3;
    computeVoxelWeights(input); // warm-up (JIT)
    let ours = Infinity,
      peer = Infinity;
    let same = 0;
    for (let i = 0; i < 2; i++) {
      const v = cpuOf(() => computeVoxelWeights(input));
      const h = cpuOf(() => computeAutomaticWeights(input));
      ours = Math.min(ours, v.cpu);
      peer = Math.min(peer, h.cpu);
      // Both must give most vertices the same strongest bone (they differ where the arms overlap): the same job.
      same = 0;
      for (let x = 0; x < vertices; x++) if (v.value.joints[4 * x] === h.value.joints[4 * x]) same++;
    }
    if (same < 0.8 * vertices) throw new Error(`voxel and heat disagree on ${vertices - same} strongest bones`);
    return {
      ours,
      peer,
      unit: 'ms CPU',
      higherIsBetter: false,
      note: `${vertices} vertices, ${input.bones.length} bones; peer bone heat on the same mesh; ${((100 * same) / vertices).toFixed(1)} % same strongest bone; target ≤ 5000 ms`,
    };
  },
};

export const benchmarks: Benchmark[] = [
  ...['voxel', 'heat', 'automatic', 'nearest', 'blender'].map(bleedBench),
  timeBench,
];
