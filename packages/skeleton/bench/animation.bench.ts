// Clip sampling into bone TRS: 100 bones × (translation, rotation, scale) LINEAR tracks of 61 keys.
// Ours: sampleClip into a Pose. Peer, in the same run: three.js AnimationMixer on 100 Object3Ds with
// the same keys (mixer.update for playback, mixer.setTime for scrubbing). Unit: track samples/s, per CPU
// second, in interleaved batches (ours, peer, ours, …; the median of each side), after checking that both
// sample the same values at the same times.
import * as THREE from 'three';
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import { compileClip, compileSkeleton, createClip, createSkeleton, Pose, sampleClip, type Track } from '../src/index';

const BONES = 100;
const KEYS = 61;
const DURATION = 2;
const FRAME = 1 / 60;

let seed = 1;
const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;

function unitQuaternions(count: number): Float32Array {
  const out = new Float32Array(4 * count);
  for (let k = 0; k < count; k++) {
    const q = [random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5];
    const n = Math.hypot(...q);
    out.set(
      q.map((x) => x / n),
      4 * k,
    );
  }
  return out;
}

/** Key data shared by both sides: times, and per bone translation/rotation/scale values. */
const times = Float32Array.from({ length: KEYS }, (_, k) => (k * DURATION) / (KEYS - 1));
const keys = Array.from({ length: BONES }, () => ({
  translation: Float32Array.from({ length: 3 * KEYS }, () => random() * 2 - 1),
  rotation: unitQuaternions(KEYS),
  scale: Float32Array.from({ length: 3 * KEYS }, () => 0.5 + random()),
}));
const name = (b: number) => `bone${b}`;
const TRACKS = 3 * BONES;

const scrubTimes = Float64Array.from({ length: 4096 }, () => random() * DURATION);

/** Calls per CPU second of `frame` (process.cpuUsage: the machine is shared) after a warm-up, over `ms` of wall time. */
function perSecond(frame: (i: number) => void, ms = 300): number {
  let i = 0;
  const warmUp = performance.now() + 100;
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

/** Medians of ours and the peer over interleaved batches, so a busy moment of the machine falls on both. */
function interleaved(ours: (i: number) => void, peer: (i: number) => void): [number, number] {
  const a: number[] = [];
  const b: number[] = [];
  for (let batch = 0; batch < 7; batch++) {
    a.push(perSecond(ours));
    b.push(perSecond(peer));
  }
  const median = (v: number[]) => v.sort((x, y) => x - y)[v.length >> 1];
  return [median(a), median(b)];
}

interface Side {
  playback(i: number): void;
  scrub(i: number): void;
  /** Translation, rotation and scale of every bone at `time`, bone after bone. */
  valuesAt(time: number): Float64Array;
}

function ours(): Side {
  const layout = compileSkeleton(
    createSkeleton(Array.from({ length: BONES }, (_, b) => ({ name: name(b), parent: b ? name(b - 1) : null }))),
  );
  const tracks: Track[] = keys.flatMap((k, b) =>
    (['translation', 'rotation', 'scale'] as const).map((path) => ({
      target: name(b),
      path,
      interpolation: 'LINEAR' as const,
      times,
      values: k[path],
    })),
  );
  const binding = compileClip(createClip('bench', tracks), layout);
  const pose = new Pose(layout);
  return {
    playback: (i) => sampleClip(binding, (i * FRAME) % DURATION, pose),
    scrub: (i) => sampleClip(binding, scrubTimes[i & 4095], pose),
    valuesAt(time) {
      sampleClip(binding, time, pose);
      const out = new Float64Array(10 * BONES);
      for (let b = 0; b < BONES; b++) {
        const j = layout.indexOf(name(b));
        out.set(pose.translations.subarray(3 * j, 3 * j + 3), 10 * b);
        out.set(pose.rotations.subarray(4 * j, 4 * j + 4), 10 * b + 3);
        out.set(pose.scales.subarray(3 * j, 3 * j + 3), 10 * b + 7);
      }
      return out;
    },
  };
}

function three(): Side {
  const root = new THREE.Object3D();
  let parent = root;
  for (let b = 0; b < BONES; b++) {
    const bone = new THREE.Object3D();
    bone.name = name(b);
    parent.add(bone);
    parent = bone;
  }
  const t = Array.from(times);
  const tracks = keys.flatMap((k, b) => [
    new THREE.VectorKeyframeTrack(`${name(b)}.position`, t, Array.from(k.translation)),
    new THREE.QuaternionKeyframeTrack(`${name(b)}.quaternion`, t, Array.from(k.rotation)),
    new THREE.VectorKeyframeTrack(`${name(b)}.scale`, t, Array.from(k.scale)),
  ]);
  const mixer = new THREE.AnimationMixer(root);
  mixer.clipAction(new THREE.AnimationClip('bench', DURATION, tracks)).play();
  return {
    playback: () => mixer.update(FRAME),
    scrub: (i) => mixer.setTime(scrubTimes[i & 4095]),
    valuesAt(time) {
      mixer.setTime(time);
      const out = new Float64Array(10 * BONES);
      for (let b = 0; b < BONES; b++) {
        const bone = root.getObjectByName(name(b))!;
        out.set(bone.position.toArray(), 10 * b);
        out.set(bone.quaternion.toArray(), 10 * b + 3);
        out.set(bone.scale.toArray(), 10 * b + 7);
      }
      return out;
    },
  };
}

/** The largest difference between the two sides' values at a few times (quaternions compared up to sign). */
function maxDifference(a: Side, b: Side): number {
  let worst = 0;
  for (const time of [0.13, 0.71, 1.37, 1.99]) {
    const x = a.valuesAt(time);
    const y = b.valuesAt(time);
    for (let bone = 0; bone < BONES; bone++) {
      const o = 10 * bone;
      const sign = x[o + 3] * y[o + 3] + x[o + 4] * y[o + 4] + x[o + 5] * y[o + 5] + x[o + 6] * y[o + 6] < 0 ? -1 : 1;
      for (let c = 0; c < 10; c++)
        worst = Math.max(worst, Math.abs(x[o + c] - (c >= 3 && c < 7 ? sign : 1) * y[o + c]));
    }
  }
  if (!(worst < 1e-5)) throw new Error(`ours and three.js sample values ${worst} apart`);
  return worst;
}

function result(o: Side, p: Side, what: 'playback' | 'scrub'): BenchResult {
  const difference = maxDifference(o, p);
  const [oursPerSecond, peerPerSecond] = interleaved(o[what], p[what]);
  return {
    ours: oursPerSecond * TRACKS,
    peer: peerPerSecond * TRACKS,
    unit: 'track samples/s',
    higherIsBetter: true,
    note:
      `${BONES} bones × T/R/S LINEAR, ${KEYS} keys, ${what === 'playback' ? 'sequential 60 Hz playback' : 'random-access scrubbing'}; ` +
      `peer three.js AnimationMixer; max difference ${difference.toExponential(1)}; CPU time, 7 interleaved batches`,
  };
}

export const benchmarks: Benchmark[] = [
  {
    name: 'animation.sample.playback',
    run: () => result(ours(), three(), 'playback'),
  },
  {
    name: 'animation.sample.scrub',
    run: () => result(ours(), three(), 'scrub'),
  },
];
