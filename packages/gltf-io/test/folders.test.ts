// The `rig` commands stay inside the folders they are given: they read only files inside the input's folder
// (no `../`, `%2e%2e/`, or symlink out of it), write only the output and files named after it inside the
// output's folder, never over a file that is not their own output. The editor's lookup names only chosen files.
import { spawn, spawnSync } from 'node:child_process';
import {
  existsSync,
  lstatSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  readdirSync,
  rmSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { runRig } from '../src/cli/rig';
import { writeExport } from '../src/node';
import { GltfError, importGltf } from '../src/index';
import { lookupResource } from '../src/resources';

const BIN = fileURLToPath(new URL('../bin/rig.mjs', import.meta.url));
const root = mkdtempSync(join(tmpdir(), 'bonework-folders-'));
afterAll(() => rmSync(root, { recursive: true, force: true }));

let cases = 0;
/** A fresh folder under the temp root. */
function folder(): string {
  const dir = join(root, `case${cases++}`);
  mkdirSync(dir, { recursive: true });
  return dir;
}

/** The triangle's three positions, as the 36 bytes a buffer holds. */
const TRIANGLE = new Uint8Array(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer);
/** A 1×1 PNG. */
const PNG = Uint8Array.from(
  Buffer.from(
    'iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==',
    'base64',
  ),
);

/** A file that must keep its bytes: the triangle first (so that it reads as a buffer), then a marker. */
function victim(path: string, size = 2500): Uint8Array {
  const bytes = new Uint8Array(size).fill(0x41);
  bytes.set(TRIANGLE);
  bytes.set(new TextEncoder().encode('SECRET-MARKER'), 100);
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, bytes);
  return bytes;
}

/** A .gltf with one triangle whose buffer (and optionally a texture image) is the file at the URI given. */
function model(path: string, bufferUri: string, imageUri?: string): string {
  const json: Record<string, unknown> = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ name: 'tri', mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, ...(imageUri ? { material: 0 } : {}) }] }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
    bufferViews: [{ buffer: 0, byteLength: 36 }],
    buffers: [{ uri: bufferUri, byteLength: 36 }],
  };
  if (imageUri) {
    json.images = [{ uri: imageUri, mimeType: 'image/png' }];
    json.textures = [{ source: 0 }];
    json.materials = [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }];
  }
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, JSON.stringify(json));
  return path;
}

async function rig(...argv: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const code = await runRig(argv, { out: (t) => out.push(t), err: (t) => err.push(t) });
  return { code, out: out.join('\n'), err: err.join('\n') };
}

/** The rig bin in a process group of its own, killed (with the tsx process it starts) after `deadline` ms. */
function rigProcess(argv: string[], deadline: number) {
  return new Promise<{ code: number | null; signal: string | null; stderr: string }>((done) => {
    const child = spawn(process.execPath, [BIN, ...argv], { stdio: ['ignore', 'ignore', 'pipe'], detached: true });
    const timer = setTimeout(() => process.kill(-child.pid!, 'SIGKILL'), deadline);
    let stderr = '';
    child.stderr.on('data', (chunk) => (stderr += chunk));
    child.on('close', (code, signal) => {
      clearTimeout(timer);
      done({ code, signal, stderr });
    });
  });
}

/** The bytes of every file under a folder, by path (to show that nothing was written there). */
function snapshot(dir: string): Map<string, string> {
  const files = new Map<string, string>();
  const walk = (d: string) => {
    for (const entry of readdirSync(d, { withFileTypes: true })) {
      const path = join(d, entry.name);
      if (entry.isDirectory()) walk(path);
      else files.set(path, entry.isSymbolicLink() ? `-> link` : readFileSync(path).toString('base64'));
    }
  };
  walk(dir);
  return files;
}

