import { describe, expect, it } from 'vitest';
import { importGltf, openGltf, GltfError, exportGltf } from '../src/index';
import { importGltfFile, readGltfInput } from '../src/node';
import { sampleFiles, sampleFile, readJson } from './support/assets';
import { accessor, buildGlb, triangle, Primitive } from './support/build';
import { KHRMeshQuantization } from '@gltf-transform/extensions';
import { expectClose } from './support/compare';
import { checkInput, documentOf } from '../src/read';
import { canReadDirectly, readDirectly } from '../src/import/direct';
import { convertDocument } from '../src/import/convert';

describe('every sample model imports, in every variant', () => {
  it.each(sampleFiles().map((f) => [`${f.model} ${f.variant}`, f] as const))('%s', async (_, file) => {
    const json = readJson(file.path);
    const { document } = await importGltfFile(file.path);
    expect(document.skeleton.bones.length).toBe(json.nodes.length);
    expect(document.skins.length).toBe(json.skins?.length ?? 0);
    expect(document.clips.length).toBe(json.animations?.length ?? 0);
    expect(document.scenes.length).toBe(json.scenes?.length ?? 0);
    // Parents first.
    document.skeleton.bones.forEach((bone, i) => expect(bone.parent).toBeLessThan(i));
    // Vertex counts are the POSITION accessors' counts; skins keep the file's joint order.
    json.meshes.forEach((mesh: any, m: number) =>
      mesh.primitives.forEach((p: any, k: number) =>
        expect(document.meshes[m].primitives[k].vertexCount).toBe(json.accessors[p.attributes.POSITION].count),
      ),
    );
    (json.skins ?? []).forEach((skin: any, s: number) => {
      const names = skin.joints.map((j: number) => json.nodes[j].name);
      if (names.every((n: string) => n && names.indexOf(n) === names.lastIndexOf(n)))
        expect(document.skins[s].joints).toEqual(names);
      expect(document.skins[s].inverseBindMatrices.length).toBe(16 * skin.joints.length);
    });
  });

  it('reads the same model directly as through glTF-Transform, for every sample', async () => {
    for (const file of sampleFiles()) {
      const checked = checkInput(await readGltfInput(file.path));
      expect(canReadDirectly(checked.json), file.path).toBe(true);
      const direct = readDirectly(checked.json, checked.bin, checked.resources, 'm');
      const viaTransform = convertDocument(await documentOf(checked), 'm');
      expect(direct.document, file.path).toEqual(viaTransform.document);
      expect(direct.mapping, file.path).toEqual(viaTransform.mapping);
      expect(direct.warnings, file.path).toEqual(viaTransform.warnings);
    }
  });

  it('gives the same model from .glb, .gltf + .bin and embedded data: URIs', async () => {
    // The sample variants were exported separately and differ in their numbers; so the three inputs here are
    // made from one file: the GLB, its .gltf + .bin, and that .gltf with the files inlined as data: URIs.
    const glb = await readGltfInput(sampleFile('CesiumMan').path);
    const fromGlb = await importGltf(glb);
    const split = await exportGltf(fromGlb.document, fromGlb.source, { format: 'gltf', basename: 'man' });
    const files = (split as { files: ReadonlyMap<string, Uint8Array> }).files;
    expect([...files.keys()].some((name) => name.endsWith('.bin'))).toBe(true);
    const json = JSON.parse(new TextDecoder().decode(files.get('man.gltf')));
    const a = await importGltf({ json, resources: files });
    for (const item of [...json.buffers, ...(json.images ?? [])]) {
      item.uri = `data:application/octet-stream;base64,${Buffer.from(files.get(item.uri)!).toString('base64')}`;
    }
    const b = await importGltf({ json: JSON.stringify(json) });
    // External files and data: URIs give one model.
    expect(b.document).toEqual(a.document);
    // And the GLB's (glTF-Transform writes a scale within 1e-6 of 1 as 1).
    expectClose(a.document.skeleton, fromGlb.document.skeleton, 1e-6);
    expect(a.document.meshes).toEqual(fromGlb.document.meshes);
    expect(a.document.clips).toEqual(fromGlb.document.clips);
    expect(a.document.images[0].data).toEqual(fromGlb.document.images[0].data);
  });
});

