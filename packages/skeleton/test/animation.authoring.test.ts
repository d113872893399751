// Key authoring: per-key interpolation over glTF tracks, key edits, and the exact conversion to glTF.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { exportGltf, importGltf } from '@bonework/gltf-io';
import {
  TrackSampler,
  compileClip,
  compileSkeleton,
  copyKeys,
  createClip,
  deleteKeys,
  earliestMove,
  holdTime,
  insertKey,
  insertKeys,
  keyTimes,
  keyedTrack,
  moveKeys,
  pasteKeys,
  Pose,
  sampleClip,
  sampleKeyedTrack,
  setKeyHandles,
  setKeyInterpolation,
  toGltfTrack,
  KeyEditError,
  type Clip,
  type Key,
  type KeyedTrack,
  type Track,
} from '../src';
import { random, randomRotation } from './fixtures';

const EMPTY: Clip = createClip('Empty', []);

function sampleTrack(track: Track, time: number): number[] {
  const sampler = new TrackSampler(track);
  const out = new Float32Array(sampler.components);
  sampler.sample(time, out, 0);
  return Array.from(out);
}

function key(
  time: number,
  value: number[],
  interpolation: Key['interpolation'],
  inHandle: number[] | null = null,
  outHandle: number[] | null = null,
): Key {
  return { time: Math.fround(time), value, interpolation, inHandle, outHandle };
}

/** Largest difference between the authored curve and its glTF track sampled by TrackSampler, at many times. */
function worstDifference(keyed: KeyedTrack, track = toGltfTrack(keyed), samples = 997): number {
  const end = keyed.keys[keyed.keys.length - 1].time + 0.25;
  let worst = 0;
  for (let s = 0; s <= samples; s++) {
    const t = -0.1 + (s / samples) * (end + 0.1);
    const a = sampleKeyedTrack(keyed, t);
    const b = sampleTrack(track, t);
    // q and −q are one rotation
    const sign = keyed.path === 'rotation' && a.reduce((d, x, i) => d + x * b[i], 0) < 0 ? -1 : 1;
    a.forEach((x, i) => (worst = Math.max(worst, Math.abs(x - sign * b[i]))));
  }
  return worst;
}

describe('insertKey', () => {
  it('creates the track, keeps times increasing, replaces a key at the same time', () => {
    let clip = insertKey(EMPTY, { target: 'Arm', path: 'translation', time: 1, value: [1, 0, 0] });
    clip = insertKey(clip, { target: 'Arm', path: 'translation', time: 0, value: [0, 0, 0] });
    clip = insertKey(clip, { target: 'Arm', path: 'translation', time: 0.5, value: [5, 0, 0] });
    expect(clip.tracks).toHaveLength(1);
    expect(Array.from(clip.tracks[0].times)).toEqual([0, 0.5, 1]);
    expect(clip.tracks[0].interpolation).toBe('LINEAR');
    expect(clip.duration).toBe(1);
    clip = insertKey(clip, { target: 'Arm', path: 'translation', time: 0.50001, value: [2, 0, 0] });
    expect(Array.from(clip.tracks[0].times)).toEqual([0, 0.5, 1].map(Math.fround));
    expect(sampleTrack(clip.tracks[0], 0.25)).toEqual([1, 0, 0]);
  });

  it('adds tracks per bone and path, leaves the other tracks as they are', () => {
    const a = insertKey(EMPTY, { target: 'Arm', path: 'translation', time: 0, value: [0, 1, 0] });
    const b = insertKey(a, { target: 'Leg', path: 'scale', time: 2, value: [2, 2, 2] });
    expect(b.tracks.map((t) => `${t.target}.${t.path}`)).toEqual(['Arm.translation', 'Leg.scale']);
    expect(b.tracks[0]).toBe(a.tracks[0]);
    expect(b.duration).toBe(2);
  });

  it('normalizes rotations and keeps each key in the hemisphere of the previous one', () => {
    const q = [0, 0, Math.sin(0.4), Math.cos(0.4)];
    let clip = insertKey(EMPTY, { target: 'Arm', path: 'rotation', time: 0, value: q.map((x) => 2 * x) });
    clip = insertKey(clip, { target: 'Arm', path: 'rotation', time: 1, value: q.map((x) => -x) });
    const keys = keyedTrack(clip.tracks[0]).keys;
    expect(Math.hypot(...keys[0].value)).toBeCloseTo(1, 6);
    expect(keys[1].value[3]).toBeGreaterThan(0);
  });

  it('refuses values of the wrong width and negative times', () => {
    expect(() => insertKey(EMPTY, { target: 'A', path: 'translation', time: 0, value: [1, 2] })).toThrowError(
      KeyEditError,
    );
    expect(() => insertKey(EMPTY, { target: 'A', path: 'scale', time: -1, value: [1, 1, 1] })).toThrow(/before 0 s/);
    expect(() => insertKey(EMPTY, { target: 'A', path: 'rotation', time: 0, value: [0, 0, 0, 0] })).toThrowError(
      KeyEditError,
    );
  });
});

