// Key simplification of a mocap-like clip: 10 s at 120 fps, 65 bones (a rotation track each, and the
// root's translation), each a walk-like cycle plus smooth noise, from a fixed seed. Ours: simplifyClip at
// 0.5° for rotations and 0.1 % of the figure's height for the root's translation. Unit: the share of the
// keys kept (0–1, lower is better); the largest error at every frame (degrees, share of height) and the
// CPU time are printed beside it, and the bench fails when our error is over the tolerance.
// Peer, in the same run: glTF-Transform's `resample()` (what `gltf-transform resample` does, and the
// only tolerance-driven key reducer a glTF/three.js user has at hand; three.js's KeyframeTrack.optimize
// removes exactly repeated keys only), run on the rotations and on the translation separately so that
// each gets its own tolerance. Its tolerance is per component and checked against the last kept key only,
// so its error drifts past it (the note shows it at the limits converted as they are: 2·sin(θ/4) for a
// rotation of θ, the distance itself for the translation); for the figure it is held to the same error
// as ours: its tolerances are halved, then bisected, to the largest that keeps it within both limits.
import { Document } from '@gltf-transform/core';
import { resample } from '@gltf-transform/functions';
import type { Benchmark } from '../../../scripts/bench-types';
import { TrackSampler, createClip, simplifyClip, type Clip, type Track } from '../src/index';

const FPS = 120;
const SECONDS = 10;
const BONES = 65;
const HEIGHT = 1.7;
const ROTATION_TOLERANCE = 0.5; // degrees
const TRANSLATION_TOLERANCE = 0.001 * HEIGHT;
const RUNS = 7;

let seed = 20261218;
const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;

/** Smooth noise: cubic (Catmull-Rom) interpolation of random knots every `spacing` seconds. */
function smoothNoise(spacing: number, amplitude: number): (t: number) => number {
  const knots = Array.from({ length: Math.ceil(SECONDS / spacing) + 4 }, () => (2 * random() - 1) * amplitude);
  return (t) => {
    const x = t / spacing + 1;
    const i = Math.floor(x);
    const u = x - i;
    const [p0, p1, p2, p3] = [knots[i - 1], knots[i], knots[i + 1], knots[i + 2]];
    return (
      0.5 * (2 * p1 + (-p0 + p2) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u + (-p0 + 3 * p1 - 3 * p2 + p3) * u ** 3)
    );
  };
}

/** A walk-like cycle (1 step per second and its harmonics) plus noise, in degrees, for one axis. */
function axisCurve(amplitude: number): (t: number) => number {
  const phase = 2 * Math.PI * random();
  const second = 0.3 * random();
  const noise = smoothNoise(0.15 + 0.2 * random(), 1 + 2 * random());
  return (t) =>
    amplitude * (Math.sin(2 * Math.PI * t + phase) + second * Math.sin(4 * Math.PI * t + 2 * phase)) + noise(t);
}

function quaternionFromEuler(x: number, y: number, z: number, out: Float32Array, o: number): void {
  const r = Math.PI / 360;
  const [sx, cx, sy, cy, sz, cz] = [x, x, y, y, z, z].map((d, i) => (i % 2 ? Math.cos(d * r) : Math.sin(d * r)));
  out[o] = sx * cy * cz - cx * sy * sz;
  out[o + 1] = cx * sy * cz + sx * cy * sz;
  out[o + 2] = cx * cy * sz - sx * sy * cz;
  out[o + 3] = cx * cy * cz + sx * sy * sz;
}