describe('mapping', () => {
  it('makes node names unique, deterministically, and keeps parents before children', async () => {
    const glb = await buildGlb((doc) => {
      const child = doc.createNode('a');
      const parent = doc.createNode('');
      const twin = doc.createNode('a');
      const clash = doc.createNode('node1');
      parent.addChild(child);
      doc.createScene().addChild(parent).addChild(twin).addChild(clash);
    });
    const { document } = await importGltf(glb);
    const bones = document.skeleton.bones;
    expect(bones.map((b) => b.name)).toEqual(['node1.1', 'a', 'a.1', 'node1']);
    expect(bones[1].parent).toBe(0);
    const again = await importGltf(glb);
    expect(again.document.skeleton).toEqual(document.skeleton);
  });

  it('reads a skin without inverse bind matrices as identity, with its skeleton root', async () => {
    const glb = await buildGlb((doc) => {
      const root = doc.createNode('root');
      const tip = doc.createNode('tip').setTranslation([0, 1, 0]);
      root.addChild(tip);
      const skin = doc.createSkin('arm').addJoint(tip).addJoint(root).setSkeleton(root);
      const prim = triangle(doc)
        .setAttribute('JOINTS_0', accessor(doc, 'VEC4', new Uint8Array(12)))
        .setAttribute('WEIGHTS_0', accessor(doc, 'VEC4', new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0])));
      const mesh = doc.createNode('mesh').setMesh(doc.createMesh().addPrimitive(prim)).setSkin(skin);
      doc.createScene().addChild(root).addChild(mesh);
    });
    const { document } = await importGltf(glb);
    const skin = document.skins[0];
    expect(skin.joints).toEqual(['tip', 'root']);
    expect(skin.skeletonRoot).toBe('root');
    const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    expect(Array.from(skin.inverseBindMatrices)).toEqual([...identity, ...identity]);
    expect(document.instances).toEqual([{ node: 'mesh', mesh: 0, skin: 0, morphWeights: null }]);
  });

  it('reads 8 influences from JOINTS_0/1 and normalized WEIGHTS_0/1, dequantized', async () => {
    const glb = await buildGlb((doc) => {
      const joints = Array.from({ length: 8 }, (_, i) => doc.createNode(`j${i}`));
      const skin = doc.createSkin();
      joints.forEach((j) => skin.addJoint(j));
      const w0 = new Uint8Array([51, 51, 51, 51, 255, 0, 0, 0, 0, 0, 0, 0]);
      const w1 = new Uint8Array([25, 26, 0, 0, 0, 0, 0, 0, 255, 0, 0, 0]);
      const prim = triangle(doc)
        .setAttribute('JOINTS_0', accessor(doc, 'VEC4', new Uint16Array([0, 1, 2, 3, 4, 0, 0, 0, 0, 0, 0, 0])))
        .setAttribute('WEIGHTS_0', accessor(doc, 'VEC4', w0).setNormalized(true))
        .setAttribute('JOINTS_1', accessor(doc, 'VEC4', new Uint8Array([4, 5, 0, 0, 0, 0, 0, 0, 7, 0, 0, 0])))
        .setAttribute('WEIGHTS_1', accessor(doc, 'VEC4', w1).setNormalized(true));
      const node = doc.createNode('m').setMesh(doc.createMesh().addPrimitive(prim)).setSkin(skin);
      doc.createScene().addChild(node);
      joints.forEach((j) => doc.getRoot().listScenes()[0].addChild(j));
    });
    const { document, source } = await importGltf(glb);
    const skin = document.meshes[0].primitives[0].skin!;
    expect(skin.influences).toBe(8);
    expect(Array.from(skin.joints.subarray(0, 8))).toEqual([0, 1, 2, 3, 4, 5, 0, 0]);
    expect(skin.weights[0]).toBeCloseTo(0.2, 7);
    expect(skin.weights[4]).toBeCloseTo(25 / 255, 7);
    expect(skin.joints[16 + 4]).toBe(7);

    // A limit of 4 keeps the largest, renormalized, and reports it; 8 (or no limit, round-trip.test.ts) keeps all.
    const four = await exportGltf(document, source, { maxInfluences: 4 });
    expect(four.warnings.join()).toMatch(/8 influences limited to 4/);
    const back4 = (await importGltf((four as { glb: Uint8Array }).glb)).document.meshes[0].primitives[0].skin!;
    expect(back4.influences).toBe(4);
    const sum = back4.weights[0] + back4.weights[1] + back4.weights[2] + back4.weights[3];
    expect(sum).toBeCloseTo(1, 6);
    const eight = await exportGltf(document, source, { maxInfluences: 8 });
    expect(eight.warnings).toEqual([]);
    const back8 = (await importGltf((eight as { glb: Uint8Array }).glb)).document.meshes[0].primitives[0].skin!;
    expect(back8).toEqual(skin);
  });

  it('turns strips and fans into triangle lists and reports points and lines', async () => {
    const glb = await buildGlb((doc) => {
      const strip = doc
        .createPrimitive()
        .setMode(Primitive.Mode.TRIANGLE_STRIP)
        .setAttribute('POSITION', accessor(doc, 'VEC3', new Float32Array(12)));
      const fan = doc
        .createPrimitive()
        .setMode(Primitive.Mode.TRIANGLE_FAN)
        .setAttribute('POSITION', accessor(doc, 'VEC3', new Float32Array(12)))
        .setIndices(accessor(doc, 'SCALAR', new Uint16Array([3, 2, 1, 0])));
      const lines = doc
        .createPrimitive()
        .setMode(Primitive.Mode.LINES)
        .setAttribute('POSITION', accessor(doc, 'VEC3', new Float32Array(6)));
      const plain = triangle(doc);
      doc
        .createScene()
        .addChild(
          doc
            .createNode('n')
            .setMesh(doc.createMesh().addPrimitive(strip).addPrimitive(fan).addPrimitive(lines).addPrimitive(plain)),
        );
    });
    const { document, source, warnings } = await importGltf(glb);
    const [strip, fan, plain] = document.meshes[0].primitives;
    expect(Array.from(strip.indices!)).toEqual([0, 1, 2, 1, 3, 2]);
    expect(Array.from(fan.indices!)).toEqual([2, 1, 3, 1, 0, 3]);
    expect(plain.indices).toBeNull();
    expect(source.primitiveOf[0]).toEqual([0, 1, 3]);
    expect(warnings.join()).toMatch(/primitives\[2\]: mode 1/);
    // The lines survive an export (untouched primitives keep their glTF data).
    const out = await exportGltf(document, source);
    const again = await importGltf((out as { glb: Uint8Array }).glb);
    expect(
      (await again.source.gltf())
        .getRoot()
        .listMeshes()[0]
        .listPrimitives()
        .map((p) => p.getMode()),
    ).toEqual([5, 6, 1, 4]);
  });

  it('reads sparse accessors and normalized integer animation outputs', async () => {
    const glb = await buildGlb((doc) => {
      const node = doc.createNode('spin');
      const target = doc
        .createPrimitiveTarget()
        .setAttribute('POSITION', accessor(doc, 'VEC3', new Float32Array([0, 0, 0, 0, 0, 0, 0, 0, 2])).setSparse(true));
      const prim = triangle(doc).addTarget(target);
      node.setMesh(doc.createMesh().addPrimitive(prim).setWeights([0.5]));
      const q = Math.SQRT1_2;
      const output = accessor(
        doc,
        'VEC4',
        new Int16Array([0, 0, 0, 32767, 0, 0, Math.round(q * 32767), Math.round(q * 32767)]),
      ).setNormalized(true);
      const sampler = doc
        .createAnimationSampler()
        .setInput(accessor(doc, 'SCALAR', new Float32Array([0, 1])))
        .setOutput(output)
        .setInterpolation('STEP');
      const channel = doc.createAnimationChannel().setTargetNode(node).setTargetPath('rotation').setSampler(sampler);
      doc.createAnimation('turn').addSampler(sampler).addChannel(channel);
      doc.createScene().addChild(node);
    });
    const json = await (await importGltf(glb)).source.gltf(); // parsed through glTF-Transform: sparse on disk
    expect(
      json
        .getRoot()
        .listAccessors()
        .some((a) => a.getSparse()),
    ).toBe(true);
    const { document } = await importGltf(glb);
    expect(Array.from(document.meshes[0].primitives[0].morphTargets[0].positions!)).toEqual([
      0, 0, 0, 0, 0, 0, 0, 0, 2,
    ]);
    expect(document.meshes[0].morphWeights).toEqual([0.5]);
    const track = document.clips[0].tracks[0];
    expect(track.interpolation).toBe('STEP');
    expect(track.values[3]).toBe(1);
    expect(track.values[7]).toBeCloseTo(Math.SQRT1_2, 4);
    expect(document.clips[0].duration).toBe(1);
  });

  it('reads CUBICSPLINE tracks in the glTF layout (in-tangent, value, out-tangent)', async () => {
    const { document } = await importGltfFile(sampleFile('InterpolationTest').path);
    const cubic = document.clips.find((c) => c.name === 'CubicSpline Translation')!.tracks[0];
    expect(cubic.interpolation).toBe('CUBICSPLINE');
    expect(cubic.values.length).toBe(cubic.times.length * 3 * 3);
  });

  it('reads morph targets with default and node weights', async () => {
    const { document } = await importGltfFile(sampleFile('MorphStressTest').path);
    expect(document.meshes[0].primitives[0].morphTargets.length).toBe(8);
    expect(document.meshes[0].morphWeights.length).toBe(8);
    const simple = await importGltfFile(sampleFile('SimpleMorph').path);
    expect(simple.document.meshes[0].morphWeights).toEqual([0.5, 0.5]);
    expect(simple.document.meshes[0].primitives[0].morphTargets[0].positions!.length).toBe(9);
  });

  it('reads materials and images for the renderer', async () => {
    const { document } = await importGltfFile(sampleFile('CesiumMan').path);
    expect(document.materials.length).toBe(1);
    expect(document.materials[0].baseColorTexture).toBe(0);
    expect(document.images[0].mimeType).toBe('image/jpeg');
    expect(Array.from(document.images[0].data.subarray(0, 2))).toEqual([0xff, 0xd8]); // JPEG magic
    expect(document.meshes[0].primitives[0].material).toBe(0);
  });

  it('reads every scene and the default one', async () => {
    const glb = await buildGlb((doc) => {
      const a = doc.createNode('a');
      const b = doc.createNode('b');
      doc.createScene('first').addChild(a);
      const second = doc.createScene('second').addChild(b);
      doc.getRoot().setDefaultScene(second);
    });
    const { document } = await importGltf(glb);
    expect(document.scenes).toEqual([
      { name: 'first', roots: ['a'] },
      { name: 'second', roots: ['b'] },
    ]);
    expect(document.scene).toBe(1);
  });
});