describe('moveKeys, deleteKeys, copy and paste', () => {
  const base = insertKeys(
    EMPTY,
    [0, 1, 2, 3].map((t) => ({ target: 'A', path: 'translation' as const, time: t, value: [t * 10, 0, 0] })),
  );

  it('moves keys in time and re-sorts when they pass others', () => {
    const moved = moveKeys(base, [{ track: 0, key: 1 }], 1.5); // 1 → 2.5
    expect(Array.from(moved.tracks[0].times)).toEqual([0, 2, 2.5, 3]);
    expect(keyedTrack(moved.tracks[0]).keys.map((k) => k.value[0])).toEqual([0, 20, 10, 30]);
  });

  it('a moved key landing on a key that stays replaces it', () => {
    const moved = moveKeys(base, [{ track: 0, key: 1 }], 1);
    expect(Array.from(moved.tracks[0].times)).toEqual([0, 2, 3]);
    expect(keyedTrack(moved.tracks[0]).keys.map((k) => k.value[0])).toEqual([0, 10, 30]);
  });

  it('moving keys together keeps their spacing; before 0 s is refused, earliestMove tells the limit', () => {
    const refs = [
      { track: 0, key: 1 },
      { track: 0, key: 2 },
    ];
    expect(Array.from(moveKeys(base, refs, -0.5).tracks[0].times)).toEqual([0, 0.5, 1.5, 3]);
    expect(earliestMove(base, refs)).toBe(-1);
    expect(() => moveKeys(base, refs, -1.5)).toThrow(expect.objectContaining({ code: 'negative-time' }));
  });

  it('deletes keys, and the track with its last key', () => {
    const fewer = deleteKeys(base, [
      { track: 0, key: 0 },
      { track: 0, key: 3 },
    ]);
    expect(Array.from(fewer.tracks[0].times)).toEqual([1, 2]);
    expect(fewer.duration).toBe(2);
    expect(
      deleteKeys(
        base,
        [0, 1, 2, 3].map((key) => ({ track: 0, key })),
      ).tracks,
    ).toHaveLength(0);
    expect(() => deleteKeys(base, [{ track: 0, key: 9 }])).toThrow(expect.objectContaining({ code: 'bad-key-ref' }));
  });

  it('pastes copied keys with the earliest at the playhead, into other clips too', () => {
    const board = copyKeys(base, [
      { track: 0, key: 2 },
      { track: 0, key: 1 },
    ]);
    const pasted = pasteKeys(base, board, 5);
    expect(Array.from(pasted.tracks[0].times)).toEqual([0, 1, 2, 3, 5, 6]);
    expect(
      keyedTrack(pasted.tracks[0])
        .keys.slice(4)
        .map((k) => k.value[0]),
    ).toEqual([10, 20]);
    const elsewhere = pasteKeys(EMPTY, board, 0.5);
    expect(elsewhere.tracks[0].target).toBe('A');
    expect(Array.from(elsewhere.tracks[0].times)).toEqual([0.5, 1.5]);
  });

  it('lists key times for jumping', () => {
    const two = insertKey(base, { target: 'B', path: 'scale', time: 1.25, value: [1, 1, 1] });
    expect(keyTimes(two)).toEqual([0, 1, 1.25, 2, 3]);
    expect(keyTimes(two, new Set(['B']))).toEqual([1.25]);
  });
});

