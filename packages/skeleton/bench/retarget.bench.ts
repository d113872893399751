// Retargeting a 30 s, 120 fps mocap-like clip (every bone of a 65-bone humanoid turning, the hips travelling)
// onto a 65-bone rig of other names and 1.1× the size. Ours: new Retargeter(source, target, map) and
// retarget(clip) (key per source frame). Peer, in the same run: three.js SkeletonUtils.retargetClip on the
// same pair (a SkinnedMesh for the target, the source skeleton's helper, the names map, the hips scaled),
// the way a three.js user retargets a clip. Both rigs share rest directions and bone axes, where three.js's
// world-rotation copy is exact, so both must give the same joints: the largest distance between the
// target's joints under the two clips, at every 60th frame, goes into the note. CPU time (process.cpuUsage),
// interleaved batches after a warm-up, median per side. Target: ≤ 200 ms.
import * as THREE from 'three';
import { retargetClip as threeRetargetClip } from 'three/examples/jsm/utils/SkeletonUtils.js';
import { quat, vec3 } from 'gl-matrix';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import {
  compileClip,
  compileSkeleton,
  createClip,
  findBoneMap,
  Pose,
  Retargeter,
  sampleClip,
  type Clip,
  type Skeleton,
  type Track,
} from '../src/index';
import { buildRig, CONVENTIONS, humanoidJoints, reproportion } from '../test/humanoidRigs';
import { random } from '../test/fixtures';

const SECONDS = 30;
const FPS = 120;
const SCALE = 1.1;

function mocapClip(rig: Skeleton): Clip {
  const rand = random(9);
  const frames = SECONDS * FPS + 1;
  const times = Float32Array.from({ length: frames }, (_, f) => f / FPS);
  const tracks: Track[] = rig.bones.map((bone) => {
    const axis = vec3.normalize(vec3.create(), [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
    const amplitude = 0.1 + 0.4 * rand();
    const speed = 1 + 4 * rand();
    const values = new Float32Array(4 * frames);
    const q = quat.create();
    for (let f = 0; f < frames; f++) {
      // Mocap-like: a slow swing plus a little jitter, every frame keyed.
      const angle = amplitude * Math.sin(speed * times[f]) + 0.01 * (rand() - 0.5);
      quat.setAxisAngle(q, axis, angle);
      quat.multiply(q, bone.rest.rotation, q);
      values.set(q, 4 * f);
    }
    return { target: bone.name, path: 'rotation', interpolation: 'LINEAR', times, values };
  });
  const values = new Float32Array(3 * frames);
  for (let f = 0; f < frames; f++)
    values.set([0.2 * Math.sin(times[f]), 1 + 0.03 * Math.sin(5 * times[f]), 1.2 * times[f]], 3 * f);
  tracks.push({ target: rig.bones[0].name, path: 'translation', interpolation: 'LINEAR', times, values });
  return createClip('mocap', tracks);
}

/** A three.js skeleton of the same bones (rest TRS), its bones parented as ours. */
function threeBones(rig: Skeleton): THREE.Bone[] {
  const bones = rig.bones.map((b) => {
    const bone = new THREE.Bone();
    bone.name = b.name;
    bone.position.fromArray(b.rest.translation);
    bone.quaternion.fromArray(b.rest.rotation);
    bone.scale.fromArray(b.rest.scale);
    return bone;
  });
  rig.bones.forEach((b, i) => {
    if (b.parent >= 0) bones[b.parent].add(bones[i]);
  });
  return bones;
}

function toThreeClip(clip: Clip): THREE.AnimationClip {
  const tracks = clip.tracks.map((t) =>
    t.path === 'rotation'
      ? new THREE.QuaternionKeyframeTrack(`${t.target}.quaternion`, Array.from(t.times), Array.from(t.values))
      : new THREE.VectorKeyframeTrack(`${t.target}.position`, Array.from(t.times), Array.from(t.values)),
  );
  return new THREE.AnimationClip(clip.name, clip.duration, tracks);
}

function cpuMs(run: () => void): number {
  const start = process.cpuUsage();
  run();
  const used = process.cpuUsage(start);
  return (used.user + used.system) / 1000;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

export const benchmarks: Benchmark[] = [
  {
    name: 'retarget.mocap-30s-120fps.65-bones',
    run(): BenchResult {
      const joints = humanoidJoints();
      const source = buildRig(joints, CONVENTIONS.vrm);
      const target = buildRig(reproportion(joints, SCALE, SCALE, SCALE), CONVENTIONS.mixamoBare);
      if (target.bones.length !== 65) throw new Error(`the target has ${target.bones.length} bones, not 65`);
      const clip = mocapClip(source);
      // The automatic map, and the end bones (no humanoid role, other names) given, as a user would.
      const ends = joints.filter((j) => !j.role).map((j) => [CONVENTIONS.mixamoBare(j.id), CONVENTIONS.vrm(j.id)]);
      const map = { ...findBoneMap(source, target).map, ...Object.fromEntries(ends) };
      if (Object.keys(map).length !== 65) throw new Error(`the map has ${Object.keys(map).length} bones, not 65`);

      // The peer's scene: the target as a SkinnedMesh bound to its bones, the source as bones under a group.
      const targetBones = threeBones(target);
      const mesh = new THREE.SkinnedMesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial());
      mesh.add(targetBones[0]);
      mesh.bind(new THREE.Skeleton(targetBones));
      const sourceBones = threeBones(source);
      const sourceSkeleton = new THREE.Skeleton(sourceBones);
      const threeClip = toThreeClip(clip);
      const names: Record<string, string> = { ...map };
      let ours: Clip | null = null;
      let peer: THREE.AnimationClip | null = null;
      const runOurs = () => {
        ours = new Retargeter(source, target, map).retarget(clip);
      };
      const runPeer = () => {
        peer = threeRetargetClip(mesh, sourceSkeleton, threeClip, { names, hip: 'hips', scale: SCALE });
      };
      runOurs();
      runPeer();
      const times: [number[], number[]] = [[], []];
      for (let k = 0; k < 5; k++) {
        times[0].push(cpuMs(runOurs));
        times[1].push(cpuMs(runPeer));
      }

      // The same joints: the target posed by each clip at every 60th frame.
      const layout = compileSkeleton(target);
      const pose = new Pose(layout);
      const binding = compileClip(ours!, layout);
      const mixer = new THREE.AnimationMixer(mesh);
      const action = mixer.clipAction(peer!);
      action.play();
      let worst = 0;
      const p = new THREE.Vector3();
      for (let f = 0; f <= SECONDS * FPS; f += 60) {
        const t = f / FPS;
        pose.resetToRest();
        sampleClip(binding, t, pose);
        pose.computeWorld();
        mesh.skeleton.pose();
        action.time = Math.min(t, peer!.duration);
        mixer.update(0);
        mesh.updateMatrixWorld(true);
        targetBones.forEach((bone, i) => {
          p.setFromMatrixPosition(bone.matrixWorld);
          const w = pose.world.subarray(16 * i + 12, 16 * i + 15);
          worst = Math.max(worst, Math.hypot(p.x - w[0], p.y - w[1], p.z - w[2]));
        });
      }
      const [o, q] = [median(times[0]), median(times[1])];
      return {
        ours: o,
        peer: q,
        unit: 'ms',
        higherIsBetter: false,
        note: `three.js SkeletonUtils.retargetClip; ${SECONDS * FPS + 1} frames, 65 bones; max joint difference ${(worst * 1000).toFixed(3)} mm; target ≤ 200 ms`,
      };
    },
  },
];