describe('rig convert writes only inside the output folder', () => {
  it('does not truncate a file outside that a climbing buffer URI names (the review case)', async () => {
    const dir = folder();
    const outside = victim(join(dir, 'victim.txt'));
    const input = model(join(dir, 'a', 'in', 'model.gltf'), '../../victim.txt');
    const out = join(dir, 'a', 'out', 'out.gltf');
    const { code, err } = await rig('convert', input, out);
    expect(code).toBe(1);
    expect(err).toContain('../../victim.txt');
    expect(err.split('\n')).toHaveLength(1);
    expect(readFileSync(join(dir, 'victim.txt'))).toEqual(Buffer.from(outside));
    expect(existsSync(out)).toBe(false);
  });

  it('names the files it writes after OUT, inside its folder, whatever the input called them', async () => {
    const dir = folder();
    mkdirSync(join(dir, 'in', 'sub', 'deeper'), { recursive: true });
    writeFileSync(join(dir, 'in', 'sub', 'data.bin'), TRIANGLE);
    writeFileSync(join(dir, 'in', 'sub', 'skin.png'), PNG);
    // Both stay inside the input's folder (so they are read), but name subfolders the output does not have.
    const input = model(join(dir, 'in', 'model.gltf'), 'sub/deeper/../data.bin', 'sub/skin.png');
    const out = join(dir, 'out', 'rigged.gltf');
    const { code, out: stdout, err } = await rig('convert', input, out);
    expect(code, err).toBe(0);
    expect(readdirSync(join(dir, 'out')).sort()).toEqual(['rigged.bin', 'rigged.gltf', 'rigged_img0.png']);
    expect(readdirSync(dir).sort()).toEqual(['in', 'out']);
    const json = JSON.parse(readFileSync(out, 'utf8'));
    expect(json.buffers[0].uri).toBe('rigged.bin');
    expect(json.images[0].uri).toBe('rigged_img0.png');
    expect(readFileSync(join(dir, 'out', 'rigged_img0.png'))).toEqual(Buffer.from(PNG));
    expect(stdout).toContain('rigged.gltf');
    // and the output opens again, with the same triangle
    const back = await rig('info', out, '--json');
    expect(back.code, back.err).toBe(0);
    expect(JSON.parse(back.out).meshes[0].vertices).toBe(3);
  });

  it('replaces a symlink among its output files instead of writing through it', async () => {
    const dir = folder();
    const outside = victim(join(dir, 'elsewhere', 'victim.bin'));
    writeFileSync(join(dir, 'in.bin'), TRIANGLE);
    const input = model(join(dir, 'in.gltf'), 'in.bin');
    mkdirSync(join(dir, 'out'));
    symlinkSync(join(dir, 'elsewhere', 'victim.bin'), join(dir, 'out', 'out.bin'));
    const { code, err } = await rig('convert', input, join(dir, 'out', 'out.gltf'));
    expect(code, err).toBe(0);
    expect(readFileSync(join(dir, 'elsewhere', 'victim.bin'))).toEqual(Buffer.from(outside));
    expect(lstatSync(join(dir, 'out', 'out.bin')).isSymbolicLink()).toBe(false);
    expect(readFileSync(join(dir, 'out', 'out.bin'))).toEqual(Buffer.from(TRIANGLE));
  });

  it('refuses to overwrite a file the input reads', async () => {
    const dir = folder();
    writeFileSync(join(dir, 'b.bin'), TRIANGLE);
    const input = model(join(dir, 'a.gltf'), 'b.bin');
    const before = snapshot(dir);
    // b.gltf would be written with b.bin beside it: the buffer a.gltf reads.
    const { code, err } = await rig('convert', input, join(dir, 'b.gltf'));
    expect(code).toBe(1);
    expect(err).toMatch(/b\.bin/);
    expect(snapshot(dir)).toEqual(before);
  });

  it('writes the JSON, not a buffer, when a source buffer is named like the output', async () => {
    const dir = folder();
    mkdirSync(join(dir, 'in'));
    writeFileSync(join(dir, 'in', 'out.gltf'), TRIANGLE);
    const input = model(join(dir, 'in', 'model.gltf'), 'out.gltf');
    const out = join(dir, 'out', 'out.gltf');
    const { code, err } = await rig('convert', input, out);
    expect(code, err).toBe(0);
    const json = JSON.parse(readFileSync(out, 'utf8'));
    expect(json.buffers[0].uri).toBe('out.bin');
    expect(readFileSync(join(dir, 'out', 'out.bin'))).toEqual(Buffer.from(TRIANGLE));
  });

  it('checks what it is asked to write before writing it, and refuses names that leave the folder', async () => {
    const dir = folder();
    const outside = victim(join(dir, 'victim.txt'));
    const gltf = (uri: string) =>
      new TextEncoder().encode(JSON.stringify({ asset: { version: '2.0' }, buffers: [{ uri, byteLength: 4 }] }));
    const escaping = {
      format: 'gltf' as const,
      files: new Map([
        ['x.gltf', gltf('../victim.txt')],
        ['../victim.txt', new Uint8Array(4)],
      ]),
      warnings: [],
    };
    await expect(writeExport(escaping, join(dir, 'out', 'x.gltf'))).rejects.toThrow(/\.\.\/victim\.txt/);
    expect(readFileSync(join(dir, 'victim.txt'))).toEqual(Buffer.from(outside));
    expect(existsSync(join(dir, 'out'))).toBe(false);
    // A .gltf naming a file the export does not hold would be broken on disk: refused, nothing written.
    const unnamed = { format: 'gltf' as const, files: new Map([['x.gltf', gltf('x.bin')]]), warnings: [] };
    await expect(writeExport(unnamed, join(dir, 'out', 'x.gltf'))).rejects.toThrow(/x\.bin/);
    expect(existsSync(join(dir, 'out', 'x.gltf'))).toBe(false);
  });
});

