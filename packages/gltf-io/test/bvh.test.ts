// BVH in: Blender's own exporter wrote the files (scripts/blender/make_bvh.py) and Blender's world joint
// positions are the oracle; channel orders ZXY and YXZ, centimetres and metres, 30 and 120 fps, with and
// without end sites; broken files are a BvhError naming the part, quickly.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { compileClip, compileSkeleton, Pose, sampleClip } from '@bonework/skeleton';
import { BvhError, readBvh } from '../src/index';

const FOLDER = fileURLToPath(new URL('./fixtures/bvh/', import.meta.url));
const text = (name: string) => readFileSync(join(FOLDER, name), 'utf8');

interface Oracle {
  fps: number;
  frames: { frame: number; joints: Record<string, [number, number, number]> }[];
}

async function worst(bvh: string, oracle: Oracle) {
  const { skeleton, clips } = await readBvh(bvh, 'walk');
  const layout = compileSkeleton(skeleton);
  const binding = compileClip(clips[0], layout);
  const pose = new Pose(layout);
  let worstDistance = 0;
  for (const { frame, joints } of oracle.frames) {
    pose.resetToRest();
    // At the file's own key time (its Frame Time has 6 decimals: 0.008333 s, not 1/120).
    sampleClip(binding, clips[0].tracks[0].times[frame], pose);
    pose.computeWorld();
    for (const [name, at] of Object.entries(joints)) {
      const b = layout.indexOf(name);
      expect(b, name).toBeGreaterThanOrEqual(0);
      const w = pose.world.subarray(16 * b + 12, 16 * b + 15);
      worstDistance = Math.max(worstDistance, Math.hypot(w[0] - at[0], w[1] - at[1], w[2] - at[2]));
    }
  }
  return worstDistance;
}