function mocapClip(): Clip {
  const keys = SECONDS * FPS + 1;
  const times = Float32Array.from({ length: keys }, (_, k) => k / FPS);
  const tracks: Track[] = [];
  const rootNoise = [smoothNoise(0.3, 0.005), smoothNoise(0.3, 0.005), smoothNoise(0.3, 0.005)];
  const translation = new Float32Array(3 * keys);
  times.forEach((t, k) => {
    translation[3 * k] = 0.03 * Math.sin(2 * Math.PI * t) + rootNoise[0](t);
    translation[3 * k + 1] = 0.95 + 0.02 * Math.sin(4 * Math.PI * t) + rootNoise[1](t);
    translation[3 * k + 2] = 1.4 * t + rootNoise[2](t);
  });
  tracks.push({ target: 'bone0', path: 'translation', interpolation: 'LINEAR', times, values: translation });
  for (let b = 0; b < BONES; b++) {
    const big = 5 + 35 * random(); // limbs swing far, spine and fingers less
    const axes = [axisCurve(big), axisCurve(big * 0.3), axisCurve(big * 0.2)];
    const values = new Float32Array(4 * keys);
    times.forEach((t, k) => quaternionFromEuler(axes[0](t), axes[1](t), axes[2](t), values, 4 * k));
    tracks.push({ target: `bone${b}`, path: 'rotation', interpolation: 'LINEAR', times, values });
  }
  return createClip('Mocap', tracks);
}

/** Largest error of `simplified` against `original` at every frame: degrees for rotations, share of height for translations. */
function errorAtFrames(original: Clip, simplified: Clip): { degrees: number; height: number } {
  let degrees = 0;
  let distance = 0;
  const a = new Float32Array(4);
  const b = new Float32Array(4);
  original.tracks.forEach((track, i) => {
    const ours = simplified.tracks[i];
    if (ours.target !== track.target || ours.path !== track.path) throw new Error('tracks out of order');
    const sa = new TrackSampler(track);
    const sb = new TrackSampler(ours);
    for (let f = 0; f <= SECONDS * FPS; f++) {
      sa.sample(f / FPS, a, 0);
      sb.sample(f / FPS, b, 0);
      if (track.path === 'rotation') {
        const dot = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
        const norms = Math.hypot(a[0], a[1], a[2], a[3]) * Math.hypot(b[0], b[1], b[2], b[3]);
        degrees = Math.max(degrees, (360 / Math.PI) * Math.acos(Math.min(1, dot / norms)));
      } else distance = Math.max(distance, Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
  });
  return { degrees, height: distance / HEIGHT };
}

const keyCount = (clip: Clip) => clip.tracks.reduce((n, t) => n + t.times.length, 0);

/** The clip through glTF-Transform's resample: rotations and the translation in their own documents, each with its tolerance. */
async function peer(clip: Clip, tolerances: PeerTolerance): Promise<Clip> {
  const out = new Map<Track, Track>();
  const groups: [readonly Track[], number][] = [
    [clip.tracks.filter((t) => t.path === 'rotation'), tolerances.rotation],
    [clip.tracks.filter((t) => t.path === 'translation'), tolerances.translation],
  ];
  for (const [tracks, tolerance] of groups) {
    const doc = new Document();
    const buffer = doc.createBuffer();
    const animation = doc.createAnimation('Mocap');
    const samplers = tracks.map((track) => {
      const node = doc.createNode(track.target);
      const sampler = doc
        .createAnimationSampler()
        .setInterpolation('LINEAR')
        .setInput(doc.createAccessor().setType('SCALAR').setArray(track.times.slice()).setBuffer(buffer))
        .setOutput(
          doc
            .createAccessor()
            .setType(track.path === 'rotation' ? 'VEC4' : 'VEC3')
            .setArray(track.values.slice())
            .setBuffer(buffer),
        );
      animation
        .addSampler(sampler)
        .addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath(track.path).setSampler(sampler));
      return sampler;
    });
    await doc.transform(resample({ tolerance, cleanup: false }));
    tracks.forEach((track, i) => {
      const times = samplers[i].getInput()!.getArray() as Float32Array;
      const values = samplers[i].getOutput()!.getArray() as Float32Array;
      out.set(track, { ...track, times, values });
    });
  }
  return { ...clip, tracks: clip.tracks.map((t) => out.get(t)!) };
}

interface PeerTolerance {
  readonly rotation: number;
  readonly translation: number;
}

/** The peer's tolerances as our limits read per component. */
const NAIVE: PeerTolerance = {
  rotation: 2 * Math.sin((ROTATION_TOLERANCE * Math.PI) / 180 / 4),
  translation: TRANSLATION_TOLERANCE,
};

/** The largest tolerance that `ok` accepts: `start`, or halved until accepted, then bisected. */
async function largestAccepted(start: number, ok: (tolerance: number) => Promise<boolean>): Promise<number> {
  if (await ok(start)) return start;
  let bad = start;
  let good = start / 2;
  while (!(await ok(good))) {
    bad = good;
    good /= 2;
  }
  for (let i = 0; i < 8; i++) {
    const middle = (good + bad) / 2;
    if (await ok(middle)) good = middle;
    else bad = middle;
  }
  return good;
}

/** The largest peer tolerances (per group: they do not affect each other) whose error at every frame is within our limits. */
async function peerWithinLimits(clip: Clip): Promise<PeerTolerance> {
  const rotation = await largestAccepted(
    NAIVE.rotation,
    async (t) => errorAtFrames(clip, await peer(clip, { ...NAIVE, rotation: t })).degrees <= ROTATION_TOLERANCE,
  );
  const translation = await largestAccepted(
    NAIVE.translation,
    async (t) => errorAtFrames(clip, await peer(clip, { ...NAIVE, translation: t })).height <= 0.001,
  );
  return { rotation, translation };
}

function cpuMs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}