describe('every command reads only inside the input folder', () => {
  /** A folder with secret.bin beside (outside) the input folder `in`. */
  function besideSecret() {
    const dir = folder();
    victim(join(dir, 'secret.bin'));
    mkdirSync(join(dir, 'in'));
    return dir;
  }

  const escapes: [string, (dir: string) => string][] = [
    ['../', (dir) => model(join(dir, 'in', 'model.gltf'), '../secret.bin')],
    ['%2e%2e/', (dir) => model(join(dir, 'in', 'model.gltf'), '%2e%2e/secret.bin')],
    ['..%2f', (dir) => model(join(dir, 'in', 'model.gltf'), '..%2Fsecret.bin')],
    ['a backslash', (dir) => model(join(dir, 'in', 'model.gltf'), '..\\secret.bin')],
    [
      'a symlinked file',
      (dir) => {
        symlinkSync(join(dir, 'secret.bin'), join(dir, 'in', 'link.bin'));
        return model(join(dir, 'in', 'model.gltf'), 'link.bin');
      },
    ],
    [
      'a symlinked folder',
      (dir) => {
        symlinkSync(dir, join(dir, 'in', 'up'));
        return model(join(dir, 'in', 'model.gltf'), 'up/secret.bin');
      },
    ],
    [
      'an image',
      (dir) => {
        writeFileSync(join(dir, 'in', 'data.bin'), TRIANGLE);
        return model(join(dir, 'in', 'model.gltf'), 'data.bin', '../secret.bin');
      },
    ],
  ];

  it.each(escapes)('rig convert refuses %s out of the folder, naming the URI, and embeds nothing', async (_, make) => {
    const dir = besideSecret();
    const input = make(dir);
    const uri = JSON.parse(readFileSync(input, 'utf8'))[_ === 'an image' ? 'images' : 'buffers'][0].uri;
    const out = join(dir, 'in', 'out.glb');
    const { code, err } = await rig('convert', input, out);
    expect(code).toBe(1);
    expect(err.split('\n')).toHaveLength(1);
    expect(err).toContain(uri);
    expect(err).toMatch(/outside/);
    expect(existsSync(out)).toBe(false);
  });

  it.each([
    ['info', (input: string) => ['info', input]],
    ['pose', (input: string) => ['pose', input]],
    ['autoweights', (input: string, dir: string) => ['autoweights', input, join(dir, 'in', 'w.glb')]],
  ])('rig %s refuses a URI out of the folder with one line and prints none of its bytes', async (_, argv) => {
    const dir = besideSecret();
    const input = model(join(dir, 'in', 'model.gltf'), '%2e%2e/secret.bin');
    const { code, out, err } = await rig(...argv(input, dir));
    expect(code).toBe(1);
    expect(err.split('\n')).toHaveLength(1);
    expect(err).toContain('%2e%2e/secret.bin');
    expect(out + err).not.toMatch(/SECRET|41 41/);
    expect(readdirSync(join(dir, 'in'))).toEqual(['model.gltf']);
  });

  it('rig validate reports the refusal as an error and gives nothing outside to the Khronos validator', async () => {
    const dir = besideSecret();
    const input = model(join(dir, 'in', 'model.gltf'), '../secret.bin');
    const { code, out, err } = await rig('validate', input);
    expect(code).toBe(1);
    expect(out + err).toMatch(/\.\.\/secret\.bin.*outside/);
    expect(out + err).not.toMatch(/khronos: 0 error/);
  });

  it('still reads files in subfolders, and symlinks that stay inside', async () => {
    const dir = besideSecret();
    mkdirSync(join(dir, 'in', 'data'));
    writeFileSync(join(dir, 'in', 'data', 'tri.bin'), TRIANGLE);
    symlinkSync(join(dir, 'in', 'data', 'tri.bin'), join(dir, 'in', 'alias.bin'));
    for (const uri of ['data/tri.bin', './data/../data/tri.bin', 'data%2Ftri.bin', 'alias.bin']) {
      const { code, err } = await rig('info', model(join(dir, 'in', 'model.gltf'), uri));
      expect(code, `${uri}: ${err}`).toBe(0);
    }
  });

  it('does not hang on a named pipe inside the folder: only regular files are read', async () => {
    const dir = folder();
    expect(spawnSync('mkfifo', [join(dir, 'pipe.bin')]).status).toBe(0);
    const { code, err } = await rig('info', model(join(dir, 'model.gltf'), 'pipe.bin'));
    expect(code).toBe(1);
    expect(err).toMatch(/buffers\[0\].*pipe\.bin.*missing/);
  }, 20_000);

  it('does not hang on a named pipe given as a file: the model, a BVH, an FBX, a bone map or markers', async () => {
    const dir = folder();
    for (const name of ['pipe.glb', 'pipe.bvh', 'pipe.fbx', 'pipe.json']) {
      expect(spawnSync('mkfifo', [join(dir, name)]).status).toBe(0);
    }
    const target = model(join(dir, 'model.gltf'), 'data.bin');
    writeFileSync(join(dir, 'data.bin'), TRIANGLE);
    const out = join(dir, 'out.glb');
    const runs = [
      ['info', join(dir, 'pipe.glb')],
      ['retarget', join(dir, 'pipe.bvh'), target, out],
      ['retarget', join(dir, 'pipe.fbx'), target, out],
      ['retarget', target, target, out, '--map', join(dir, 'pipe.json')],
      ['autorig', target, out, '--markers', join(dir, 'pipe.json')],
    ];
    // Each in its own process with a deadline: a read blocked on a pipe would otherwise hang the test runner.
    const results = await Promise.all(runs.map((argv) => rigProcess(argv, 30_000)));
    results.forEach((run, i) => {
      expect(run.signal, runs[i].join(' ')).toBeNull();
      expect(run.code, runs[i].join(' ')).toBe(1);
    });
    expect(results[0].stderr).toMatch(/pipe\.glb: not a regular file/);
    expect(results[1].stderr).toMatch(/pipe\.bvh: not a regular file/);
    expect(results[2].stderr).toMatch(/pipe\.fbx: not a regular file/);
    expect(existsSync(out)).toBe(false);
  }, 60_000);

  it('keeps refusing absolute paths, file: and network URIs', async () => {
    const dir = besideSecret();
    for (const uri of [join(dir, 'secret.bin'), `file://${join(dir, 'secret.bin')}`, 'https://example.com/a.bin']) {
      const { code, err } = await rig('info', model(join(dir, 'in', 'model.gltf'), uri));
      expect(code, uri).toBe(1);
      expect(err).toContain(uri);
    }
  });

  it('never prints the bytes of a texture that is not the image it claims to be', async () => {
    const dir = folder();
    writeFileSync(join(dir, 'data.bin'), TRIANGLE);
    writeFileSync(join(dir, 'skin.png'), 'PASSWORD=hunter2');
    const { code, err } = await rig('info', model(join(dir, 'model.gltf'), 'data.bin', 'skin.png'));
    expect(code).toBe(0);
    expect(err + '').toBe('');
    const info = await rig('info', model(join(dir, 'model.gltf'), 'data.bin', 'skin.png'), '--json');
    const warnings: string[] = JSON.parse(info.out).warnings;
    expect(warnings.join('\n')).toMatch(/images\[0\].*not a PNG image/);
    expect(warnings.join('\n')).not.toMatch(/50 41 53 53|PASS/i);
  });

  it('the rig process exits 1 for a URI out of the folder, and the file outside keeps its bytes', () => {
    const dir = besideSecret();
    const secret = readFileSync(join(dir, 'secret.bin'));
    const input = model(join(dir, 'in', 'model.gltf'), '../secret.bin');
    const run = spawnSync(process.execPath, [BIN, 'convert', input, join(dir, 'out', 'model.gltf')], {
      encoding: 'utf8',
    });
    expect(run.status).toBe(1);
    expect(run.stderr.trim().split('\n')).toHaveLength(1);
    expect(run.stderr).toContain('../secret.bin');
    expect(readFileSync(join(dir, 'secret.bin'))).toEqual(secret);
    expect(existsSync(join(dir, 'out'))).toBe(false);
  });
});