describe('inputs', () => {
  it('refuses http(s) URIs without fetching, and names a missing file', async () => {
    const json = { asset: { version: '2.0' }, buffers: [{ uri: 'https://example.com/a.bin', byteLength: 4 }] };
    await expect(importGltf({ json })).rejects.toMatchObject({ code: 'network-uri' });
    const missing = { asset: { version: '2.0' }, buffers: [{ uri: 'gone.bin', byteLength: 4 }] };
    const error = await importGltf({ json: missing, resources: new Map() }).catch((e) => e);
    expect(error).toBeInstanceOf(GltfError);
    expect(error.message).toMatch(/^buffers\[0\].*gone\.bin/);
  });

  it('reads a .gltf with its files from a resource map, as dropped in a browser', async () => {
    const input = await readGltfInput(
      sampleFiles().find((f) => f.model === 'SimpleSkin' && f.variant === 'glTF')!.path,
    );
    expect(input).not.toBeInstanceOf(Uint8Array);
    const { resources } = input as unknown as { resources: Map<string, Uint8Array> };
    expect([...resources.keys()].sort()).toEqual([
      'inverseBindMatrices.bin',
      'skinAnimation.bin',
      'skinGeometry.bin',
      'skinningData.bin',
    ]);
    const { document } = await importGltf(input);
    expect(document.meshes[0].primitives[0].vertexCount).toBe(10);
  });
});