describe('interpolation modes and the glTF track', () => {
  const line = [0, 1, 3, 4].map((t, i) => ({
    target: 'A',
    path: 'translation' as const,
    time: t,
    value: [i % 2 ? 2 : -1, t, 0.5 * i],
  }));
  const base = insertKeys(EMPTY, line);
  const all = (clip: Clip) => clip.tracks[0] && keyedTrack(clip.tracks[0]).keys.map((_, key) => ({ track: 0, key }));

  it('all linear → LINEAR, all constant → STEP, with any bezier → CUBICSPLINE', () => {
    expect(base.tracks[0].interpolation).toBe('LINEAR');
    const step = setKeyInterpolation(base, all(base), 'constant');
    expect(step.tracks[0].interpolation).toBe('STEP');
    expect(step.tracks[0].times.length).toBe(4);
    expect(sampleTrack(step.tracks[0], 0.99)).toEqual(line[0].value.map(Math.fround));
    const cubic = setKeyInterpolation(base, [{ track: 0, key: 1 }], 'bezier');
    expect(cubic.tracks[0].interpolation).toBe('CUBICSPLINE');
    expect(keyedTrack(cubic.tracks[0]).keys.map((k) => k.interpolation)).toEqual([
      'linear',
      'bezier',
      'linear',
      'linear',
    ]);
  });

  it('a constant key inside a linear track holds until one float32 step before the next key', () => {
    const mixed = setKeyInterpolation(base, [{ track: 0, key: 1 }], 'constant');
    const track = mixed.tracks[0];
    expect(track.interpolation).toBe('LINEAR');
    expect(Array.from(track.times)).toEqual([0, 1, holdTime(3), 3, 4]);
    expect(holdTime(3)).toBeLessThan(3);
    expect(holdTime(3)).toBe(Math.fround(3 - 2 ** -22));
    expect(sampleTrack(track, holdTime(3))).toEqual(line[1].value.map(Math.fround));
    expect(sampleTrack(track, 3)).toEqual(line[2].value.map(Math.fround));
    // Decoding hides the hold key.
    expect(keyedTrack(track).keys.map((k) => [k.time, k.interpolation])).toEqual([
      [0, 'linear'],
      [1, 'constant'],
      [3, 'linear'],
      [4, 'linear'],
    ]);
    expect(worstDifference(keyedTrack(track))).toBeLessThan(1e-6);
  });

  it('bezier handles at one third give glTF tangents 3·(handle − value)/Δt: equal samples at many times', () => {
    // One segment of length 2 with explicit handles: B(½) = (P0 + 3·P1 + 3·P2 + P3)/8.
    const keyed: KeyedTrack = {
      target: 'A',
      path: 'translation',
      keys: [key(1, [0, 0, 0], 'bezier', null, [3, -1, 0]), key(3, [1, 2, 4], 'bezier', [-2, 2, 5], null)],
    };
    const track = toGltfTrack(keyed);
    expect(track.interpolation).toBe('CUBICSPLINE');
    // out-tangent of key 0 = 3·(3 − 0)/2 = 4.5; in-tangent of key 1 = 3·(1 − (−2))/2 = 4.5 (x); y: 3·(0 − 2... )
    expect(track.values[2 * 3 + 0]).toBeCloseTo(4.5, 6);
    expect(track.values[3 * 3 + 0]).toBeCloseTo(4.5, 6);
    expect(track.values[3 * 3 + 1]).toBeCloseTo(0, 6);
    expect(track.values[3 * 3 + 2]).toBeCloseTo(-1.5, 6);
    const mid = sampleTrack(track, 2);
    expect(mid[0]).toBeCloseTo((0 + 9 - 6 + 1) / 8, 6);
    expect(mid[1]).toBeCloseTo((0 - 3 + 6 + 2) / 8, 6);
    expect(mid[2]).toBeCloseTo((0 + 0 + 15 + 4) / 8, 6);
    expect(worstDifference(keyed, track)).toBeLessThan(1e-6);
    // ... and back: decoding gives the handles again.
    const back = keyedTrack(track).keys;
    back[0].outHandle!.forEach((x, i) => expect(x).toBeCloseTo([3, -1, 0][i], 5));
    back[1].inHandle!.forEach((x, i) => expect(x).toBeCloseTo([-2, 2, 5][i], 5));
  });

  it('a bezier that is also a straight line (equal values, flat handles) reads back as bezier', () => {
    const keyed: KeyedTrack = {
      target: 'A',
      path: 'translation',
      keys: [key(0, [1, 2, 3], 'bezier'), key(1, [1, 2, 3], 'bezier')],
    };
    const track = toGltfTrack(keyed);
    expect(track.interpolation).toBe('CUBICSPLINE');
    expect(keyedTrack(track).keys.map((k) => k.interpolation)).toEqual(['bezier', 'bezier']);
  });

  it('random mixes of constant, linear and bezier keys (automatic and explicit handles) convert exactly', () => {
    const rand = random(8);
    const modes = ['constant', 'linear', 'bezier'] as const;
    for (let trial = 0; trial < 40; trial++) {
      const rotation = trial % 2 === 1;
      const n = 2 + Math.floor(rand() * 6);
      let t = rand();
      const keys: Key[] = [];
      let prev: number[] | null = null;
      for (let k = 0; k < n; k++) {
        let value: number[] = rotation
          ? [...randomRotation(rand, 1.2)]
          : [rand() * 4 - 2, rand() * 4 - 2, rand() * 4 - 2];
        if (rotation && prev && value.reduce((d, x, i) => d + x * prev![i], 0) < 0) value = value.map((x) => -x);
        prev = value;
        const handle = () => (rand() < 0.5 ? null : value.map((x) => x + (rand() - 0.5) * 0.6));
        keys.push(key(t, value, modes[Math.floor(rand() * 3)], handle(), handle()));
        t += 0.05 + rand();
      }
      const keyed: KeyedTrack = { target: 'A', path: rotation ? 'rotation' : 'translation', keys };
      expect(worstDifference(keyed), `trial ${trial}`).toBeLessThan(1e-6);
      // The decoded form samples the same, and encodes to the same track.
      const track = toGltfTrack(keyed);
      const decoded = keyedTrack(track);
      expect(decoded.keys.map((k) => k.interpolation).slice(0, -1)).toEqual(
        keys.map((k) => k.interpolation).slice(0, -1),
      );
      expect(worstDifference(decoded, track)).toBeLessThan(1e-6);
      const again = toGltfTrack(decoded);
      expect(Array.from(again.times)).toEqual(Array.from(track.times));
      Array.from(again.values).forEach((x, i) =>
        expect(Math.abs(x - track.values[i])).toBeLessThan(1e-5 * Math.max(1, Math.abs(track.values[i]))),
      );
    }
  });

  it('linear rotations slerp in a LINEAR track, and the automatic bezier eases two keys', () => {
    const quarter = [0, 0, Math.SQRT1_2, Math.SQRT1_2];
    let clip = insertKeys(EMPTY, [
      { target: 'A', path: 'rotation', time: 0, value: [0, 0, 0, 1] },
      { target: 'A', path: 'rotation', time: 1, value: quarter },
    ]);
    const at = (c: Clip, t: number) =>
      2 * Math.atan2(sampleTrack(c.tracks[0], t)[2], sampleTrack(c.tracks[0], t)[3]) * (180 / Math.PI);
    expect(at(clip, 0.25)).toBeCloseTo(22.5, 4);
    clip = setKeyInterpolation(clip, [{ track: 0, key: 0 }], 'bezier');
    expect(at(clip, 0.5)).toBeCloseTo(45, 4);
    expect(at(clip, 0.1)).toBeLessThan(9); // eased: slower than linear at the start
    clip = setKeyHandles(clip, { track: 0, key: 0 }, null, [0, 0, 0.5, 1]);
    expect(keyedTrack(clip.tracks[0]).keys[0].outHandle).toEqual([0, 0, 0.5, 1]);
  });
});