describe("the editor's multi-file open: a URI names only one of the files the user chose", () => {
  const chosen = new Map([
    ['data.bin', TRIANGLE],
    ['skin.png', PNG],
  ]);
  const json = (bufferUri: string, imageUri?: string) =>
    readFileSync(model(join(folder(), 'm.gltf'), bufferUri, imageUri), 'utf8');

  it('refuses a buffer or image URI that climbs out of the folder, even when a chosen file has its name', async () => {
    for (const [buffer, image] of [
      ['../data.bin', undefined],
      ['%2e%2e/data.bin', undefined],
      ['sub/../../data.bin', undefined],
      ['data.bin', '../skin.png'],
    ]) {
      const error = await importGltf({ json: json(buffer!, image), resources: chosen }).catch((e) => e);
      expect(error, `${buffer} ${image}`).toBeInstanceOf(GltfError);
      expect(error.message).toMatch(image ? /^images\[0\]\.uri: / : /^buffers\[0\]\.uri: /);
      expect(error.message).toContain(image ?? buffer);
      expect(error.message).toMatch(/outside/);
    }
  });

  it('looks a URI up only by the path it resolves to inside the folder', async () => {
    // a key that is itself a path out of the folder is never a chosen file
    const hostile = new Map([['../data.bin', TRIANGLE]]);
    expect(lookupResource(hostile, '../data.bin')).toBeUndefined();
    expect(lookupResource(chosen, 'sub/../data.bin')).toBe(TRIANGLE);
    expect(lookupResource(chosen, './data.bin')).toBe(TRIANGLE);
    expect(lookupResource(chosen, '../data.bin')).toBeUndefined();
    const { document } = await importGltf({ json: json('sub/../data.bin', 'skin.png'), resources: chosen });
    expect(document.meshes[0].primitives[0].vertexCount).toBe(3);
  });
});
