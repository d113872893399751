import { describe, expect, it } from 'vitest';
import { KHRLightsPunctual, KHRMaterialsUnlit } from '@gltf-transform/extensions';
import { RigRuntime, pruneWeights, removeBone, renameBone, setRest, type RigDocument } from '@bonework/skeleton';
import { exportGltf, importGltf, validateWithKhronos, type ExportResult, type ImportResult } from '../src/index';
import { importGltfFile } from '../src/node';
import { sampleFiles, sampleFile } from './support/assets';
import { accessor, buildGlb, triangle } from './support/build';
import { expectClose } from './support/compare';

async function validate(result: ExportResult) {
  return validateWithKhronos(result.format === 'glb' ? result.glb : { files: result.files, main: 'model.gltf' });
}

async function reimport(result: ExportResult): Promise<ImportResult> {
  if (result.format === 'glb') return importGltf(result.glb);
  const json = JSON.parse(new TextDecoder().decode(result.files.get('model.gltf')));
  return importGltf({ json, resources: result.files });
}

/** Local TRS and morph weights of every bone, for a clip at a time. */
function sampled(document: RigDocument, clip: number, time: number): number[] {
  const runtime = new RigRuntime(document).evaluate(clip, time);
  const { translations, rotations, scales, morphWeights } = runtime.pose;
  return [...translations, ...rotations, ...scales, ...[...morphWeights.values()].flatMap((w) => [...w])];
}

/** Import → export → import keeps positions, weights, the skeleton and sampled clips. */
function expectSameModel(back: RigDocument, original: RigDocument, weightTolerance: number): void {
  expectClose(back.skeleton, original.skeleton, 1e-6);
  expect(back.skins.map((s) => s.joints)).toEqual(original.skins.map((s) => s.joints));
  expectClose(
    back.skins.map((s) => s.inverseBindMatrices),
    original.skins.map((s) => s.inverseBindMatrices),
    1e-6,
  );
  expect(back.instances).toEqual(original.instances);
  back.meshes.forEach((mesh, m) =>
    mesh.primitives.forEach((p, k) => {
      const o = original.meshes[m].primitives[k];
      expect(p.positions).toEqual(o.positions);
      expect(p.normals).toEqual(o.normals);
      expect(p.morphTargets).toEqual(o.morphTargets);
      expect(p.skin?.joints.length).toBe(o.skin?.joints.length);
      if (p.skin && o.skin) {
        // Joints may be reordered only where weights are zero; compare the weight given to each joint.
        for (let v = 0; v < p.vertexCount; v++) {
          const per = (s: typeof o.skin, out = new Map<number, number>()) => {
            for (let k = 0; k < s.influences; k++) {
              const w = s.weights[v * s.influences + k];
              if (w > 0) out.set(s.joints[v * s.influences + k], (out.get(s.joints[v * s.influences + k]) ?? 0) + w);
            }
            return out;
          };
          const a = per(p.skin);
          for (const [joint, w] of per(o.skin))
            expect(Math.abs((a.get(joint) ?? 0) - w)).toBeLessThanOrEqual(weightTolerance);
        }
      }
    }),
  );
  expect(back.clips.map((c) => [c.name, c.tracks.length])).toEqual(
    original.clips.map((c) => [c.name, c.tracks.length]),
  );
  original.clips.forEach((clip, c) => {
    for (const f of [0, 0.13, 0.5, 0.77, 1])
      expectClose(sampled(back, c, f * clip.duration), sampled(original, c, f * clip.duration), 1e-6);
  });
}

describe.each(sampleFiles().map((f) => [`${f.model} ${f.variant}`, f] as const))('%s', (_, file) => {
  it('converts to GLB and .gltf that validate with 0 errors, and round-trips', async () => {
    const imported = await importGltfFile(file.path);
    for (const format of ['glb', 'gltf'] as const) {
      const result = await exportGltf(imported.document, imported.source, { format });
      const report = await validate(result);
      expect(report.errors, report.messages.join('\n')).toBe(0);
      expect(result.warnings).toEqual([]);
      const back = await reimport(result);
      expectSameModel(back.document, imported.document, 0);
    }
  });

  it('exports without its source (a document built in the editor) to a valid file', async () => {
    const imported = await importGltfFile(file.path);
    const result = await exportGltf(imported.document, null);
    const report = await validate(result);
    expect(report.errors, report.messages.join('\n')).toBe(0);
    // Weights are written as floats: any difference is float rounding of the file's quantized values.
    expectSameModel((await reimport(result)).document, imported.document, 1e-6);
  });
});

