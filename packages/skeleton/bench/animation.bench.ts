// Clip sampling into bone TRS: 100 bones × (translation, rotation, scale) LINEAR tracks of 61 keys.
// Ours: sampleClip into a Pose. Peer, in the same run: three.js AnimationMixer on 100 Object3Ds with
// the same keys (mixer.update for playback, mixer.setTime for scrubbing). Unit: track samples/s.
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

/** Calls per second of `frame` after a warm-up, over at least `ms` milliseconds. */
function perSecond(frame: (i: number) => void, ms = 1000): number {
  let i = 0;
  const warmUp = performance.now() + 200;
  while (performance.now() < warmUp) frame(i++);
  const start = performance.now();
  let frames = 0;
  while (performance.now() - start < ms) {
    frame(i++);
    frames++;
  }
  return frames / ((performance.now() - start) / 1000);
}

function ours(): { playback(i: number): void; scrub(i: number): void } {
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
  const scrubTimes = Float64Array.from({ length: 4096 }, () => random() * DURATION);
  return {
    playback: (i) => sampleClip(binding, (i * FRAME) % DURATION, pose),
    scrub: (i) => sampleClip(binding, scrubTimes[i & 4095], pose),
  };
}

function three(): { playback(i: number): void; scrub(i: number): void } {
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
  const scrubTimes = Float64Array.from({ length: 4096 }, () => random() * DURATION);
  return {
    playback: () => mixer.update(FRAME),
    scrub: (i) => mixer.setTime(scrubTimes[i & 4095]),
  };
}

function result(oursPerSecond: number, peerPerSecond: number, what: string): BenchResult {
  return {
    ours: oursPerSecond * TRACKS,
    peer: peerPerSecond * TRACKS,
    unit: 'track samples/s',
    higherIsBetter: true,
    note: `${BONES} bones × T/R/S LINEAR, ${KEYS} keys, ${what}; peer three.js AnimationMixer`,
  };
}

export const benchmarks: Benchmark[] = [
  {
    name: 'animation.sample.playback',
    run: () => {
      const o = ours(),
        p = three();
      return result(perSecond(o.playback), perSecond(p.playback), 'sequential 60 Hz playback');
    },
  },
  {
    name: 'animation.sample.scrub',
    run: () => {
      const o = ours(),
        p = three();
      return result(perSecond(o.scrub), perSecond(p.scrub), 'random-access scrubbing');
    },
  },
];
