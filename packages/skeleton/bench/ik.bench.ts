// IK per frame on a humanoid: four two-bone chains (arms, legs, with poles) and a 5-bone spine chain, the
// hips bobbing and every target moving. Ours: reset the pose, computeWorld, solve the spine then the four
// limbs (each solve leaves the world matrices below it current). Peer, in the same run: three.js
// CCDIKSolver on the same bones and chains (reset the bones, updateMatrixWorld, solver.update()), the
// fastest way a three.js user solves IK; CCD has no pole, so only reach is compared. CPU time
// (process.cpuUsage), ours and the peer in interleaved batches. Both sides' reach is checked first: the
// largest distance from any effector to its target over all frames goes into the note, with the number of
// frames where the peer misses by more than 1 mm (CCD stalls on a leg near full reach). The rest pose bends
// knees and elbows a little, as real rigs do, so that CCD does not start from a straight, stuck limb.
import * as THREE from 'three';
import { CCDIKSolver, type IK } from 'three/examples/jsm/animation/CCDIKSolver.js';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import {
  compileSkeleton,
  createChain,
  createSkeleton,
  createTwoBoneChain,
  Pose,
  type BoneSpec,
  type Vec3,
} from '../src/index';

const FRAMES = 240;
/** CCD iterations per chain for the peer: more change nothing where it stalls, fewer miss more often. */
const PEER_ITERATIONS = 40;

// A 1.8 m figure facing +Z, arms in a T-pose, with a 5-bone spine (Spine … Neck) under the head.
const JOINTS: [string, string | null, Vec3][] = [
  ['Hips', null, [0, 0.95, 0]],
  ['Spine', 'Hips', [0, 1.05, 0]],
  ['Spine.001', 'Spine', [0, 1.15, 0]],
  ['Spine.002', 'Spine.001', [0, 1.25, 0]],
  ['Chest', 'Spine.002', [0, 1.35, 0]],
  ['Neck', 'Chest', [0, 1.5, 0]],
  ['Head', 'Neck', [0, 1.6, 0]],
];
for (const [side, s] of [
  ['L', 1],
  ['R', -1],
] as const) {
  JOINTS.push(
    [`Shoulder.${side}`, 'Chest', [s * 0.07, 1.44, 0]],
    [`UpperArm.${side}`, `Shoulder.${side}`, [s * 0.2, 1.44, 0]],
    [`LowerArm.${side}`, `UpperArm.${side}`, [s * 0.49, 1.44, -0.02]],
    [`Hand.${side}`, `LowerArm.${side}`, [s * 0.76, 1.44, 0]],
    [`UpperLeg.${side}`, 'Hips', [s * 0.1, 0.9, 0]],
    [`LowerLeg.${side}`, `UpperLeg.${side}`, [s * 0.1, 0.49, 0.03]],
    [`Foot.${side}`, `LowerLeg.${side}`, [s * 0.1, 0.07, 0]],
  );
}
const at = new Map(JOINTS.map(([name, , p]) => [name, p]));
const specs: BoneSpec[] = JOINTS.map(([name, parent, p]) => {
  const q = parent ? at.get(parent)! : ([0, 0, 0] as Vec3);
  return {
    name,
    parent,
    rest: { translation: [p[0] - q[0], p[1] - q[1], p[2] - q[2]], rotation: [0, 0, 0, 1], scale: [1, 1, 1] },
  };
});
const layout = compileSkeleton(createSkeleton(specs));
const LIMBS = ['Hand.L', 'Hand.R', 'Foot.L', 'Foot.R'];
const EFFECTORS = ['Head', ...LIMBS];

/** Per frame: the hips' height and one target per effector (head, hands, feet), all reachable. */
const hipsY = new Float64Array(FRAMES);
const targets = new Float64Array(FRAMES * EFFECTORS.length * 3);
for (let f = 0; f < FRAMES; f++) {
  const t = (2 * Math.PI * f) / FRAMES;
  hipsY[f] = 0.95 - 0.12 - 0.03 * Math.sin(2 * t);
  const set = (e: number, x: number, y: number, z: number) => targets.set([x, y, z], 3 * (f * EFFECTORS.length + e));
  set(0, 0.12 * Math.sin(t), 1.4 + 0.02 * Math.cos(t), 0.12 * Math.cos(t) + 0.05);
  set(1, 0.35 + 0.1 * Math.cos(t), 1.2 + 0.15 * Math.sin(t), 0.3);
  set(2, -0.35 - 0.1 * Math.sin(t), 1.2 + 0.15 * Math.cos(t), 0.3);
  set(3, 0.1, 0.07 + 0.05 * Math.max(0, Math.sin(t)), 0.15 * Math.cos(t));
  set(4, -0.1, 0.07 + 0.05 * Math.max(0, -Math.sin(t)), -0.15 * Math.cos(t));
}
const POLES = [
  [0.5, 1.3, -1],
  [-0.5, 1.3, -1],
  [0.1, 0.5, 1],
  [-0.1, 0.5, 1],
];

interface Side {
  frame(f: number): void;
  /** Largest effector-to-target distance after the frame. */
  miss(f: number): number;
}

