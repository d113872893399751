// Automatic skeleton fitting against known joints: generated characters (their skeleton is the truth), and
// CesiumMan, RiggedFigure and the Fox with their rig removed (the artist's joints are the truth). Per model,
// the mean and worst joint distance as a share of the character's height, and the fitting time (CPU). The
// peer is a proportion chart: the template's joints at fixed fractions of the bounding box, which is what
// "Add template" did before the fit (and what a user without the fit starts from).
import { resolve } from 'node:path';
import {
  RigRuntime,
  fitSkeleton,
  templateSkeleton,
  restWorldMatrices,
  type FitKind,
  type FitSurface,
  type RigDocument,
  type SkeletonFit,
} from '@bonework/skeleton';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { makeCharacter } from '../../skeleton/test/characters';
import { importGltfFile } from '../src/node';

const ASSETS = resolve(import.meta.dirname, '../../../../shared/assets/gltf');

type V3 = readonly [number, number, number];

interface Model {
  readonly kind: FitKind;
  readonly surfaces: FitSurface[];
  /** Truth by template bone name. */
  readonly truth: Map<string, V3>;
  readonly vertices: number;
  /** Fingers per hand fitted (and in the truth). */
  readonly fingers: number;
}

/** The world positions of every primitive at the rest pose, and the rest joints, with the rig dropped. */
function unrigged(document: RigDocument, names: Record<string, string>, kind: FitKind): Model {
  const runtime = new RigRuntime(document).evaluate(null, 0);
  const surfaces: FitSurface[] = [];
  let vertices = 0;
  for (const [i, instance] of document.instances.entries()) {
    const node = runtime.pose.worldViews[runtime.layout.indexOf(instance.node)];
    for (const [p, primitive] of document.meshes[instance.mesh].primitives.entries()) {
      // The runtime's skinned positions are in world space; a rigid mesh is placed by its node.
      const world = new Float32Array(primitive.positions.length);
      if (instance.skin >= 0) runtime.skinPrimitive(i, p, world, null);
      else {
        const local = primitive.positions;
        for (let v = 0; v < local.length; v += 3)
          for (let c = 0; c < 3; c++)
            world[v + c] = node[c] * local[v] + node[4 + c] * local[v + 1] + node[8 + c] * local[v + 2] + node[12 + c];
      }
      surfaces.push({ positions: world, indices: primitive.indices });
      vertices += primitive.vertexCount;
    }
  }
  const truth = new Map<string, V3>();
  for (const [ours, theirs] of Object.entries(names)) {
    const m = runtime.pose.worldViews[runtime.layout.indexOf(theirs)];
    if (!m) throw new Error(`no joint ${theirs}`);
    truth.set(ours, [m[12], m[13], m[14]]);
  }
  return { kind, surfaces, truth, vertices, fingers: 0 };
}

const sides = (pairs: Record<string, string>, left: string, right: string) =>
  Object.fromEntries(
    Object.entries(pairs).flatMap(([ours, theirs]) => [
      [`${ours}.L`, theirs.replace('#', left)],
      [`${ours}.R`, theirs.replace('#', right)],
    ]),
  );

async function fileModel(file: string, names: Record<string, string>, kind: FitKind): Promise<Model> {
  const { document } = await importGltfFile(resolve(ASSETS, file));
  return unrigged(document, names, kind);
}

/** The scored joints of the artists' rigs (their shoulder joint is a clavicle, so it is left out). */
const CESIUM_MAN = {
  Neck: 'Skeleton_neck_joint_1',
  Head: 'Skeleton_neck_joint_2',
  ...sides({ UpperLeg: 'leg_joint_#_1', LowerLeg: 'leg_joint_#_2', Foot: 'leg_joint_#_3' }, 'L', 'R'),
  'LowerArm.L': 'Skeleton_arm_joint_L__3_',
  'Hand.L': 'Skeleton_arm_joint_L__2_',
  'LowerArm.R': 'Skeleton_arm_joint_R__2_',
  'Hand.R': 'Skeleton_arm_joint_R__3_',
};
const RIGGED_FIGURE = {
  Neck: 'neck_joint_1',
  Head: 'neck_joint_2',
  ...sides(
    {
      UpperLeg: 'leg_joint_#_1',
      LowerLeg: 'leg_joint_#_2',
      Foot: 'leg_joint_#_3',
      LowerArm: 'arm_joint_#_2',
      Hand: 'arm_joint_#_3',
    },
    'L',
    'R',
  ),
};
// The Fox's back leg has four joints to the template's three: its foot joint (the hock) is left out.
const FOX = {
  Hips: 'b_Hip_01',
  Chest: 'b_Spine02_03',
  Neck: 'b_Neck_04',
  Head: 'b_Head_05',
  ...sides(
    {
      FrontUpperLeg: 'b_#UpperArm_0',
      FrontLowerLeg: 'b_#ForeArm_0',
      FrontFoot: 'b_#Hand_0',
      BackUpperLeg: 'b_#Leg01_0',
      BackLowerLeg: 'b_#Leg02_0',
    },
    'Left',
    'Right',
  ),
};