describe('readBvh', () => {
  for (const file of ['walk_zxy_30fps_cm', 'walk_yxz_120fps_m']) {
    it(`${file}: Blender's world joint positions at every tenth frame within 0.1 mm`, async () => {
      const oracle = JSON.parse(text(`${file}.json`)) as Oracle;
      expect(await worst(text(`${file}.bvh`), oracle)).toBeLessThan(1e-4);
    });
  }

  it('reads the frame rate, the units and the end sites', async () => {
    const cm = await readBvh(text('walk_zxy_30fps_cm.bvh'), 'walk');
    const m = await readBvh(text('walk_yxz_120fps_m.bvh'), 'walk');
    expect(cm.unitScale).toBe(0.01);
    expect(m.unitScale).toBe(1);
    expect(cm.clips[0].name).toBe('walk');
    expect(cm.clips[0].duration).toBeCloseTo(30 / 30, 4);
    expect(cm.clips[0].tracks[0].times).toHaveLength(31);
    expect(m.clips[0].duration).toBeCloseTo(60 / 120, 4);
    expect(m.clips[0].tracks[0].times[1]).toBeCloseTo(1 / 120, 6);
    expect(cm.skeleton.bones.map((b) => b.name)).toContain('Head_end');
    // Translations only where the file has position channels (the root and the bones not joined to their parent).
    const moved = new Set(cm.clips[0].tracks.filter((t) => t.path === 'translation').map((t) => t.target));
    expect(moved.has('Hips')).toBe(true);
    expect(moved.has('LeftForeArm')).toBe(false);
  });

  it('reads a file without end sites the same', async () => {
    const withEnds = text('walk_zxy_30fps_cm.bvh');
    const without = withEnds.replace(/^\s*End Site\s*\n\s*\{\s*\n\s*OFFSET[^\n]*\n\s*\}\s*\n/gm, '');
    expect(without).not.toMatch(/End Site/);
    const oracle = JSON.parse(text('walk_zxy_30fps_cm.json')) as Oracle;
    expect(await worst(without, oracle)).toBeLessThan(1e-4);
  });

  const good = text('walk_zxy_30fps_cm.bvh');
  const broken: [string, string, RegExp][] = [
    ['empty', '', /header: the file ends/],
    ['no HIERARCHY', 'MOTION\n', /does not start with HIERARCHY/],
    ['truncated in the hierarchy', good.slice(0, 600), /BVH (joint "\w+"|End Site \(line \d+\)): the file ends/],
    [
      'truncated in the motion',
      good.slice(0, good.lastIndexOf('\n', good.length - 2000)),
      /MOTION frame \d+: the file ends after \d+ of 31 frames/,
    ],
    [
      'cut inside a frame',
      good.slice(0, good.length - 2000),
      /MOTION frame \d+ \(line \d+\): \d+ values, the joints have/,
    ],
    [
      'absurd channel count',
      good.replace('CHANNELS 6 Xposition', 'CHANNELS 1000000000 Xposition'),
      /joint "Hips": CHANNELS 1000000000/,
    ],
    [
      'channel names short of the count',
      good.replace('CHANNELS 3 Zrotation Xrotation Yrotation', 'CHANNELS 3 Zrotation'),
      /CHANNELS 3 lists 1/,
    ],
    ['unknown channel', good.replace('CHANNELS 3 Zrotation', 'CHANNELS 3 Wrotation'), /unknown channel "Wrotation"/],
    ['NaN in a frame', good.replace(/\n0\.000000 95/, '\nNaN 95'), /MOTION frame 0 .*"NaN" is not a finite number/],
    ['a huge value', good.replace(/\n0\.000000 95/, '\n1e300 95'), /MOTION frame 0 .*"1e300" is not a finite number/],
    [
      'NaN offset',
      good.replace('OFFSET 0.000000 95.000000', 'OFFSET 0.000000 nan'),
      /joint "Hips": OFFSET .* not three numbers/,
    ],
    ['absurd frame count', good.replace('Frames: 31', 'Frames: 99999999999'), /too many|more than|ends after/],
    ['negative frame time', good.replace('Frame Time: 0.033333', 'Frame Time: -1'), /Frame Time/],
    ['a row too short', good.replace(/\n(0\.000000 95\.000000) /, '\n'), /MOTION frame 0 .*values, the joints have/],
    // Two braces on one line: three.js's BVHLoader compares whole lines, and took "} }" for a joint (a TypeError).
    ['two closing braces on one line', good.replace(/\}\n(\s*)\}/, '} }'), /HIERARCHY line \d+: expected "}" alone/],
    [
      'two opening braces on one line',
      good.replace('JOINT Spine\n\t{', 'JOINT Spine\n\t{ {'),
      /joint "Spine": .*"\{" alone/,
    ],
  ];
  for (const [label, bvh, message] of broken) {
    it(`refuses ${label}, naming the part`, async () => {
      const started = performance.now();
      await expect(readBvh(bvh)).rejects.toThrow(BvhError);
      await expect(readBvh(bvh)).rejects.toThrow(message);
      expect(performance.now() - started).toBeLessThan(20_000);
    });
  }
});

describe('readBvh on mangled files (fuzz)', () => {
  it('every cut and every flipped character either reads or is a BvhError, never another error', async () => {
    const good = text('walk_zxy_30fps_cm.bvh');
    let seed = 17;
    const rand = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const alphabet = ' \n{}-.0123456789eENaJOINTCHANNELS';
    for (let trial = 0; trial < 200; trial++) {
      let bvh = good.slice(0, Math.floor(rand() * good.length));
      if (trial % 2 === 1) {
        const chars = [...good];
        for (let k = 0; k < 5; k++)
          chars[Math.floor(rand() * chars.length)] = alphabet[Math.floor(rand() * alphabet.length)];
        bvh = chars.join('');
      }
      try {
        const { clips } = await readBvh(bvh);
        for (const track of clips[0].tracks) expect(track.values.every(Number.isFinite)).toBe(true);
      } catch (error) {
        expect(error, String(error)).toBeInstanceOf(BvhError);
      }
    }
  });
});
