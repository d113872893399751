// Bad input on export (issue 21 §4): what would make a broken file is an ExportError naming the part, thrown
// before anything is written, the document given unchanged; what glTF cannot hold and nothing needs (a clip or
// a track with no keys) is left out with a warning, and the file still validates with 0 Khronos errors.
import { mkdtempSync, readFileSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { edits, type RigDocument } from '@bonework/skeleton';
import { exportGltf, importGltf, validateWithKhronos, type PresetId } from '../src/index';
import { runRig } from '../src/cli/rig';
import { sampleFile } from './support/assets';
import { motionDocument } from './support/motion';
import { buildRig, CONVENTIONS, humanoidJoints } from '../../skeleton/test/humanoidRigs';

const work = mkdtempSync(join(tmpdir(), 'bonework-bad-export-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

async function cesium() {
  return importGltf(new Uint8Array(readFileSync(sampleFile('CesiumMan').path)));
}

/** Every preset refuses `doc` with `code`, naming `part`, and leaves the document as it was. */
async function refused(doc: RigDocument, code: string, message: RegExp, presets: PresetId[] = ['gltf', 'unity']) {
  const before = JSON.stringify(doc, (_, v) => (ArrayBuffer.isView(v) ? Array.from(v as Float32Array) : v));
  for (const preset of presets)
    await expect(exportGltf(doc, null, { format: 'glb', preset })).rejects.toMatchObject({
      name: 'ExportError',
      code,
      message: expect.stringMatching(message),
    });
  expect(JSON.stringify(doc, (_, v) => (ArrayBuffer.isView(v) ? Array.from(v as Float32Array) : v))).toBe(before);
}

describe('export refuses what would be a broken file, naming the part', () => {
  it('NaN in a rest pose', async () => {
    const { document } = await cesium();
    const bones = document.skeleton.bones.map((b, i) =>
      i === 3 ? { ...b, rest: { ...b.rest, rotation: [0, NaN, 0, 1] as [number, number, number, number] } } : b,
    );
    const name = document.skeleton.bones[3].name;
    await refused(
      { ...document, skeleton: { bones } },
      'not-finite',
      new RegExp(`^bone "${name}": rest rotation is \\(0, NaN, 0, 1\\)`),
    );
  });

  it('NaN in a key of a clip', async () => {
    const { document } = await cesium();
    const clip = document.clips[0];
    const k = clip.tracks.findIndex((t) => t.path === 'rotation' && t.interpolation === 'LINEAR');
    const track = clip.tracks[k];
    const values = track.values.slice();
    values[4 * 7 + 1] = NaN; // the 8th key
    const tracks = clip.tracks.map((t, i) => (i === k ? { ...t, values } : t));
    await refused(
      { ...document, clips: [{ ...clip, tracks }] },
      'not-finite',
      new RegExp(`^clip "${clip.name}" track ${track.target}\\.${track.path}: value of key 7 is NaN`),
    );
  });

  it('an infinite vertex position', async () => {
    const { document } = await cesium();
    const mesh = document.meshes[0];
    const positions = mesh.primitives[0].positions.slice();
    positions[3 * 10] = Infinity;
    const meshes = [{ ...mesh, primitives: [{ ...mesh.primitives[0], positions }] }];
    await refused(
      { ...document, meshes },
      'not-finite',
      /^mesh "Cesium_Man" primitive 0: position of vertex 10 is Infinity/,
    );
  });

  it('an empty skin', async () => {
    const { document } = await cesium();
    const skins = [{ ...document.skins[0], joints: [], inverseBindMatrices: new Float32Array(0) }];
    await refused({ ...document, skins }, 'empty-skin', /^skin ".*": has no joints/);
  });

  it('two bones of one name', async () => {
    const { document } = await cesium();
    const bones = document.skeleton.bones.map((b, i) =>
      i === 5 ? { ...b, name: document.skeleton.bones[4].name } : b,
    );
    await refused(
      { ...document, skeleton: { bones } },
      'name-clash',
      new RegExp(`^bone "${document.skeleton.bones[4].name}": two bones have this name`),
    );
  });

  it('a preset asked for a naming it does not offer, or an unknown preset', async () => {
    const { document } = await cesium();
    await expect(
      exportGltf(document, null, { format: 'glb', preset: 'unity', presetOptions: { naming: 'unreal' } }),
    ).rejects.toMatchObject({
      code: 'bad-option',
      message: expect.stringContaining('preset "unity": bone naming "unreal"'),
    });
    await expect(exportGltf(document, null, { format: 'glb', preset: 'blender' as PresetId })).rejects.toMatchObject({
      code: 'bad-option',
    });
  });
});

describe('export leaves out what glTF cannot hold, with a warning, and the file validates', () => {
  it('a clip with no keys, and a track with no keys', async () => {
    const { document, source } = await cesium();
    const clip = document.clips[0];
    const noKeys = { ...clip.tracks[0], times: new Float32Array(0), values: new Float32Array(0) };
    const doc: RigDocument = {
      ...document,
      clips: [
        { ...clip, tracks: [noKeys, ...clip.tracks.slice(1)] },
        { name: 'Empty', duration: 0, tracks: [] },
      ],
    };
    for (const preset of ['gltf', 'godot'] as PresetId[]) {
      const result = await exportGltf(doc, source, { format: 'glb', preset });
      if (result.format !== 'glb') throw new Error('glb');
      expect(result.warnings).toContain('clip "Empty" has no keys (glTF needs at least one channel); left out');
      expect(result.warnings).toContain(
        `clip "${clip.name}" track ${noKeys.target}.${noKeys.path} has no keys; left out`,
      );
      expect((await validateWithKhronos(result.glb)).errors, preset).toBe(0);
      const back = await importGltf(result.glb);
      expect(back.document.clips.map((c) => c.name)).toEqual([clip.name]);
      expect(back.document.clips[0].tracks.length).toBe(clip.tracks.length - 1);
    }
  });

  it('a bone that already holds the engine name of another bone is renumbered, with a warning', async () => {
    // Mixamo's head end bone renamed "head": Unreal's name for the head, which the Mixamo head bone gets.
    const skeleton = buildRig(humanoidJoints(), CONVENTIONS.mixamo, { seed: 2 });
    const doc = edits.renameBone(motionDocument(skeleton, []), 'mixamorig:HeadTop_End', 'head');
    const result = await exportGltf(doc, null, {
      format: 'glb',
      preset: 'unreal',
      presetOptions: { naming: 'unreal' },
    });
    if (result.format !== 'glb') throw new Error('glb');
    expect(result.warnings).toContain('bone "head": "head" is taken by another bone; written as "head.001"');
    const json = JSON.parse(
      new TextDecoder().decode(
        result.glb.subarray(20, 20 + new DataView(result.glb.buffer, result.glb.byteOffset).getUint32(12, true)),
      ),
    );
    const names = json.nodes.map((n: { name: string }) => n.name);
    expect(names[skeleton.bones.findIndex((b) => b.name === 'mixamorig:Head')]).toBe('head');
    expect(names[skeleton.bones.findIndex((b) => b.name === 'mixamorig:HeadTop_End')]).toBe('head.001');
    expect((await validateWithKhronos(result.glb)).errors).toBe(0);
  });
});

describe('rig convert --preset', () => {
  const input = () => sampleFile('CesiumMan').path;
  const run = async (...args: string[]) => {
    const err: string[] = [];
    const out: string[] = [];
    const code = await runRig(['convert', ...args], { out: (t) => out.push(t), err: (t) => err.push(t) });
    return { code, err, out };
  };

  it('writes a file for each preset that validates', { timeout: 60_000 }, async () => {
    for (const preset of ['godot', 'unity', 'unreal']) {
      const out = join(work, `${preset}.glb`);
      const { code } = await run(input(), out, '--preset', preset);
      expect(code).toBe(0);
      expect((await validateWithKhronos(new Uint8Array(readFileSync(out)))).errors).toBe(0);
    }
  });

  it('exits 1 with one line and writes nothing when the export is refused (a VRM without an author)', async () => {
    const out = join(work, 'no-author.glb');
    const { code, err } = await run(input(), out, '--preset', 'vrm');
    expect(code).toBe(1);
    expect(err).toEqual([expect.stringMatching(/^rig convert: VRM meta\.authors: is empty/)]);
    expect(existsSync(out)).toBe(false);
  });

  it('exits 2 for an unknown preset or a naming the preset does not offer', async () => {
    expect((await run(input(), join(work, 'x.glb'), '--preset', 'blender')).code).toBe(2);
    const { code, err } = await run(input(), join(work, 'x.glb'), '--preset', 'godot', '--naming', 'unreal');
    expect(code).toBe(2);
    expect(err[0]).toContain('--naming for --preset godot must be one of keep, godot, mixamo');
  });
});
