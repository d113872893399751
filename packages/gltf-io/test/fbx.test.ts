// FBX in: Blender's own FBX exporter wrote the character (scripts/blender/make_fbx.py: Mixamo's bone names,
// a mesh skinned to them, a walk-like clip), and Blender's world joint positions and skinned vertices are the
// oracle. Broken files are an FbxError naming the part, quickly, never a crash or a partial scene.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { zlibSync } from 'three/examples/jsm/libs/fflate.module.js';
import { describe, expect, it } from 'vitest';
import { compileClip, compileSkeleton, findBoneMap, Pose, sampleClip, templateSkeleton } from '@bonework/skeleton';
import { exportGltf, FbxError, posePrimitives, readFbx, validateWithKhronos } from '../src/index';
import { checkFbx } from '../src/fbx/checkFbx';

const FOLDER = fileURLToPath(new URL('./fixtures/fbx/', import.meta.url));
const fbx = new Uint8Array(readFileSync(join(FOLDER, 'mixamo_walk.fbx')));
type V3 = [number, number, number];
const oracle = JSON.parse(readFileSync(join(FOLDER, 'mixamo_walk.json'), 'utf8')) as {
  fps: number;
  vertices: number;
  rest: Record<string, V3>;
  frames: { frame: number; joints: Record<string, V3> }[];
  posed: { frame: number; vertices: V3[] };
};
const distance = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const TOLERANCE = 1e-4; // 0.1 mm