describe('round trip through gltf-io', () => {
  it('export and import give the same sampled pose within 1e-5', async () => {
    const path = fileURLToPath(
      new URL('../../../../shared/assets/gltf/RiggedSimple/glTF-Binary/RiggedSimple.glb', import.meta.url),
    );
    const { document, source } = await importGltf(new Uint8Array(readFileSync(path)));
    const bones = document.skeleton.bones.map((b) => b.name);
    const rand = random(3);
    const modes = ['constant', 'linear', 'bezier'] as const;
    let clip = createClip('Authored', []);
    for (const bone of bones) {
      for (const t of [0, 0.4, 1.1, 2]) {
        clip = insertKey(clip, { target: bone, path: 'rotation', time: t, value: [...randomRotation(rand, 1.5)] });
        clip = insertKey(clip, { target: bone, path: 'translation', time: t + 0.1, value: [rand(), rand(), rand()] });
        clip = insertKey(clip, { target: bone, path: 'scale', time: t * 0.7, value: [1 + rand(), 1, 1] });
      }
    }
    clip.tracks.forEach((track, i) => {
      const n = keyedTrack(track).keys.length;
      for (let k = 0; k < n; k++) clip = setKeyInterpolation(clip, [{ track: i, key: k }], modes[(i + k) % 3]);
    });
    expect(clip.tracks.some((t) => t.interpolation === 'CUBICSPLINE')).toBe(true);
    const edited = { ...document, clips: [...document.clips, clip] };
    const result = await exportGltf(edited, source, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    const back = (await importGltf(result.glb)).document;
    const again = back.clips.find((c) => c.name === 'Authored')!;
    expect(again).toBeDefined();
    const layout = compileSkeleton(document.skeleton);
    const ours = new Pose(layout),
      theirs = new Pose(compileSkeleton(back.skeleton));
    const a = compileClip(clip, layout),
      b = compileClip(again, theirs.layout);
    let worst = 0;
    for (let s = 0; s <= 200; s++) {
      const t = (s / 200) * 2.3;
      ours.resetToRest();
      theirs.resetToRest();
      sampleClip(a, t, ours);
      sampleClip(b, t, theirs);
      for (const field of ['translations', 'rotations', 'scales'] as const) {
        ours[field].forEach((x, i) => (worst = Math.max(worst, Math.abs(x - theirs[field][i]))));
      }
    }
    expect(worst).toBeLessThan(1e-5);
    // Per-key interpolation survives the file.
    expect(
      again.tracks.map((t) =>
        keyedTrack(t)
          .keys.map((k) => k.interpolation)
          .slice(0, -1),
      ),
    ).toEqual(
      clip.tracks.map((t) =>
        keyedTrack(t)
          .keys.map((k) => k.interpolation)
          .slice(0, -1),
      ),
    );
  });
});