function ours(): Side {
  const pose = new Pose(layout);
  const hips = layout.indexOf('Hips');
  const spine = createChain(layout, layout.indexOf('Head'), 5);
  const limbs = LIMBS.map((name) => createTwoBoneChain(layout, layout.indexOf(name)));
  const tips = EFFECTORS.map((name) => layout.indexOf(name));
  const poles = POLES.map((p) => Float64Array.from(p));
  const targetViews = Array.from({ length: FRAMES * EFFECTORS.length }, (_, k) => targets.subarray(3 * k, 3 * k + 3));
  return {
    frame(f) {
      pose.resetToRest();
      pose.translations[3 * hips + 1] = hipsY[f];
      pose.computeWorld();
      const base = f * EFFECTORS.length;
      spine.solve(pose, targetViews[base]);
      for (let i = 0; i < 4; i++) limbs[i].solve(pose, targetViews[base + 1 + i], poles[i]);
    },
    miss(f) {
      let worst = 0;
      tips.forEach((tip, e) => {
        const w = pose.worldViews[tip];
        const o = 3 * (f * EFFECTORS.length + e);
        worst = Math.max(worst, Math.hypot(w[12] - targets[o], w[13] - targets[o + 1], w[14] - targets[o + 2]));
      });
      return worst;
    },
  };
}

function three(): Side {
  const bones = layout.names.map((name, i) => {
    const bone = new THREE.Bone();
    bone.name = name;
    bone.position.fromArray(layout.restTranslations, 3 * i);
    return bone;
  });
  const mesh = new THREE.SkinnedMesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial());
  bones.forEach((bone, i) => (layout.parents[i] < 0 ? mesh : bones[layout.parents[i]]).add(bone));
  // Targets are bones too (CCDIKSolver reads a target bone's world position), hung under the mesh.
  const targetBones = EFFECTORS.map(() => new THREE.Bone());
  for (const t of targetBones) mesh.add(t);
  const all = [...bones, ...targetBones];
  mesh.bind(new THREE.Skeleton(all));
  const index = (name: string) => layout.indexOf(name);
  const chain = (tip: string, length: number) => {
    const links: { index: number }[] = [];
    for (let b = layout.parents[index(tip)], k = 0; k < length; k++, b = layout.parents[b]) links.push({ index: b });
    return links;
  };
  const iks: IK[] = EFFECTORS.map((name, e) => ({
    target: bones.length + e,
    effector: index(name),
    links: chain(name, e === 0 ? 5 : 2),
    iteration: PEER_ITERATIONS,
  }));
  const solver = new CCDIKSolver(mesh, iks);
  const hips = bones[index('Hips')];
  return {
    frame(f) {
      for (let i = 0; i < bones.length; i++) bones[i].quaternion.set(0, 0, 0, 1);
      hips.position.y = hipsY[f];
      for (let e = 0; e < EFFECTORS.length; e++)
        targetBones[e].position.fromArray(targets, 3 * (f * EFFECTORS.length + e));
      mesh.updateMatrixWorld(true);
      solver.update();
    },
    miss(f) {
      mesh.updateMatrixWorld(true);
      const p = new THREE.Vector3();
      let worst = 0;
      EFFECTORS.forEach((name, e) => {
        p.setFromMatrixPosition(bones[index(name)].matrixWorld);
        const o = 3 * (f * EFFECTORS.length + e);
        worst = Math.max(worst, Math.hypot(p.x - targets[o], p.y - targets[o + 1], p.z - targets[o + 2]));
      });
      return worst;
    },
  };
}

/** CPU milliseconds per frame of each side, batches interleaved; each side warmed up first. */
function measure(a: Side, b: Side, batches = 40, framesPerBatch = 2 * FRAMES): [number, number] {
  const cpu = [0, 0];
  const run = (side: Side) => {
    for (let i = 0; i < framesPerBatch; i++) side.frame(i % FRAMES);
  };
  for (let w = 0; w < 5; w++) {
    run(a);
    run(b);
  }
  for (let k = 0; k < batches; k++) {
    [a, b].forEach((side, s) => {
      const start = process.cpuUsage();
      run(side);
      const used = process.cpuUsage(start);
      cpu[s] += (used.user + used.system) / 1000;
    });
  }
  const frames = batches * framesPerBatch;
  return [cpu[0] / frames, cpu[1] / frames];
}

export const benchmarks: Benchmark[] = [
  {
    name: 'ik.humanoid',
    run(): BenchResult {
      const o = ours(),
        p = three();
      let oursMiss = 0,
        peerMiss = 0,
        peerMissed = 0;
      for (let f = 0; f < FRAMES; f++) {
        o.frame(f);
        oursMiss = Math.max(oursMiss, o.miss(f));
        p.frame(f);
        peerMiss = Math.max(peerMiss, p.miss(f));
        if (p.miss(f) > 1e-3) peerMissed++;
      }
      if (!(oursMiss < 1e-4)) throw new Error(`ours misses a target by ${oursMiss} m`);
      const [oursMs, peerMs] = measure(o, p);
      return {
        ours: oursMs,
        peer: peerMs,
        unit: 'ms/frame',
        higherIsBetter: false,
        note:
          `4 two-bone + 5-bone spine per frame, target ≤ 0.05 ms; max miss ours ${(oursMiss * 1000).toFixed(4)} mm, ` +
          `three.js CCDIKSolver (${PEER_ITERATIONS} iterations) ${(peerMiss * 1000).toFixed(1)} mm, ` +
          `> 1 mm on ${peerMissed}/${FRAMES} frames`,
      };
    },
  },
];
