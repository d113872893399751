// VRM spring bones (issue 21 §2): chains the user marks (RigDocument.springChains, or `rig convert --spring`)
// are written as VRMC_springBone, and @pixiv/three-vrm, a VRM viewer's loader, reads them back: its spring
// bone manager finds each joint on the bone, swinging toward the next one, with the settings given. The marks
// also travel in extras, so a saved file reopens with them and converts to VRM from the command line.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { edits, type RigDocument } from '@bonework/skeleton';
import { exportGltf, importGltf, validateWithKhronos } from '../src/index';
import { runRig } from '../src/cli/rig';

const work = mkdtempSync(join(tmpdir(), 'bonework-springs-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

const META = { authors: ['A. Student'] };

/** The shipped character with the humanoid template, bound, with a three-bone ponytail and a two-bone tail. */
async function avatar(): Promise<RigDocument> {
  const path = fileURLToPath(new URL('../../../public/models/unrigged-humanoid.glb', import.meta.url));
  const { document } = await importGltf(new Uint8Array(readFileSync(path)));
  const positions = document.meshes[0].primitives[0].positions;
  const min = [Infinity, Infinity, Infinity] as [number, number, number];
  const max = [-Infinity, -Infinity, -Infinity] as [number, number, number];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  let doc = edits.bind(edits.applyTemplate(document, 'humanoid', { min, max }), { method: 'nearest' });
  const bones: [string, string, [number, number, number]][] = [
    ['Hair1', 'Head', [0, 1.75, -0.08]],
    ['Hair2', 'Hair1', [0, 1.65, -0.14]],
    ['Hair3', 'Hair2', [0, 1.55, -0.16]],
    ['Tail1', 'Hips', [0, 0.9, -0.12]],
    ['Tail2', 'Tail1', [0, 0.8, -0.3]],
  ];
  for (const [name, parent, head] of bones) doc = edits.addBone(doc, { name, parent, head });
  return doc;
}

async function loadVrm(glb: Uint8Array) {
  const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
  const { VRMLoaderPlugin } = await import('@pixiv/three-vrm');
  const loader = new GLTFLoader();
  loader.register((parser) => new VRMLoaderPlugin(parser));
  const gltf = await loader.parseAsync(glb.slice().buffer, '');
  return gltf.userData.vrm;
}

/** three-vrm's joints as bone → child and settings, in a form to compare. */
function jointsOf(vrm: any) {
  return [...vrm.springBoneManager.joints].map((joint: any) => ({
    bone: joint.bone.name,
    child: joint.child?.name,
    stiffness: joint.settings.stiffness,
    gravityPower: joint.settings.gravityPower,
    gravityDir: joint.settings.gravityDir.toArray(),
    dragForce: joint.settings.dragForce,
    hitRadius: joint.settings.hitRadius,
  }));
}

describe('VRM spring bones', () => {
  it(
    'marked chains are written as VRMC_springBone and three-vrm finds every joint with its settings',
    {
      timeout: 60_000,
    },
    async () => {
      let doc = await avatar();
      doc = edits.addSpringChain(doc, {
        name: 'Ponytail',
        bones: edits.springChainDown(doc.skeleton, 'Hair1'),
        stiffness: 0.7,
        gravityPower: 0.4,
        gravityDir: [0, -0.6, -0.8],
        dragForce: 0.3,
        hitRadius: 0.03,
      });
      doc = edits.addSpringChain(doc, { name: 'Tail', bones: ['Tail1', 'Tail2'], stiffness: 2 });
      const result = await exportGltf(doc, null, { format: 'glb', preset: 'vrm', presetOptions: { vrm: META } });
      if (result.format !== 'glb') throw new Error('expected a GLB');
      expect((await validateWithKhronos(result.glb)).errors).toBe(0);
      const vrm = await loadVrm(result.glb);
      expect(vrm, 'three-vrm found no VRM').toBeTruthy();
      const ponytail = {
        stiffness: 0.7,
        gravityPower: 0.4,
        gravityDir: [0, -0.6, -0.8],
        dragForce: 0.3,
        hitRadius: 0.03,
      };
      const tail = { stiffness: 2, gravityPower: 0.2, gravityDir: [0, -1, 0], dragForce: 0.5, hitRadius: 0.02 };
      const joints = jointsOf(vrm);
      for (const j of joints) j.gravityDir = j.gravityDir.map((v: number) => Math.round(v * 1e6) / 1e6);
      expect(joints).toEqual([
        { bone: 'Hair1', child: 'Hair2', ...ponytail },
        { bone: 'Hair2', child: 'Hair3', ...ponytail },
        { bone: 'Tail1', child: 'Tail2', ...tail },
      ]);
      // The humanoid is still there around them.
      expect(vrm.humanoid.getRawBoneNode('head')?.name).toBe('Head');
      // Opened again and exported as plain glTF, the file names no VRM extension it does not carry.
      const again = await importGltf(result.glb);
      expect(again.document.springChains).toEqual(doc.springChains);
      const plain = await exportGltf(again.document, again.source, { format: 'glb' });
      if (plain.format !== 'glb') throw new Error('expected a GLB');
      const view = new DataView(plain.glb.buffer, plain.glb.byteOffset);
      const json = JSON.parse(new TextDecoder().decode(plain.glb.subarray(20, 20 + view.getUint32(12, true))));
      expect(json.extensionsUsed ?? []).toEqual([]);
      expect(json.extensions ?? {}).toEqual({});
    },
  );

  it(
    'a saved file keeps its marks, and rig convert --preset vrm writes them; --spring marks more',
    {
      timeout: 60_000,
    },
    async () => {
      let doc = await avatar();
      doc = edits.addSpringChain(doc, { name: 'Ponytail', bones: ['Hair1', 'Hair2', 'Hair3'], dragForce: 0.2 });
      const saved = await exportGltf(doc, null, { format: 'glb' });
      if (saved.format !== 'glb') throw new Error('expected a GLB');
      // Reopened, the marks are the document's.
      expect((await importGltf(saved.glb)).document.springChains).toEqual(doc.springChains);
      const input = join(work, 'avatar.glb');
      writeFileSync(input, saved.glb);
      const out = join(work, 'avatar.vrm.glb');
      const errors: string[] = [];
      const io = { out: () => {}, err: (line: string) => errors.push(line) };
      const args = ['convert', input, out, '--preset', 'vrm', '--vrm-author', 'A. Student'];
      expect(await runRig([...args, '--spring', 'Tail1', '--spring-stiffness', '3'], io), errors.join('\n')).toBe(0);
      const joints = jointsOf(await loadVrm(new Uint8Array(readFileSync(out))));
      expect(joints.map((j) => [j.bone, j.child, j.dragForce, j.stiffness])).toEqual([
        ['Hair1', 'Hair2', 0.2, 1],
        ['Hair2', 'Hair3', 0.2, 1],
        ['Tail1', 'Tail2', 0.5, 3],
      ]);
    },
  );

  it('a chain that cannot be is refused, naming it, and nothing is written', { timeout: 60_000 }, async () => {
    const saved = await exportGltf(await avatar(), null, { format: 'glb' });
    if (saved.format !== 'glb') throw new Error('expected a GLB');
    const input = join(work, 'plain.glb');
    writeFileSync(input, saved.glb);
    const run = async (...extra: string[]) => {
      const errors: string[] = [];
      const out = join(work, `refused-${extra.join('_').replace(/\W+/g, '_')}.glb`);
      const code = await runRig(['convert', input, out, '--preset', 'vrm', '--vrm-author', 'me', ...extra], {
        out: () => {},
        err: (line) => errors.push(line),
      });
      let written = true;
      try {
        readFileSync(out);
      } catch {
        written = false;
      }
      return { code, message: errors.join('\n'), written };
    };
    expect(await run('--spring', 'Nope')).toMatchObject({
      code: 1,
      written: false,
      message: expect.stringContaining('"Nope" is not a bone'),
    });
    expect(await run('--spring', 'Hair1..Tail2')).toMatchObject({
      code: 1,
      written: false,
      message: expect.stringContaining('"Tail2" is not below "Hair1"'),
    });
    expect(await run('--spring', 'Hair1,Hair2')).toMatchObject({
      code: 1,
      written: false,
      message: expect.stringContaining('"Hair2" is already in the spring chain "Hair1"'),
    });
    expect(await run('--spring', 'Hair1', '--spring-drag', '2')).toMatchObject({
      code: 2,
      written: false,
      message: expect.stringContaining('--spring-drag must be a number ≥ 0 and ≤ 1'),
    });
  });
});