describe('files with extensions that change how data is read', () => {
  it('go through glTF-Transform, for import and for the lazy loader (KHR_mesh_quantization)', async () => {
    const glb = await buildGlb((doc) => {
      doc.createExtension(KHRMeshQuantization).setRequired(true);
      const positions = accessor(doc, 'VEC3', new Int16Array([0, 0, 0, 32767, 0, 0, 0, -32767, 0])).setNormalized(true);
      const prim = doc.createPrimitive().setAttribute('POSITION', positions);
      doc.createScene().addChild(doc.createNode('q').setMesh(doc.createMesh('quantized').addPrimitive(prim)));
    });
    const checked = checkInput(glb);
    expect(canReadDirectly(checked.json)).toBe(false);
    const { document } = await importGltf(glb);
    expect(Array.from(document.meshes[0].primitives[0].positions)).toEqual([0, 0, 0, 1, 0, 0, 0, -1, 0]);
    const file = await openGltf(glb);
    expect(file.mesh('quantized')).toEqual(document.meshes[0]);
    expect(file.nodes).toEqual(['q']);
  });
});

describe('lazy loader', () => {
  it('gets a skeleton, a mesh or a clip by name or index, converting only that', async () => {
    const path = sampleFile('Fox').path;
    const file = await openGltf(await readGltfInput(path));
    const full = (await importGltfFile(path)).document;
    expect(file.clips).toEqual(['Survey', 'Walk', 'Run']);
    expect(file.nodes.length).toBe(26);
    const walk = file.clip('Walk');
    expect(walk).toEqual(full.clips[1]);
    expect(file.clip(1)).toBe(walk); // cached
    const { skeleton, skin } = file.skeleton(0);
    expect(skeleton).toEqual(full.skeleton);
    expect(skin).toEqual(full.skins[0]);
    expect(file.mesh('fox1')).toEqual(full.meshes[0]);
    expect(() => file.clip('Fly')).toThrow(GltfError);
    expect(() => file.mesh(3)).toThrow(/meshes\[3\]/);
  });
});
