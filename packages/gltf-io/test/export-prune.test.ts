// Issue 13 §4: what the editor deleted leaves nothing behind in the export: a deleted clip's samplers and
// accessors go, the clips that were not touched are written back exactly as they were, wherever they now stand.
import { describe, expect, it } from 'vitest';
import { RigRuntime, removeBone, type RigDocument } from '@bonework/skeleton';
import { exportGltf, importGltf, validateWithKhronos } from '../src/index';
import { importGltfFile } from '../src/node';
import { readJson, sampleFile } from './support/assets';

function glbJson(glb: Uint8Array): { [key: string]: any } {
  const length = new DataView(glb.buffer, glb.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + length)));
}

/** The accessors a glTF JSON references (meshes, skins, animation samplers), by index. */
function referencedAccessors(json: { [key: string]: any }, animations = json.animations ?? []): Set<number> {
  const used = new Set<number>();
  for (const mesh of json.meshes ?? [])
    for (const p of mesh.primitives) {
      if (p.indices !== undefined) used.add(p.indices);
      for (const a of Object.values(p.attributes)) used.add(a as number);
      for (const t of p.targets ?? []) for (const a of Object.values(t)) used.add(a as number);
    }
  for (const skin of json.skins ?? []) if (skin.inverseBindMatrices !== undefined) used.add(skin.inverseBindMatrices);
  for (const animation of animations)
    for (const sampler of animation.samplers) used.add(sampler.input).add(sampler.output);
  return used;
}

function sampledPose(document: RigDocument, clip: number, time: number): number[] {
  const { translations, rotations, scales } = new RigRuntime(document).evaluate(clip, time).pose;
  return [...translations, ...rotations, ...scales];
}

describe('a deleted clip', () => {
  it('takes its samplers and accessors with it; the other clips stay exactly as they were', async () => {
    const path = sampleFile('Fox').path;
    const original = readJson(path);
    const { document, source } = await importGltfFile(path);
    expect(document.clips.map((c) => c.name)).toEqual(['Survey', 'Walk', 'Run']);
    const edited: RigDocument = { ...document, clips: [document.clips[0], document.clips[2]] };

    const result = await exportGltf(edited, source, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    const json = glbJson(result.glb);

    // Nothing unused is left: every accessor is referenced, and there are as many as the file minus Walk's own.
    const kept = referencedAccessors(original, [original.animations[0], original.animations[2]]);
    expect(json.accessors.length).toBe(kept.size);
    expect(referencedAccessors(json).size).toBe(json.accessors.length);
    const report = await validateWithKhronos(result.glb);
    expect(report.errors, report.messages.join('\n')).toBe(0);
    expect(report.messages.filter((m) => /UNUSED_OBJECT at \/accessors/.test(m))).toEqual([]);

    // Survey and Run are the file's animations, untouched: the same channels and key counts as in the file.
    expect(json.animations.map((a: { name: string }) => a.name)).toEqual(['Survey', 'Run']);
    const shape = (a: any, accessors: any[]) =>
      a.channels.map((c: any) => [c.target.path, accessors[a.samplers[c.sampler].input].count]);
    expect(shape(json.animations[1], json.accessors)).toEqual(shape(original.animations[2], original.accessors));

    const back = (await importGltf(result.glb)).document;
    expect(back.clips.map((c) => c.name)).toEqual(['Survey', 'Run']);
    for (const [b, o] of [
      [0, 0],
      [1, 2],
    ] as const) {
      const t = document.clips[o].duration * 0.37;
      const got = sampledPose(back, b, t);
      const want = sampledPose(document, o, t);
      got.forEach((x, i) => expect(Math.abs(x - want[i])).toBeLessThan(1e-6));
    }
  });

  it('the last clip of CesiumMan deleted: no animation and no animation accessor is left', async () => {
    const path = sampleFile('CesiumMan').path;
    const original = readJson(path);
    const { document, source } = await importGltfFile(path);
    const result = await exportGltf({ ...document, clips: [] }, source, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    const json = glbJson(result.glb);
    expect(json.animations ?? []).toEqual([]);
    expect(json.accessors.length).toBe(referencedAccessors(original, []).size);
  });
});

describe('a removed bone', () => {
  it('drops its channels and their accessors', async () => {
    const path = sampleFile('RiggedSimple').path;
    const { document, source } = await importGltfFile(path);
    // Bone.001 is animated; removing it (and its joint) leaves its channels with no node.
    const bone = 'Bone.001';
    const skin = document.skins[0];
    const j = skin.joints.indexOf(bone);
    const edited: RigDocument = {
      ...document,
      skeleton: removeBone(document.skeleton, bone),
      skins: [
        {
          ...skin,
          joints: skin.joints.filter((n) => n !== bone),
          inverseBindMatrices: new Float32Array([
            ...skin.inverseBindMatrices.subarray(0, 16 * j),
            ...skin.inverseBindMatrices.subarray(16 * (j + 1)),
          ]),
        },
      ],
      meshes: document.meshes.map((mesh) => ({
        ...mesh,
        primitives: mesh.primitives.map((p) => {
          const w = p.skin!;
          const joints = w.joints.map((x) => (x === j ? 0 : x > j ? x - 1 : x));
          return { ...p, skin: { ...w, joints } };
        }),
      })),
      // The clip is not touched: its channels on the removed bone are dropped by export.
    };
    const result = await exportGltf(edited, source, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    expect(result.warnings.some((w) => /channel lost its node; dropped/.test(w))).toBe(true);
    const json = glbJson(result.glb);
    expect(referencedAccessors(json).size).toBe(json.accessors.length);
  });
});

describe('clips in a new order', () => {
  it('a clip duplicated in the middle of the list is exported in its place; the others keep their data', async () => {
    const { document, source } = await importGltfFile(sampleFile('Fox').path);
    const [survey, walk, run] = document.clips;
    const copy = { ...survey, name: 'Survey.001' };
    const edited: RigDocument = { ...document, clips: [survey, copy, walk, run] };
    const result = await exportGltf(edited, source, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    expect((await validateWithKhronos(result.glb)).errors).toBe(0);
    const back = (await importGltf(result.glb)).document;
    expect(back.clips.map((c) => c.name)).toEqual(['Survey', 'Survey.001', 'Walk', 'Run']);
    back.clips.forEach((clip, c) => {
      const t = clip.duration * 0.61;
      const got = sampledPose(back, c, t);
      const want = sampledPose(edited, c, t);
      got.forEach((x, i) => expect(Math.abs(x - want[i])).toBeLessThan(1e-6));
    });
  });
});
