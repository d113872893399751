// Handle types, easings and handle drags, held against closed forms and against three.js's glTF cubic
// spline interpolant (GLTFLoader's GLTFCubicSplineInterpolant: three's own CubicInterpolant computes its
// tangents from the values, so it is not glTF's Hermite). The tracks reach three.js as a glTF file.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import {
  KeyEditError,
  dragHandle,
  easeSegments,
  handleTypeOf,
  keyedTrack,
  setHandleType,
  slopesOf,
  toGltfTrack,
  withHandleType,
  type Clip,
  type Key,
  type KeyedTrack,
  type Track,
} from '../src/index';

function key(time: number, value: number[], interpolation: Key['interpolation'] = 'bezier'): Key {
  return { time: Math.fround(time), value, interpolation, inHandle: null, outHandle: null };
}

function random(seed: number) {
  let s = seed >>> 0;
  return () => (s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32;
}

function randomKeys(rand: () => number, n: number, width = 3): Key[] {
  let t = 0;
  return Array.from({ length: n }, () => {
    t += 0.05 + rand();
    return key(
      t,
      Array.from({ length: width }, () => (rand() - 0.5) * 4),
    );
  });
}

function allOfType(keys: readonly Key[], type: Parameters<typeof withHandleType>[2]): Key[] {
  return keys.map((_, k) => withHandleType(keys, k, type));
}

/** A GLB of a JSON text and a binary chunk (Node has no fetch for data: URIs in three's FileLoader). */
function glb(text: string, bin: Buffer): ArrayBuffer {
  const json = Buffer.from(text.padEnd(Math.ceil(text.length / 4) * 4, ' '));
  const body = Buffer.concat([bin, Buffer.alloc((4 - (bin.length % 4)) % 4)]);
  const out = Buffer.alloc(12 + 8 + json.length + 8 + body.length);
  out.writeUInt32LE(0x46546c67, 0);
  out.writeUInt32LE(2, 4);
  out.writeUInt32LE(out.length, 8);
  out.writeUInt32LE(json.length, 12);
  out.writeUInt32LE(0x4e4f534a, 16);
  json.copy(out, 20);
  out.writeUInt32LE(body.length, 20 + json.length);
  out.writeUInt32LE(0x004e4942, 24 + json.length);
  body.copy(out, 28 + json.length);
  return out.buffer.slice(out.byteOffset, out.byteOffset + out.length);
}

/** The track as a one-node glTF, loaded by three.js: its KeyframeTrack's interpolant is glTF's Hermite. */
async function threeInterpolant(track: Track): Promise<THREE.Interpolant> {
  const times = Buffer.from(track.times.buffer, track.times.byteOffset, track.times.byteLength);
  const values = Buffer.from(track.values.buffer, track.values.byteOffset, track.values.byteLength);
  const bin = Buffer.concat([times, values]);
  const type = track.path === 'rotation' ? 'VEC4' : 'VEC3';
  const gltf = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ name: track.target }],
    buffers: [{ byteLength: bin.length }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: times.length },
      { buffer: 0, byteOffset: times.length, byteLength: values.length },
    ],
    accessors: [
      {
        bufferView: 0,
        componentType: 5126,
        count: track.times.length,
        type: 'SCALAR',
        min: [track.times[0]],
        max: [track.times[track.times.length - 1]],
      },
      { bufferView: 1, componentType: 5126, count: track.values.length / (type === 'VEC4' ? 4 : 3), type },
    ],
    animations: [
      {
        samplers: [{ input: 0, output: 1, interpolation: track.interpolation }],
        channels: [{ sampler: 0, target: { node: 0, path: track.path } }],
      },
    ],
  };
  const loaded = await new GLTFLoader().parseAsync(glb(JSON.stringify(gltf), bin), '');
  const [keyframes] = loaded.animations[0].tracks;
  // Set by GLTFLoader to its cubic spline interpolant for CUBICSPLINE samplers (untyped in @types/three).
  return (keyframes as unknown as { createInterpolant(): THREE.Interpolant }).createInterpolant();
}

const evaluate = (interpolant: THREE.Interpolant, t: number) => Array.from(interpolant.evaluate(t));