const median = (xs: number[]) => xs.slice().sort((a, b) => a - b)[Math.floor(xs.length / 2)];

export const benchmarks: Benchmark[] = [
  {
    name: 'animation.simplify',
    run: async () => {
      const clip = mocapClip();
      const total = keyCount(clip);
      const tolerance = { rotation: ROTATION_TOLERANCE, translation: TRANSLATION_TOLERANCE };
      const oursMs: number[] = [];
      const peerMs: number[] = [];
      const naive = errorAtFrames(clip, await peer(clip, NAIVE));
      const peerTolerance = await peerWithinLimits(clip);
      let ours = simplifyClip(clip, { tolerance });
      let theirs = await peer(clip, peerTolerance);
      for (let r = 0; r < RUNS; r++) {
        let t = cpuMs();
        ours = simplifyClip(clip, { tolerance });
        oursMs.push(cpuMs() - t);
        t = cpuMs();
        theirs = await peer(clip, peerTolerance);
        peerMs.push(cpuMs() - t);
      }
      if (ours.keys !== keyCount(ours.clip))
        throw new Error(`simplify reports ${ours.keys} keys, has ${keyCount(ours.clip)}`);
      const e = errorAtFrames(clip, ours.clip);
      const p = errorAtFrames(clip, theirs);
      if (p.degrees > ROTATION_TOLERANCE || p.height > 0.001) throw new Error('the peer is not within the limits');
      if (e.degrees > ROTATION_TOLERANCE + 1e-3 || e.height > 0.001 + 1e-6)
        throw new Error(
          `our error ${e.degrees.toFixed(3)}° / ${(100 * e.height).toFixed(4)} % of height is over the tolerance`,
        );
      const kept = ours.keys / total;
      const peerKept = keyCount(theirs) / total;
      const pct = (x: number) => `${(100 * x).toFixed(1)} %`;
      return {
        ours: kept,
        peer: peerKept,
        unit: 'share of keys kept',
        higherIsBetter: false,
        note:
          `${BONES} bones, ${SECONDS} s at ${FPS} fps, ${total} keys; ours ${pct(kept)} kept, error ${e.degrees.toFixed(3)}° / ` +
          `${(100 * e.height).toFixed(4)} % of height, ${median(oursMs).toFixed(1)} ms CPU; peer glTF-Transform resample ${pct(peerKept)} kept, ` +
          `error ${p.degrees.toFixed(3)}° / ${(100 * p.height).toFixed(4)} % of height at tolerances ` +
          `${peerTolerance.rotation.toExponential(2)} / ${peerTolerance.translation.toExponential(2)}, ` +
          `${median(peerMs).toFixed(1)} ms CPU (at the limits read per component it drifts to ` +
          `${naive.degrees.toFixed(2)}° / ${(100 * naive.height).toFixed(3)} % of height); ` +
          `targets ≤ 20 % at ≤ 0.5° and ≤ 0.1 % of height, ≤ 100 ms`,
      };
    },
  },
];
