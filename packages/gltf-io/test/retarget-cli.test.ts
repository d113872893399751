// `rig retarget` through a real process: TARGET kept as it was (meshes, vertex order, skeleton, skins, own
// clips), SOURCE's clips appended retargeted under their names; bad input a clear error with nothing written.
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { importGltfFile } from '../src/node';
import { runRig } from '../src/cli/rig';
import { sampleFile } from './support/assets';
import { writeMixamoMotion } from './support/motion';

const BIN = fileURLToPath(new URL('../bin/rig.mjs', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'bonework-retarget-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

const figure = sampleFile('RiggedFigure').path;
const box = sampleFile('BoxAnimated').path;
const motion = join(work, 'mixamo.glb');
beforeAll(async () => {
  await writeMixamoMotion(motion);
});

async function rigHere(...argv: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const code = await runRig(argv, { out: (t) => out.push(t), err: (t) => err.push(t) });
  return { code, out: out.join('\n'), err: err.join('\n') };
}

function rig(...argv: string[]) {
  const run = spawnSync(process.execPath, [BIN, ...argv], { encoding: 'utf8', timeout: 120_000 });
  return { code: run.status, out: run.stdout, err: run.stderr };
}

describe('rig retarget', { timeout: 240_000 }, () => {
  it("writes TARGET unchanged with SOURCE's clips appended, retargeted, named as in SOURCE", async () => {
    const out = join(work, 'figure-wobble.glb');
    const { code, out: stdout, err } = rig('retarget', motion, figure, out, '--print-map');
    expect(code, err).toBe(0);
    const printed = JSON.parse(stdout.slice(0, stdout.lastIndexOf('}') + 1)) as {
      map: Record<string, string>;
      unmapped: { bone: string; reason: string }[];
    };
    expect(printed.map).toMatchObject({
      torso_joint_1: 'mixamorig:Hips',
      leg_joint_L_1: 'mixamorig:LeftUpLeg',
      leg_joint_R_3: 'mixamorig:RightFoot',
      arm_joint_L_1: 'mixamorig:LeftArm',
      neck_joint_2: 'mixamorig:Head',
    });
    const before = (await importGltfFile(figure)).document;
    const after = (await importGltfFile(out)).document;
    expect(after.clips.map((c) => c.name)).toEqual([...before.clips.map((c) => c.name), 'Wobble']);
    expect(after.clips[0].tracks).toEqual(before.clips[0].tracks);
    // Names, parents and rest as read (`rig convert` alone moves RiggedFigure's decomposed node matrices by ~1e-6).
    expect(after.skeleton.bones.map((b) => [b.name, b.parent])).toEqual(
      before.skeleton.bones.map((b) => [b.name, b.parent]),
    );
    after.skeleton.bones.forEach((bone, i) => {
      const rest = before.skeleton.bones[i].rest;
      for (const key of ['translation', 'rotation', 'scale'] as const)
        bone.rest[key].forEach((v, k) => expect(v).toBeCloseTo(rest[key][k], 5));
    });
    expect(after.skins).toEqual(before.skins);
    expect(after.meshes).toEqual(before.meshes);
    const wobble = after.clips[after.clips.length - 1];
    const targets = new Set(wobble.tracks.map((t) => t.target));
    for (const bone of Object.keys(printed.map)) expect(targets.has(bone), bone).toBe(true);
    expect(wobble.tracks.find((t) => t.path === 'translation')?.target).toBe('torso_joint_1');
    expect(wobble.duration).toBeCloseTo(1, 5);
  });

  it('--clip picks one clip, --in-place keeps the hips over their rest place', async () => {
    const out = join(work, 'in-place.glb');
    const { code, err } = await rigHere('retarget', motion, figure, out, '--clip', 'Wobble', '--in-place');
    expect(code, err).toBe(0);
    const clip = (await importGltfFile(out)).document.clips.at(-1)!;
    const hips = clip.tracks.find((t) => t.path === 'translation')!;
    const first = hips.values.slice(0, 3);
    for (let k = 0; k < hips.times.length; k++) {
      expect(hips.values[3 * k]).toBeCloseTo(first[0], 5);
      expect(hips.values[3 * k + 2]).toBeCloseTo(first[2], 5);
    }
  });

  it('takes a BVH source: its clip named after the file, the hips moving as the capture does', async () => {
    const bvh = fileURLToPath(new URL('./fixtures/bvh/walk_zxy_30fps_cm.bvh', import.meta.url));
    const out = join(work, 'figure-bvh.glb');
    const { code, err } = await rigHere('retarget', bvh, figure, out, '--print-map');
    expect(code, err).toBe(0);
    const clip = (await importGltfFile(out)).document.clips.at(-1)!;
    expect(clip.name).toBe('walk_zxy_30fps_cm');
    expect(clip.duration).toBeCloseTo(1, 3);
    const hips = clip.tracks.find((t) => t.path === 'translation')!;
    expect(hips.target).toBe('torso_joint_1');
    expect(hips.times).toHaveLength(31);
    const broken = join(work, 'broken.bvh');
    writeFileSync(broken, 'HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 9999 Xposition\n');
    const refused = await rigHere('retarget', broken, figure, join(work, 'never.glb'));
    expect(refused.code).toBe(1);
    expect(refused.err).toMatch(/BVH joint "Hips": CHANNELS 9999/);
    expect(existsSync(join(work, 'never.glb'))).toBe(false);
  });

  it('takes an FBX source (Mixamo names) with a map saved as JSON, and refuses a broken FBX', async () => {
    const fbx = fileURLToPath(new URL('./fixtures/fbx/mixamo_walk.fbx', import.meta.url));
    const printed = await rigHere('retarget', fbx, figure, join(work, 'figure-fbx.glb'), '--print-map');
    expect(printed.code, printed.err).toBe(0);
    const auto = (JSON.parse(printed.out.slice(0, printed.out.lastIndexOf('}') + 1)) as { map: Record<string, string> })
      .map;
    expect(Object.values(auto)).toContain('mixamorig:Hips');
    // The map as the editor saves it (target → source), one pair left out.
    const map = join(work, 'fbx-map.json');
    const edited = { ...auto };
    delete edited[Object.keys(edited).find((t) => auto[t] === 'mixamorig:LeftHand')!];
    writeFileSync(map, JSON.stringify(edited, null, 2));
    const out = join(work, 'figure-fbx-map.glb');
    const given = await rigHere('retarget', fbx, figure, out, '--map', map);
    expect(given.code, given.err).toBe(0);
    expect(given.err).toMatch(new RegExp(`${Object.keys(edited).length} bones mapped`));
    expect((await importGltfFile(out)).document.clips.at(-1)!.name).toMatch(/walk/);
    const broken = join(work, 'broken.fbx');
    writeFileSync(broken, 'Kaydara FBX Binary  \0\x1a\0');
    const refused = await rigHere('retarget', broken, figure, join(work, 'never.glb'));
    expect(refused.code).toBe(1);
    expect(refused.err).toMatch(/FBX header/);
    expect(existsSync(join(work, 'never.glb'))).toBe(false);
  });

  it('refuses a target without a skeleton in a real process: exit 1, one line, nothing written', () => {
    const out = join(work, 'never.glb');
    const { code, err } = rig('retarget', motion, box, out);
    expect(code).toBe(1);
    expect(err.trim()).toMatch(/^rig retarget: TARGET BoxAnimated.glb has no skeleton.*nothing written$/);
    expect(existsSync(out)).toBe(false);
  });

  it('refuses bad input with one clear line and writes nothing', async () => {
    const badMap = join(work, 'bad-map.json');
    writeFileSync(badMap, JSON.stringify({ torso_joint_1: 'Pelvis' }));
    const cases: [string[], number, RegExp][] = [
      [[motion, box], 1, /TARGET BoxAnimated.glb has no skeleton/],
      [[box, figure], 1, /no bone of TARGET could be mapped/],
      [[motion, figure, '--map', badMap], 1, /source has no bone "Pelvis"/],
      [[motion, figure, '--map', join(work, 'missing.json')], 1, /--map .*missing.json/],
      [[motion, figure, '--clip', 'Dance'], 2, /SOURCE has no clip "Dance"/],
      [[join(work, 'nothing.glb'), figure], 1, /cannot read/],
    ];
    for (const [[source, target, ...rest], exit, message] of cases) {
      const out = join(work, 'never.glb');
      const { code, err } = await rigHere('retarget', source, target, out, ...rest);
      expect(code, err).toBe(exit);
      expect(err.trim().split('\n')).toHaveLength(1);
      expect(err).toMatch(message);
      expect(existsSync(out)).toBe(false);
    }
  });
});