describe('handle types', () => {
  it('auto-clamped never overshoots its keys: every segment stays between its two values (three.js samples)', async () => {
    const rand = random(7);
    for (let trial = 0; trial < 20; trial++) {
      const keys = allOfType(randomKeys(rand, 8), 'auto-clamped');
      const interpolant = await threeInterpolant(toGltfTrack({ target: 'bone', path: 'translation', keys }));
      for (let k = 0; k + 1 < keys.length; k++) {
        for (let s = 1; s < 40; s++) {
          const t = keys[k].time + ((keys[k + 1].time - keys[k].time) * s) / 40;
          evaluate(interpolant, t).forEach((x, i) => {
            const a = keys[k].value[i],
              b = keys[k + 1].value[i];
            expect(x).toBeGreaterThanOrEqual(Math.min(a, b) - 1e-5);
            expect(x).toBeLessThanOrEqual(Math.max(a, b) + 1e-5);
          });
        }
      }
    }
  });

  it('plain auto (Catmull-Rom) does overshoot a key close to its neighbour; auto-clamped does not', async () => {
    const keys = [key(0, [0, 0, 0]), key(1, [0.99, 0, 0]), key(2, [1, 0, 0])];
    const peak = async (type: 'auto' | 'auto-clamped') => {
      const interpolant = await threeInterpolant(
        toGltfTrack({ target: 'bone', path: 'translation', keys: allOfType(keys, type) }),
      );
      let top = -Infinity;
      for (let s = 0; s <= 100; s++) top = Math.max(top, evaluate(interpolant, 1 + s / 100)[0]);
      return top;
    };
    expect(await peak('auto')).toBeGreaterThan(1.01);
    expect(await peak('auto-clamped')).toBeLessThanOrEqual(1 + 1e-6);
    // Catmull-Rom's slope at the middle key, (1 − 0)/(2 − 0) = 0.5/s, is what "auto" writes.
    expect(slopesOf(allOfType(keys, 'auto'), 1).out![0]).toBeCloseTo(0.5, 6);
  });

  it('vector handles at both ends reproduce the linear segment exactly', async () => {
    const rand = random(11);
    const keys = allOfType(randomKeys(rand, 6), 'vector');
    const track = toGltfTrack({ target: 'bone', path: 'translation', keys });
    expect(track.interpolation).toBe('CUBICSPLINE');
    const interpolant = await threeInterpolant(track);
    for (let k = 0; k + 1 < keys.length; k++) {
      for (const u of [0.1, 0.25, 0.5, 0.8]) {
        const t = keys[k].time + (keys[k + 1].time - keys[k].time) * u;
        const line = keys[k].value.map((x, i) => x + (keys[k + 1].value[i] - x) * u);
        evaluate(interpolant, t).forEach((x, i) => expect(x).toBeCloseTo(line[i], 5));
      }
    }
  });

  it("our Hermite is three.js's glTF cubic spline: random handles, translations and rotations", async () => {
    const rand = random(23);
    for (const path of ['translation', 'rotation'] as const) {
      const keys = randomKeys(rand, 7, path === 'rotation' ? 4 : 3).map((k) => {
        const value = path === 'rotation' ? k.value.map((x) => x / Math.hypot(...k.value)) : k.value;
        const jitter = () => value.map((x) => x + (rand() - 0.5) * 0.5);
        return { ...k, value, inHandle: jitter(), outHandle: jitter() };
      });
      const keyed: KeyedTrack = { target: 'bone', path, keys };
      const track = toGltfTrack(keyed);
      const interpolant = await threeInterpolant(track);
      const { TrackSampler } = await import('../src/index');
      const sampler = new TrackSampler(track);
      const out = new Float32Array(sampler.components);
      const end = keys[keys.length - 1].time;
      for (let s = 0; s <= 200; s++) {
        const t = (end * s) / 200;
        sampler.sample(t, out, 0);
        const theirs = evaluate(interpolant, t);
        Array.from(out).forEach((x, i) => expect(x).toBeCloseTo(theirs[i], 5));
      }
    }
  });

  it('reads back the type that made the handles, through glTF', () => {
    const rand = random(5);
    const keys = randomKeys(rand, 5);
    for (const type of ['auto-clamped', 'auto', 'vector'] as const) {
      const typed = keys.map((_, k) => (k === 2 ? withHandleType(keys, 2, type) : keys[k]));
      const back = keyedTrack(toGltfTrack({ target: 'bone', path: 'translation', keys: typed })).keys;
      expect(handleTypeOf(back, 2)).toBe(type);
    }
    const bent = {
      ...keys[2],
      inHandle: keys[2].value.map((x) => x + 0.3),
      outHandle: keys[2].value.map((x) => x + 0.3),
    };
    expect(
      handleTypeOf(
        keys.map((k, i) => (i === 2 ? bent : k)),
        2,
      ),
    ).toBe('free');
    const aligned = withHandleType(
      keys.map((k, i) => (i === 2 ? bent : k)),
      2,
      'aligned',
    );
    const withAligned = keys.map((k, i) => (i === 2 ? aligned : k));
    expect(handleTypeOf(withAligned, 2)).toBe('aligned');
    const s = slopesOf(withAligned, 2);
    s.in!.forEach((x, i) => expect(x).toBeCloseTo(s.out![i], 9));
  });
});

const clipOf = (keys: Key[]): Clip => {
  const track = toGltfTrack({ target: 'bone', path: 'translation', keys });
  return { name: 'c', duration: keys[keys.length - 1].time, tracks: [track] };
};