/** Fox joint names carry a running number after `_0`: find the full name by its prefix. */
function withNumbers(document: RigDocument, names: Record<string, string>): Record<string, string> {
  const all = document.skeleton.bones.map((b) => b.name);
  return Object.fromEntries(
    Object.entries(names).map(([ours, theirs]) => [ours, all.find((n) => n.startsWith(theirs)) ?? theirs]),
  );
}

function generated(seed: number, armDrop: number, kind: FitKind = 'humanoid', fingers = 0): Model {
  const c = makeCharacter({ seed, armDrop, kind, fingers, resolution: kind === 'humanoid' ? 175 : 110 });
  return {
    kind,
    surfaces: [{ positions: c.primitive.positions, indices: c.primitive.indices }],
    truth: new Map([...c.joints].map(([n, p]) => [n, p as V3])),
    vertices: c.primitive.vertexCount,
    fingers,
  };
}

const isFinger = (name: string) => /^(Thumb|Index|Middle|Ring|Little)\d/.test(name);

/** The proportion chart: the template scaled into the bounding box, as "Add template" places it. */
function chart(model: Model): Map<string, V3> {
  const min = [Infinity, Infinity, Infinity],
    max = [-Infinity, -Infinity, -Infinity];
  for (const s of model.surfaces)
    for (let v = 0; v < s.positions.length; v += 3)
      for (let a = 0; a < 3; a++) {
        min[a] = Math.min(min[a], s.positions[v + a]);
        max[a] = Math.max(max[a], s.positions[v + a]);
      }
  const origin: [number, number, number] = [(min[0] + max[0]) / 2, min[1], (min[2] + max[2]) / 2];
  const skeleton =
    model.kind === 'humanoid'
      ? templateSkeleton('humanoid', { height: max[1] - min[1], origin, fingers: model.fingers })
      : templateSkeleton('quadruped', { length: max[2] - min[2], origin });
  const world = restWorldMatrices(skeleton);
  return new Map(skeleton.bones.map((b, i) => [b.name, [world[16 * i + 12], world[16 * i + 13], world[16 * i + 14]]]));
}

/** Mean and worst error of the scored joints `which` picks (the body's by default, fingers apart). */
function score(model: Model, joints: ReadonlyMap<string, V3>, which = (name: string) => !isFinger(name)) {
  const ys = model.surfaces.flatMap((s) => {
    let lo = Infinity,
      hi = -Infinity;
    for (let v = 1; v < s.positions.length; v += 3) {
      lo = Math.min(lo, s.positions[v]);
      hi = Math.max(hi, s.positions[v]);
    }
    return [lo, hi];
  });
  const height = Math.max(...ys) - Math.min(...ys);
  let sum = 0,
    worst = 0,
    count = 0;
  for (const [name, truth] of model.truth) {
    if (!which(name)) continue;
    count++;
    const at = joints.get(name);
    if (!at) throw new Error(`${name} was not placed`);
    const d = Math.hypot(at[0] - truth[0], at[1] - truth[1], at[2] - truth[2]) / height;
    sum += d;
    worst = Math.max(worst, d);
  }
  return { mean: (100 * sum) / Math.max(1, count), worst: 100 * worst };
}

function cpuMs(run: () => void): number {
  const t0 = process.cpuUsage();
  run();
  const t = process.cpuUsage(t0);
  return (t.user + t.system) / 1000;
}

interface Scored {
  readonly mean: number;
  readonly worst: number;
  readonly ms: number;
  readonly fingers: { mean: number; worst: number };
}