describe('readFbx on a Blender-made Mixamo-style character', () => {
  it('keeps the bone names as the file spells them (mixamorig:…), in metres, with the clip', async () => {
    const { document, unitScale, format, version } = await readFbx(fbx, 'walker');
    expect(format).toBe('binary');
    expect(version).toBeGreaterThanOrEqual(7400);
    expect(unitScale).toBeCloseTo(0.01, 6);
    expect(document.skeleton.bones.map((b) => b.name).sort()).toEqual(Object.keys(oracle.rest).sort());
    expect(document.clips).toHaveLength(1);
    expect(document.clips[0].name).toMatch(/walk/);
    // 48 frame steps at 24 fps.
    expect(document.clips[0].duration).toBeCloseTo(48 / 24, 3);
    for (const bone of document.skeleton.bones) expect(bone.rest.scale[0]).toBeCloseTo(1, 5);
  });

  it('puts the rest joints where Blender has them, within 0.1 mm', async () => {
    const { document } = await readFbx(fbx);
    const layout = compileSkeleton(document.skeleton);
    const pose = new Pose(layout);
    pose.resetToRest();
    pose.computeWorld();
    let worst = 0;
    for (const [name, at] of Object.entries(oracle.rest))
      worst = Math.max(worst, distance(pose.world.subarray(16 * layout.indexOf(name) + 12), at));
    expect(worst).toBeLessThan(TOLERANCE);
  });

  it("plays the clip with Blender's world joint positions at every eighth frame, within 0.1 mm", async () => {
    const { document } = await readFbx(fbx);
    const clip = document.clips[0];
    const layout = compileSkeleton(document.skeleton);
    const binding = compileClip(clip, layout);
    const pose = new Pose(layout);
    let worst = 0;
    for (const { frame, joints } of oracle.frames) {
      pose.resetToRest();
      sampleClip(binding, frame / oracle.fps, pose);
      pose.computeWorld();
      for (const [name, at] of Object.entries(joints))
        worst = Math.max(worst, distance(pose.world.subarray(16 * layout.indexOf(name) + 12), at));
    }
    expect(worst).toBeLessThan(TOLERANCE);
  });

  it('skins the mesh as Blender does at a frame of the clip (every vertex within 0.1 mm)', async () => {
    const { document } = await readFbx(fbx);
    expect(document.skins).toHaveLength(1);
    const posed = posePrimitives(document, null, { clip: 0, time: oracle.posed.frame / oracle.fps });
    const ours: number[][] = [];
    for (const p of posed.primitives) for (let i = 0; i < p.count; i++) ours.push(p.positions.slice(3 * i, 3 * i + 3));
    // The loader splits vertices per face corner: compare as point sets, both ways.
    const nearest = (from: ArrayLike<number>, to: ArrayLike<number>[]) => Math.min(...to.map((v) => distance(from, v)));
    let worst = 0;
    for (const v of oracle.posed.vertices) worst = Math.max(worst, nearest(v, ours));
    for (const v of ours) worst = Math.max(worst, nearest(v, oracle.posed.vertices));
    expect(worst).toBeLessThan(TOLERANCE);
    // And the rest pose is not what Blender has at that frame (the test could fail).
    const rest = posePrimitives(document, null, { clip: null });
    const moved = Math.max(
      ...oracle.posed.vertices.map((v) =>
        nearest(
          v,
          rest.primitives.flatMap((p) =>
            Array.from({ length: p.count }, (_, i) => p.positions.slice(3 * i, 3 * i + 3)),
          ),
        ),
      ),
    );
    expect(moved).toBeGreaterThan(0.05);
  });

  it('exports as a glTF the Khronos validator finds no error in', async () => {
    const { document } = await readFbx(fbx, 'walker');
    const result = await exportGltf(document, null, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('not a GLB');
    const report = await validateWithKhronos(result.glb);
    expect(report.errors, report.messages.join('\n')).toBe(0);
  });

  it('maps every bone of the humanoid template from the Mixamo names', async () => {
    const { document } = await readFbx(fbx);
    const target = templateSkeleton('humanoid');
    const report = findBoneMap(document.skeleton, target);
    expect(report.unmapped).toEqual([]);
    expect(report.mapped).toHaveLength(target.bones.length);
    expect(report.map['UpperLeg.L']).toBe('mixamorig:LeftUpLeg');
    expect(report.map['Hand.R']).toBe('mixamorig:RightHand');
  });
});

describe('readFbx on broken files', () => {
  const view = new DataView(fbx.buffer, fbx.byteOffset, fbx.byteLength);
  const withVersion = (version: number) => {
    const copy = fbx.slice();
    new DataView(copy.buffer).setUint32(23, version, true);
    return copy;
  };
  /** The byte offset of the biggest compressed array property (type letter, count, encoding 1, stored bytes). */
  const biggestCompressedArray = () => {
    let best = -1;
    for (let i = 27; i < fbx.length - 13; i++)
      if ('dfil'.includes(String.fromCharCode(fbx[i])) && view.getUint32(i + 5, true) === 1) {
        const count = view.getUint32(i + 1, true);
        const stored = view.getUint32(i + 9, true);
        const plausible = count > 8 && stored > 8 && stored < 100_000 && fbx[i + 13] === 0x78; // a zlib header
        if (plausible && (best < 0 || stored > view.getUint32(best + 9, true))) best = i;
      }
    if (best < 0) throw new Error('no compressed array');
    return best;
  };
  const bomb = () => {
    // A compressed array that inflates to a hundred times what it declares.
    const at = biggestCompressedArray();
    const stored = view.getUint32(at + 9, true);
    const count = view.getUint32(at + 1, true);
    const size = { d: 8, f: 4, i: 4, l: 8 }[String.fromCharCode(fbx[at]) as 'd'];
    const big = zlibSync(new Uint8Array(count * size * 100));
    if (big.length > stored) throw new Error('the bomb does not fit');
    const copy = fbx.slice();
    copy.set(big, at + 13);
    copy.fill(0, at + 13 + big.length, at + 13 + stored);
    return copy;
  };
  const ascii = (version: number) =>
    new TextEncoder().encode(
      `; FBX ${Math.floor(version / 1000)}.${(version % 1000) / 100}.0 project file\nFBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n\tFBXVersion: ${version}\n}\n`,
    );
  const cases: [string, Uint8Array, RegExp][] = [
    ['empty', new Uint8Array(0), /FBX header: neither a binary FBX nor an ASCII FBX/],
    [
      'wrong magic',
      (() => {
        const c = fbx.slice();
        c[0] = 0x4c;
        return c;
      })(),
      /FBX header: neither/,
    ],
    [
      'damaged magic',
      (() => {
        const c = fbx.slice();
        c[21] = 0;
        return c;
      })(),
      /FBX header: the binary FBX magic is damaged/,
    ],
    ['a PNG', new Uint8Array([0x89, 0x50, 0x4e, 0x47, 13, 10, 26, 10, 0, 0, 0, 13]), /FBX header: neither/],
    ['FBX 6.1', withVersion(6100), /FBX header: version 6100: FBX 7\.x/],
    ['a future version', withVersion(9000), /FBX header: version 9000/],
    ['truncated to half', fbx.slice(0, fbx.length >> 1), /FBX node "\w+" \(byte \d+\): ends at byte \d+, the file at/],
    ['truncated in the header', fbx.slice(0, 20), /FBX header/],
    ['truncated before the footer', fbx.slice(0, fbx.length - 100), /FBX (footer|node|top level)/],
    [
      'a node that ends before it starts',
      (() => {
        const c = fbx.slice();
        new DataView(c.buffer).setUint32(27, 10, true);
        return c;
      })(),
      /FBX node "\w+" \(byte 27\): its end \(byte 10\) is outside its parent/,
    ],
    ['a zip bomb in an array', bomb(), /array property \d+: its compressed data is not \d+ elements/],
    [
      'an unknown property type',
      (() => {
        const c = fbx.slice();
        c[biggestCompressedArray()] = 'Q'.charCodeAt(0);
        return c;
      })(),
      /property \d+ has the unknown type "Q"/,
    ],
    ['ASCII FBX 6.1', ascii(6100), /FBX FBXHeaderExtension: version 6100/],
    [
      'ASCII with an unclosed node',
      ascii(7400).slice(0, -2),
      /FBX line \d+: the file ends with 1 node\(s\) still open/,
    ],
    ['ASCII without a skeleton', ascii(7400), /FBX Objects: the file has no skeleton/],
  ];
  for (const [label, bytes, message] of cases) {
    it(`refuses ${label}, naming the part`, async () => {
      const started = performance.now();
      const error = await readFbx(bytes).catch((e: unknown) => e);
      expect(error).toBeInstanceOf(FbxError);
      expect((error as Error).message).toMatch(message);
      expect(performance.now() - started).toBeLessThan(20_000);
    });
  }

  it('checks a good file without complaint and finds its models', () => {
    const layout = checkFbx(fbx);
    expect(layout.hasLimbNodes).toBe(true);
    expect(layout.modelNames).toContain('mixamorig:Hips');
  });

  it('never crashes on 200 mangled copies: a result or an FbxError', async () => {
    let seed = 17;
    const random = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
    for (let n = 0; n < 200; n++) {
      const copy = fbx.slice(0, n % 4 === 0 ? Math.floor(random() * fbx.length) : fbx.length);
      for (let k = 0; k < 1 + (n % 7); k++) copy[Math.floor(random() * copy.length)] = Math.floor(random() * 256);
      const outcome = await readFbx(copy).then(
        () => 'read',
        (e: unknown) => e,
      );
      if (outcome !== 'read') expect(outcome, `case ${n}`).toBeInstanceOf(FbxError);
    }
  });
});