describe('easings and handle drags on a clip', () => {
  const keys = [key(0, [0, 0, 0], 'linear'), key(1, [2, -1, 4], 'linear'), key(3, [1, 1, 1], 'linear')];

  it('ease in, ease out and ease in-out are u², 2u − u² and 3u² − 2u³ of the segment (three.js samples)', async () => {
    const forms = {
      'ease-in': (u: number) => u * u,
      'ease-out': (u: number) => 2 * u - u * u,
      'ease-in-out': (u: number) => 3 * u * u - 2 * u * u * u,
    };
    for (const [easing, form] of Object.entries(forms) as [keyof typeof forms, (u: number) => number][]) {
      const eased = easeSegments(clipOf(keys), [{ track: 0, key: 1 }], easing);
      const interpolant = await threeInterpolant(eased.tracks[0]);
      for (const u of [0.2, 0.5, 0.7]) {
        const t = 1 + 2 * u;
        const want = keys[1].value.map((x, i) => x + (keys[2].value[i] - x) * form(u));
        evaluate(interpolant, t).forEach((x, i) => expect(x).toBeCloseTo(want[i], 5));
      }
      // The segment before the eased one is still its straight line.
      evaluate(interpolant, 0.5).forEach((x, i) => expect(x).toBeCloseTo(keys[1].value[i] / 2, 5));
    }
  });

  it('a handle drag sets that slope; aligned turns the other side with it, free does not', async () => {
    // Both segments bezier (an aligned handle turns only a bezier side: a linear one stays its line).
    const clip = easeSegments(
      clipOf(keys),
      [
        { track: 0, key: 0 },
        { track: 0, key: 1 },
      ],
      'ease-in-out',
    );
    const slope = [3, -2, 0.5];
    const aligned = dragHandle(clip, { track: 0, key: 1 }, 'out', slope, false);
    const free = dragHandle(clip, { track: 0, key: 1 }, 'out', slope, true);
    const a = slopesOf(keyedTrack(aligned.tracks[0]).keys, 1);
    const f = slopesOf(keyedTrack(free.tracks[0]).keys, 1);
    a.out!.forEach((x, i) => expect(x).toBeCloseTo(slope[i], 4));
    a.in!.forEach((x, i) => expect(x).toBeCloseTo(slope[i], 4));
    f.out!.forEach((x, i) => expect(x).toBeCloseTo(slope[i], 4));
    // Free keeps the in-side as the ease in-out before left it: flat.
    f.in!.forEach((x) => expect(x).toBeCloseTo(0, 6));
    // Hermite closed form at the middle of the dragged segment: v0 + Δt/8·(m0 − m1) + Δv/2 with m1 = 0.
    const interpolant = await threeInterpolant(free.tracks[0]);
    const mid = evaluate(interpolant, 2);
    mid.forEach((x, i) => {
      const v0 = keys[1].value[i],
        v1 = keys[2].value[i];
      expect(x).toBeCloseTo((v0 + v1) / 2 + (2 / 8) * slope[i], 5);
    });
  });

  it('dragging a handle into a linear segment makes it bezier and keeps its far end straight', async () => {
    const dragged = dragHandle(clipOf(keys), { track: 0, key: 1 }, 'in', [0, 0, 0], true);
    const after = keyedTrack(dragged.tracks[0]).keys;
    expect(after[0].interpolation).toBe('bezier');
    expect(after[1].interpolation).toBe('linear');
    const s0 = slopesOf(after, 0).out!;
    s0.forEach((x, i) => expect(x).toBeCloseTo(keys[1].value[i] - keys[0].value[i], 4));
    // Hermite at u = ½ with m0 = Δv/Δt, m1 = 0, Δt = 1: (v0 + v1)/2 + (m0 − m1)/8.
    const interpolant = await threeInterpolant(dragged.tracks[0]);
    evaluate(interpolant, 0.5).forEach((x, i) => expect(x).toBeCloseTo(keys[1].value[i] / 2 + keys[1].value[i] / 8, 5));
    // The linear segment after it still plays its straight line.
    evaluate(interpolant, 2).forEach((x, i) => expect(x).toBeCloseTo((keys[1].value[i] + keys[2].value[i]) / 2, 5));
  });

  it('refuses bad handle edits with a typed error and leaves the clip as it was', () => {
    const clip = clipOf(keys);
    const before = clip.tracks[0];
    expect(() => dragHandle(clip, { track: 0, key: 0 }, 'in', [0, 0, 0], false)).toThrow(KeyEditError);
    expect(() => dragHandle(clip, { track: 0, key: 1 }, 'out', [NaN, 0, 0], false)).toThrow(/finite/);
    expect(() => dragHandle(clip, { track: 0, key: 1 }, 'out', [0, 0], false)).toThrow(KeyEditError);
    expect(() => setHandleType(clip, [{ track: 3, key: 0 }], 'vector')).toThrow(KeyEditError);
    expect(clip.tracks[0]).toBe(before);
    // Easing the last key (no segment after it) changes nothing.
    expect(easeSegments(clip, [{ track: 0, key: 2 }], 'ease-in')).toBe(clip);
  });
});