interface Measured {
  readonly ours: Scored;
  readonly peer: Scored;
  readonly vertices: number;
}

const cache = new Map<string, Promise<Measured>>();

/** Fits each model 3 times interleaved with the chart, keeps the fastest CPU time of each. */
function measure(name: string, load: () => Model | Promise<Model>): Promise<Measured> {
  let result = cache.get(name);
  if (!result) {
    result = (async () => {
      const model = await load();
      let fit: SkeletonFit | null = null;
      let placed: Map<string, V3> | null = null;
      let ours = Infinity,
        peer = Infinity;
      for (let round = 0; round < 3; round++) {
        ours = Math.min(
          ours,
          cpuMs(() => (fit = fitSkeleton(model.surfaces, model.kind, { fingers: model.fingers }))),
        );
        peer = Math.min(
          peer,
          cpuMs(() => (placed = chart(model))),
        );
      }
      const fitted = new Map(fit!.joints.map((j) => [j.name, j.at]));
      // Both name the template's bones: the same set.
      const chartNames = [...placed!.keys()].sort().join();
      if ([...fitted.keys()].sort().join() !== chartNames)
        throw new Error('the fit and the chart name different bones');
      return {
        ours: { ...score(model, fitted), ms: ours, fingers: score(model, fitted, isFinger) },
        peer: { ...score(model, placed!), ms: peer, fingers: score(model, placed!, isFinger) },
        vertices: model.vertices,
      };
    })();
    cache.set(name, result);
  }
  return result;
}

/** Name, loader, and whether its hands have fingers (scored in a row of their own). */
export const MODELS: [string, () => Model | Promise<Model>, boolean?][] = [
  ['generated-t1', () => generated(11, 0, 'humanoid', 5), true],
  ['generated-t2', () => generated(12, 5)],
  ['generated-a1', () => generated(13, 40, 'humanoid', 5), true],
  ['generated-a2', () => generated(14, 45)],
  ['generated-mid', () => generated(15, 25, 'humanoid', 3), true],
  ['CesiumMan', () => fileModel('CesiumMan/glTF-Binary/CesiumMan.glb', CESIUM_MAN, 'humanoid')],
  ['RiggedFigure', () => fileModel('RiggedFigure/glTF-Binary/RiggedFigure.glb', RIGGED_FIGURE, 'humanoid')],
  [
    'Fox',
    async () => {
      const { document } = await importGltfFile(resolve(ASSETS, 'Fox/glTF-Binary/Fox.glb'));
      return unrigged(document, withNumbers(document, FOX), 'quadruped');
    },
  ],
  ['generated-quadruped', () => generated(16, 0, 'quadruped')],
];

export const benchmarks: Benchmark[] = MODELS.flatMap(([name, load, fingers]): Benchmark[] => [
  {
    name: `autorig.${name}.mean`,
    async run(): Promise<BenchResult> {
      const m = await measure(name, load);
      return {
        ours: m.ours.mean,
        peer: m.peer.mean,
        unit: '% of height',
        higherIsBetter: false,
        note: `mean joint error; peer: proportion chart; target ≤ 2 %`,
      };
    },
  },
  {
    name: `autorig.${name}.worst`,
    async run(): Promise<BenchResult> {
      const m = await measure(name, load);
      return {
        ours: m.ours.worst,
        peer: m.peer.worst,
        unit: '% of height',
        higherIsBetter: false,
        note: `worst joint; target ≤ 5 %`,
      };
    },
  },
  ...(fingers
    ? [
        {
          name: `autorig.${name}.fingers`,
          async run(): Promise<BenchResult> {
            const m = await measure(name, load);
            return {
              ours: m.ours.fingers.mean,
              peer: m.peer.fingers.mean,
              unit: '% of height',
              higherIsBetter: false,
              note: `mean finger joint error (worst ${m.ours.fingers.worst.toFixed(2)} %, chart ${m.peer.fingers.worst.toFixed(2)} %)`,
            };
          },
        },
      ]
    : []),
  {
    name: `autorig.${name}.time`,
    async run(): Promise<BenchResult> {
      const m = await measure(name, load);
      return {
        ours: m.ours.ms,
        peer: m.peer.ms,
        unit: 'ms CPU',
        higherIsBetter: false,
        note: `${m.vertices} vertices; best of 3; target ≤ 2000 ms at 30k`,
      };
    },
  },
]);
