import { mkdtempSync, readFileSync, rmSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { COMMANDS, runRig } from '../src/cli/rig';
import { sampleFile, sampleFiles } from './support/assets';

const BIN = fileURLToPath(new URL('../bin/rig.mjs', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'bonework-cli-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

async function rig(...argv: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const code = await runRig(argv, { out: (t) => out.push(t), err: (t) => err.push(t) });
  return { code, out: out.join('\n'), err: err.join('\n') };
}

const fox = sampleFile('Fox').path;
const truncated = join(work, 'truncated.glb');
writeFileSync(truncated, readFileSync(fox).subarray(0, 5000));

describe('usage', () => {
  it.each(COMMANDS.map((c) => c.name))('%s --help prints its usage and exits 0', async (name) => {
    const { code, out } = await rig(name, '--help');
    expect(code).toBe(0);
    expect(out).toMatch(new RegExp(`^rig ${name} `));
  });

  it('exits 2 on wrong usage, with one line on stderr', async () => {
    for (const argv of [
      [],
      ['fly'],
      ['info'],
      ['info', fox, '--bogus'],
      ['pose', fox, '--time', 'soon'],
      ['convert', fox, 'out.obj'],
      ['pose', fox, '--clip', 'Fly'],
    ]) {
      const { code, err } = await rig(...argv);
      expect(code, argv.join(' ')).toBe(2);
      if (argv.length > 0) expect(err.split('\n')).toHaveLength(1);
    }
  });

  it('rig --help lists every command', async () => {
    const { code, out } = await rig('--help');
    expect(code).toBe(0);
    for (const c of COMMANDS) expect(out).toContain(c.name);
  });
});

describe('info', () => {
  it('prints scenes, nodes, skins, meshes and clips', async () => {
    const { code, out } = await rig('info', fox);
    expect(code).toBe(0);
    expect(out).toContain('nodes: 26');
    expect(out).toMatch(/24 joints, root "_rootJoint"/);
    expect(out).toMatch(/1728 vertices, 4 influences per vertex, 0 morph target/);
    expect(out).toMatch(/"Walk": 0\.708 s, 21 channel\(s\), LINEAR/);
  });

  it('prints JSON with --json, morph targets and interpolations included', async () => {
    const { out } = await rig('info', sampleFile('InterpolationTest').path, '--json');
    const info = JSON.parse(out);
    expect(info.clips.map((c: { interpolations: string[] }) => c.interpolations[0])).toEqual(
      expect.arrayContaining(['STEP', 'LINEAR', 'CUBICSPLINE']),
    );
    const morph = JSON.parse((await rig('info', sampleFile('MorphStressTest').path, '--json')).out);
    expect(morph.meshes[0].morphTargets).toBe(8);
  });

  it('exits 1 with a one-line error naming the part for a broken or missing file', async () => {
    const broken = await rig('info', truncated);
    expect(broken.code).toBe(1);
    expect(broken.err).toMatch(/^rig info: glb/);
    expect(broken.err.split('\n')).toHaveLength(1);
    expect((await rig('info', join(work, 'missing.glb'))).code).toBe(1);
  });
});

describe('validate', () => {
  it('passes a sample with the Khronos summary', async () => {
    const { code, out } = await rig(
      'validate',
      sampleFiles().find((f) => f.model === 'SimpleSkin' && f.variant === 'glTF')!.path,
    );
    expect(code).toBe(0);
    expect(out).toContain('bonework: 0 error(s)');
    expect(out).toMatch(/khronos: 0 error\(s\)/);
  });

  it('exits 1 on a broken file, with both reports', async () => {
    const { code, out } = await rig('validate', truncated);
    expect(code).toBe(1);
    expect(out).toMatch(/bonework error: glb/);
    expect(out).toMatch(/khronos: [1-9]\d* error\(s\)/);
  });
});

describe('convert', () => {
  it('writes .gltf + .bin by the output name, and that file validates', async () => {
    const out = join(work, 'fox', 'fox.gltf');
    const { code } = await rig('convert', fox, out);
    expect(code).toBe(0);
    expect(existsSync(join(work, 'fox', 'fox.bin'))).toBe(true);
    const check = await rig('validate', out);
    expect(check.code, check.out).toBe(0);
  });
});

describe('pose', () => {
  it('prints one entry per skinned node and primitive, sorted, with count × 3 positions', async () => {
    const { code, out } = await rig('pose', sampleFile('BrainStem').path, '--time', '0.5');
    expect(code).toBe(0);
    const report = JSON.parse(out);
    expect(report.time).toBe(0.5);
    expect(report.clip).toBe('animation0');
    expect(report.primitives).toHaveLength(59);
    const keys = report.primitives.map((p: { node: number; primitive: number }) => p.node * 1000 + p.primitive);
    expect(keys).toEqual([...keys].sort((a, b) => a - b));
    for (const p of report.primitives) expect(p.positions).toHaveLength(p.count * 3);
  });

  it('--clip none gives the rest pose, a clip by name or index gives that clip', async () => {
    const rest = JSON.parse((await rig('pose', fox, '--clip', 'none', '--time', '0.3')).out);
    expect(rest.clip).toBeNull();
    const byName = JSON.parse((await rig('pose', fox, '--clip', 'Run', '--time', '0.3')).out);
    const byIndex = JSON.parse((await rig('pose', fox, '--clip', '2', '--time', '0.3')).out);
    expect(byName).toEqual(byIndex);
    expect(byName.clip).toBe('Run');
    expect(byName.primitives[0].positions).not.toEqual(rest.primitives[0].positions);
  });
});

describe('the rig process', () => {
  it('exits 1 with one stderr line and no stack, and prints the stack with --debug', () => {
    const plain = spawnSync(process.execPath, [BIN, 'info', truncated], { encoding: 'utf8' });
    expect(plain.status).toBe(1);
    expect(plain.stderr.trim().split('\n')).toHaveLength(1);
    expect(plain.stderr).not.toMatch(/\n\s+at /);
    const debug = spawnSync(process.execPath, [BIN, 'info', truncated, '--debug'], { encoding: 'utf8' });
    expect(debug.status).toBe(1);
    expect(debug.stderr).toMatch(/\n\s+at /);
    const usage = spawnSync(process.execPath, [BIN, 'nope'], { encoding: 'utf8' });
    expect(usage.status).toBe(2);
  });
});