describe('edits', () => {
  it('writes renamed, moved and removed bones, new weights, and keeps the rest', async () => {
    const { document, source } = await importGltfFile(sampleFile('CesiumMan').path);
    const joint = document.skins[0].joints[3];
    const renamed = 'spine_edited';
    let skeleton = renameBone(document.skeleton, joint, renamed);
    const bone = skeleton.bones.find((b) => b.name === renamed)!;
    skeleton = setRest(skeleton, renamed, { ...bone.rest, translation: [0.1, 0.2, 0.3] });
    const prim = document.meshes[0].primitives[0];
    const pruned = { ...prim, skin: pruneWeights(prim.skin!, 0.2) };
    const edited: RigDocument = {
      ...document,
      skeleton,
      skins: [{ ...document.skins[0], joints: document.skins[0].joints.map((j) => (j === joint ? renamed : j)) }],
      meshes: [{ ...document.meshes[0], primitives: [pruned] }],
      clips: document.clips.map((clip) => ({
        ...clip,
        tracks: clip.tracks.map((t) => (t.target === joint ? { ...t, target: renamed } : t)),
      })),
    };
    const result = await exportGltf(edited, source);
    const report = await validate(result);
    expect(report.errors, report.messages.join('\n')).toBe(0);
    const back = (await reimport(result)).document;
    const backBone = back.skeleton.bones.find((b) => b.name === renamed)!;
    expect(backBone.rest.translation).toEqual([0.1, 0.2, 0.3]);
    expect(back.skins[0].joints[3]).toBe(renamed);
    expectClose(back.meshes[0].primitives[0].skin!.weights, pruned.skin.weights, 1e-7);
    expect(back.clips[0].tracks.filter((t) => t.target === renamed).length).toBeGreaterThan(0);
    // Untouched: the material and its texture, the UVs, the image bytes.
    expect(back.materials).toEqual(document.materials);
    expect(back.images[0].data).toEqual(document.images[0].data);
    expect(back.meshes[0].primitives[0].uvs).toEqual(prim.uvs);
  });

  it('keeps cameras, extras and extensions it does not model, and reports what an edit removed', async () => {
    const glb = await buildGlb((doc) => {
      const unlit = doc.createExtension(KHRMaterialsUnlit);
      const lights = doc.createExtension(KHRLightsPunctual);
      const material = doc.createMaterial('flat').setExtension('KHR_materials_unlit', unlit.createUnlit());
      const mesh = doc.createMesh('tri').addPrimitive(triangle(doc).setMaterial(material));
      const camera = doc.createCamera('eye').setType('perspective').setYFov(1).setZNear(0.1);
      const lamp = doc
        .createNode('lamp')
        .setExtension('KHR_lights_punctual', lights.createLight('sun').setType('directional'));
      const root = doc.createNode('root').setExtras({ note: 'kept' }).setMesh(mesh);
      const eye = doc.createNode('eye').setCamera(camera).setTranslation([0, 0, 5]);
      root.addChild(eye).addChild(lamp);
      doc.createScene('s').addChild(root);
      accessor(doc, 'SCALAR', new Float32Array([1])); // keeps the buffer non-empty even when unused
    });
    const { document, source } = await importGltf(glb);
    const moved: RigDocument = {
      ...document,
      skeleton: setRest(document.skeleton, 'root', { ...document.skeleton.bones[0].rest, translation: [1, 0, 0] }),
    };
    const kept = await exportGltf(moved, source, { format: 'gltf' });
    expect(kept.warnings).toEqual([]);
    expect((await validate(kept)).errors).toBe(0);
    const json = JSON.parse(
      new TextDecoder().decode((kept as unknown as { files: Map<string, Uint8Array> }).files.get('model.gltf')),
    );
    expect(json.cameras).toHaveLength(1);
    expect(json.nodes.find((n: { name: string }) => n.name === 'root').extras).toEqual({ note: 'kept' });
    expect(json.materials[0].extensions).toHaveProperty('KHR_materials_unlit');
    expect(json.extensionsUsed).toEqual(expect.arrayContaining(['KHR_materials_unlit', 'KHR_lights_punctual']));

    const withoutEye: RigDocument = { ...document, skeleton: removeBone(document.skeleton, 'eye') };
    const dropped = await exportGltf(withoutEye, source);
    expect(dropped.warnings.join()).toMatch(/"eye" was removed with its camera/);
    expect((await validate(dropped)).errors).toBe(0);
  });

  it("keeps the file's own (empty or repeated) node names on export", async () => {
    const glb = await buildGlb((doc) => {
      doc.createScene().addChild(doc.createNode('')).addChild(doc.createNode('twin')).addChild(doc.createNode('twin'));
    });
    const { document, source } = await importGltf(glb);
    expect(document.skeleton.bones.map((b) => b.name)).toEqual(['node0', 'twin', 'twin.1']);
    const back = await importGltf(((await exportGltf(document, source)) as { glb: Uint8Array }).glb);
    expect(back.source.nodeNames).toEqual(['', 'twin', 'twin']);
  });
});
