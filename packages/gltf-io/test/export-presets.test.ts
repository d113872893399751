// Export presets (issue 21 §2): every preset's file validates with 0 Khronos errors, and three.js, a client
// of its own, poses it as it poses the file that went in (bone scale baked, a root added and names changed
// must not move a vertex); the engine rules hold in the written JSON; names follow the conventions' tables
// of the retargeting tests (written apart from ours); a VRM loads in @pixiv/three-vrm with its humanoid bones.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import {
  AnimationMixer,
  LoopOnce,
  Matrix4,
  Quaternion,
  Vector3,
  type AnimationClip,
  type Mesh as ThreeMesh,
  type SkinnedMesh,
} from 'three';
import { edits, type RigDocument } from '@bonework/skeleton';
import { exportGltf, importGltf, validateWithKhronos, PRESETS, type PresetId } from '../src/index';
import { sampleFile } from './support/assets';
import { accessor, buildGlb } from './support/build';
import { loadThreeBytes, type ThreeModel } from './support/three-oracle';
import { loadInBabylon } from './support/babylon';
import { motionDocument } from './support/motion';
import { buildRig, CONVENTIONS, humanoidJoints } from '../../skeleton/test/humanoidRigs';

const ENGINES: PresetId[] = ['godot', 'unity', 'unreal'];

/** The JSON chunk of a GLB. */
function jsonOf(glb: Uint8Array): any {
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + view.getUint32(12, true))));
}

async function glbOf(doc: RigDocument, source: Parameters<typeof exportGltf>[1], preset: PresetId, options = {}) {
  const result = await exportGltf(doc, source, { format: 'glb', preset, presetOptions: options });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  return result;
}

/**
 * World positions of every mesh three.js draws (skinned or rigid), by glTF node index, for `clip` at `time`.
 * The presets keep the file's nodes at their indices (a root they add comes last), so the keys compare.
 */
function threeWorld(model: ThreeModel, clip: AnimationClip | null, time: number): Map<string, Float32Array> {
  const scene = model.gltf.scene;
  model.resetToRest();
  const mixer = new AnimationMixer(scene);
  if (clip) {
    const action = mixer.clipAction(clip);
    action.setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  mixer.setTime(time);
  scene.updateMatrixWorld(true);
  const out = new Map<string, Float32Array>();
  const v = new Vector3();
  scene.traverse((object) => {
    const mesh = object as ThreeMesh;
    if (!mesh.isMesh) return;
    const node = model.nodeIndex(mesh) ?? model.nodeIndex(mesh.parent!);
    const count = mesh.geometry.attributes.position.count;
    const positions = new Float32Array(3 * count);
    for (let i = 0; i < count; i++) {
      if ((mesh as SkinnedMesh).isSkinnedMesh) (mesh as SkinnedMesh).getVertexPosition(i, v);
      else v.fromBufferAttribute(mesh.geometry.attributes.position, i);
      v.applyMatrix4(mesh.matrixWorld);
      positions.set([v.x, v.y, v.z], 3 * i);
    }
    out.set(`${node}/${model.primitiveIndex(mesh) ?? 0}`, positions);
  });
  mixer.stopAllAction();
  return out;
}

/** The largest distance between three.js's poses of two files, over each clip of `a` at three times, per diagonal. */
async function worstDifference(a: Uint8Array, b: Uint8Array): Promise<number> {
  const [ta, tb] = await Promise.all([loadThreeBytes(a), loadThreeBytes(b)]);
  const clips = ta.gltf.animations;
  expect(tb.gltf.animations.map((c) => c.name)).toEqual(clips.map((c) => c.name));
  const samples: [number | null, number][] = clips.length
    ? clips.flatMap((c, i) => [0.2, 0.5, 0.8].map((f): [number, number] => [i, c.duration * f]))
    : [[null, 0]];
  let worst = 0;
  for (const [clip, time] of samples) {
    const pa = threeWorld(ta, clip === null ? null : clips[clip], time);
    const pb = threeWorld(tb, clip === null ? null : tb.gltf.animations[clip], time);
    expect([...pb.keys()].sort()).toEqual([...pa.keys()].sort());
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (const p of pa.values())
      for (let i = 0; i < p.length; i++) {
        min[i % 3] = Math.min(min[i % 3], p[i]);
        max[i % 3] = Math.max(max[i % 3], p[i]);
      }
    const diagonal = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
    for (const [key, p] of pa) {
      const q = pb.get(key)!;
      for (let i = 0; i < p.length; i += 3)
        worst = Math.max(worst, Math.hypot(p[i] - q[i], p[i + 1] - q[i + 1], p[i + 2] - q[i + 2]) / diagonal);
    }
  }
  return worst;
}

/** The same over Babylon.js's poses of each clip at five times (the times the export measures at). */
async function babylonDifference(a: Uint8Array, b: Uint8Array): Promise<number> {
  const [ba, bb] = await Promise.all([loadInBabylon(a), loadInBabylon(b)]);
  try {
    let worst = 0;
    ba.clips.forEach((group, c) => {
      for (const f of [0.1, 0.3, 0.5, 0.7, 0.9]) {
        const time = (group.to / 60) * f;
        const pa = ba.pose(c, time);
        const pb = bb.pose(c, time);
        const min = [Infinity, Infinity, Infinity];
        const max = [-Infinity, -Infinity, -Infinity];
        for (const p of pa.values())
          for (let i = 0; i < p.length; i++) {
            min[i % 3] = Math.min(min[i % 3], p[i]);
            max[i % 3] = Math.max(max[i % 3], p[i]);
          }
        const diagonal = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
        for (const [key, p] of pa) {
          const q = pb.get(key)!;
          for (let i = 0; i < p.length; i += 3)
            worst = Math.max(worst, Math.hypot(p[i] - q[i], p[i + 1] - q[i + 1], p[i + 2] - q[i + 2]) / diagonal);
        }
      }
    });
    return worst;
  } finally {
    ba.dispose();
    bb.dispose();
  }
}

/**
 * A rig as an FBX round trip leaves it: the armature at scale 0.01 with its bones in centimetres, a spine
 * bone at a uniform scale 2, a rigid hat under the head, a prop bone beside the hips in the same skin (so
 * no joint is above all the others), and a clip that moves the hips and turns the spine.
 */
function scaledArmature(): Promise<Uint8Array> {
  return buildGlb((doc) => {
    const armature = doc.createNode('Armature').setScale([0.01, 0.01, 0.01]);
    const hips = doc.createNode('Hips').setTranslation([0, 100, 0]);
    const spine = doc.createNode('Spine').setTranslation([0, 20, 0]).setScale([2, 2, 2]);
    const head = doc.createNode('Head').setTranslation([0, 15, 0]);
    const prop = doc.createNode('Prop').setTranslation([0.5, 1, 0]);
    armature.addChild(hips).addChild(prop);
    hips.addChild(spine);
    spine.addChild(head);
    // Three bands of a column, each band's vertices bound to one or two joints.
    const positions: number[] = [];
    const joints: number[] = [];
    const weights: number[] = [];
    const indices: number[] = [];
    const heights = [1.0, 1.2, 1.4, 1.6, 1.8];
    heights.forEach((y, k) => {
      for (const [x, z] of [
        [-0.1, -0.1],
        [0.1, -0.1],
        [0.1, 0.1],
        [-0.1, 0.1],
      ]) {
        positions.push(x, y, z);
        const j = Math.min(1, Math.floor(k / 2));
        joints.push(j, j + 1, 3, 0);
        weights.push(0.6, 0.3, 0.1, 0);
      }
      if (k > 0)
        for (let s = 0; s < 4; s++) {
          const a = 4 * (k - 1) + s;
          const b = 4 * (k - 1) + ((s + 1) % 4);
          indices.push(a, b, a + 4, b, b + 4, a + 4);
        }
    });
    const primitive = doc
      .createPrimitive()
      .setAttribute('POSITION', accessor(doc, 'VEC3', new Float32Array(positions)))
      .setAttribute('JOINTS_0', accessor(doc, 'VEC4', new Uint8Array(joints)))
      .setAttribute('WEIGHTS_0', accessor(doc, 'VEC4', new Float32Array(weights)))
      .setIndices(accessor(doc, 'SCALAR', new Uint16Array(indices)));
    const body = doc.createNode('Body').setMesh(doc.createMesh('Body').addPrimitive(primitive));
    const skinJoints = [hips, spine, head, prop];
    const world = (node: typeof hips) => new Matrix4().fromArray(node.getWorldMatrix());
    const ibm = new Float32Array(16 * skinJoints.length);
    skinJoints.forEach((joint, j) => ibm.set(world(joint).invert().toArray(), 16 * j));
    body.setSkin(
      doc
        .createSkin('Skin')
        .setSkeleton(armature)
        .addJoint(hips)
        .addJoint(spine)
        .addJoint(head)
        .addJoint(prop)
        .setInverseBindMatrices(accessor(doc, 'MAT4', ibm)),
    );
    const hat = doc
      .createNode('Hat')
      .setTranslation([0, 5, 0])
      .setMesh(
        doc
          .createMesh('Hat')
          .addPrimitive(
            doc
              .createPrimitive()
              .setAttribute('POSITION', accessor(doc, 'VEC3', new Float32Array([0, 0, 0, 5, 0, 0, 0, 5, 0]))),
          ),
      );
    head.addChild(hat);
    doc.createScene('Scene').addChild(armature).addChild(body);
    const times = accessor(doc, 'SCALAR', new Float32Array([0, 0.5, 1]));
    const turn = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), 0.6);
    const sampler = (output: Float32Array<ArrayBuffer>, type: 'VEC3' | 'VEC4') =>
      doc
        .createAnimationSampler()
        .setInput(times)
        .setOutput(accessor(doc, type, output))
        .setInterpolation('LINEAR');
    const move = sampler(new Float32Array([0, 100, 0, 0, 110, 30, 0, 100, 60]), 'VEC3');
    const bend = sampler(new Float32Array([0, 0, 0, 1, turn.x, turn.y, turn.z, turn.w, 0, 0, 0, 1]), 'VEC4');
    const still = sampler(new Float32Array([2, 2, 2, 2, 2, 2, 2, 2, 2]), 'VEC3');
    doc
      .createAnimation('Move')
      .addSampler(move)
      .addSampler(bend)
      .addSampler(still)
      .addChannel(doc.createAnimationChannel().setTargetNode(hips).setTargetPath('translation').setSampler(move))
      .addChannel(doc.createAnimationChannel().setTargetNode(spine).setTargetPath('rotation').setSampler(bend))
      .addChannel(doc.createAnimationChannel().setTargetNode(spine).setTargetPath('scale').setSampler(still));
  });
}

/** Top joints of each skin of a written file: joints with no other joint of the skin above them. */
function topJointsOf(json: any): string[][] {
  const parent = new Map<number, number>();
  (json.nodes as any[]).forEach((node, i) => (node.children ?? []).forEach((c: number) => parent.set(c, i)));
  return (json.skins as any[]).map((skin) => {
    const set = new Set<number>(skin.joints);
    return skin.joints
      .filter((j: number) => {
        for (let p = parent.get(j); p !== undefined; p = parent.get(p)) if (set.has(p)) return false;
        return true;
      })
      .map((j: number) => json.nodes[j].name);
  });
}

describe('engine presets', () => {
  it(
    'bake bone scale, put each skin under one root and keep every vertex where three.js had it',
    { timeout: 60_000 },
    async () => {
      const input = await scaledArmature();
      expect((await validateWithKhronos(input)).messages.filter((m) => !/^(NODE_SKINNED|UNUSED)/.test(m))).toEqual([]);
      expect((await validateWithKhronos(input)).errors).toBe(0);
      const { document, source } = await importGltf(input);
      for (const preset of ENGINES) {
        const { glb, warnings } = await glbOf(document, source, preset);
        const json = jsonOf(glb);
        expect((await validateWithKhronos(glb)).messages.filter((m) => m.startsWith('error'))).toEqual([]);
        expect((await validateWithKhronos(glb)).errors, preset).toBe(0);
        // No bone keeps a scale; the clip's scale channel (it held the rest scale) is gone.
        for (const node of json.nodes) expect(node.scale ?? [1, 1, 1], `${preset} ${node.name}`).toEqual([1, 1, 1]);
        expect(json.animations[0].channels.map((c: any) => c.target.path)).not.toContain('scale');
        // Hips and Prop had no joint above them: the armature, their common parent, is now the one top joint.
        expect(topJointsOf(json)).toEqual([['Armature']]);
        expect(warnings.join('\n')).toContain('"Armature" became the root joint');
        expect(await worstDifference(input, glb), preset).toBeLessThan(1e-5);
      }
    },
  );

  it(
    'adds a root bone above joints that lie in separate trees (Unreal names it "root")',
    { timeout: 60_000 },
    async () => {
      const input = await scaledArmature();
      const { document, source } = await importGltf(input);
      // The prop taken out of the armature keeps its place in the world; its skin now spans two trees.
      const split = edits.reparentBone(document, 'Prop', null);
      for (const preset of ENGINES) {
        const { glb, warnings } = await glbOf(split, source, preset);
        expect((await validateWithKhronos(glb)).errors, preset).toBe(0);
        const root = preset === 'unreal' ? 'root' : 'Root';
        expect(topJointsOf(jsonOf(glb))).toEqual([[root]]);
        expect(warnings.join('\n')).toContain(`a root bone "${root}" was added above them`);
        expect(await worstDifference(input, glb), preset).toBeLessThan(1e-5);
      }
    },
  );

  it(
    'CesiumMan and the Fox: 0 validator errors, at most 4 influences, unique names, the same poses in three.js',
    { timeout: 120_000 },
    async () => {
      for (const model of ['CesiumMan', 'Fox']) {
        const bytes = new Uint8Array(readFileSync(sampleFile(model).path));
        const { document, source } = await importGltf(bytes);
        for (const preset of ENGINES) {
          const { glb } = await glbOf(document, source, preset);
          const json = jsonOf(glb);
          expect((await validateWithKhronos(glb)).errors, `${model} ${preset}`).toBe(0);
          const names = json.nodes.map((n: any) => n.name);
          expect(new Set(names).size).toBe(names.length);
          for (const mesh of json.meshes)
            for (const p of mesh.primitives) expect(Object.keys(p.attributes)).not.toContain('JOINTS_1');
          for (const tops of topJointsOf(json)) expect(tops.length).toBe(1);
          expect(await worstDifference(bytes, glb), `${model} ${preset}`).toBeLessThan(1e-5);
        }
      }
    },
  );

  it(
    "limits Blender's 8 influences to 4 and says how far that moves the mesh, or refuses over a tolerance",
    { timeout: 60_000 },
    async () => {
      const path = fileURLToPath(new URL('./fixtures/blender/eight-influences.glb', import.meta.url));
      const bytes = new Uint8Array(readFileSync(path));
      const { document, source } = await importGltf(bytes);
      const { glb, warnings } = await glbOf(document, source, 'unity');
      expect((await validateWithKhronos(glb)).errors).toBe(0);
      const line = warnings.find((w) => w.includes('influences limited to 4'))!;
      expect(line).toMatch(/moving by up to ([\d.]+e-?\d+) of the model's size/);
      const said = Number(/up to ([\d.]+e-?\d+)/.exec(line)![1]);
      // Babylon.js (three.js reads only 4 influences), on the two files, finds the move the warning announced.
      const seen = await babylonDifference(bytes, glb);
      expect(seen).toBeGreaterThan(1e-4);
      expect(Math.abs(seen - said) / said).toBeLessThan(0.1);
      await expect(glbOf(document, source, 'unity', { maxDeformation: seen / 2 })).rejects.toMatchObject({
        name: 'ExportError',
        code: 'influence-loss',
      });
    },
  );

  it('renames humanoid bones to each engine convention and keeps the clip on them', { timeout: 60_000 }, async () => {
    const skeleton = buildRig(humanoidJoints({ ends: false }), CONVENTIONS.mixamo, { seed: 3 });
    const doc = motionDocument(skeleton, []);
    const expected = (convention: string) => humanoidJoints({ ends: false }).map((j) => CONVENTIONS[convention](j.id));
    const cases: [PresetId, string, string[]][] = [
      ['unity', 'unity', expected('unity')],
      ['unreal', 'unreal', expected('unreal')],
      ['godot', 'mixamo', expected('mixamoBare')],
      // Godot's humanoid profile: VRM's role names, capitalized.
      ['godot', 'godot', humanoidJoints({ ends: false }).map((j) => j.id[0].toUpperCase() + j.id.slice(1))],
    ];
    for (const [preset, naming, names] of cases) {
      const { glb } = await glbOf(doc, null, preset, { naming });
      expect((await validateWithKhronos(glb)).errors).toBe(0);
      const written = jsonOf(glb).nodes.map((n: any) => n.name);
      expect(written, `${preset} ${naming}`).toEqual(names);
    }
  });

  it('writes in-place clips: the hips keep their height, not their travel', async () => {
    const skeleton = buildRig(humanoidJoints({ ends: false }), CONVENTIONS.unreal, { seed: 1 });
    const { wobble } = await import('./support/motion');
    const doc = motionDocument(skeleton, [wobble(skeleton, 'Walk', 1, 10, 2)]);
    const { glb } = await glbOf(doc, null, 'unreal', { inPlace: true });
    const { document } = await importGltf(glb);
    const hips = document.clips[0].tracks.find((t) => t.target === 'pelvis' && t.path === 'translation')!;
    const source = doc.clips[0].tracks.find((t) => t.target === 'pelvis' && t.path === 'translation')!;
    for (let k = 0; k < hips.times.length; k++) {
      expect(hips.values[3 * k]).toBe(source.values[0]);
      expect(hips.values[3 * k + 2]).toBe(source.values[2]);
      expect(hips.values[3 * k + 1]).toBe(source.values[3 * k + 1]);
    }
    expect(source.values[3 * (source.times.length - 1) + 2]).toBeGreaterThan(0.4); // it did travel
  });

  it('the glTF preset is the plain export', async () => {
    const bytes = new Uint8Array(readFileSync(sampleFile('CesiumMan').path));
    const { document, source } = await importGltf(bytes);
    const plain = await exportGltf(document, source, { format: 'glb' });
    const preset = await glbOf(document, source, 'gltf');
    expect(preset.glb).toEqual(plain.format === 'glb' ? plain.glb : null);
    expect(PRESETS.map((p) => p.id)).toEqual(['gltf', 'godot', 'unity', 'unreal', 'vrm']);
  });
});

/** A humanoid avatar: the shipped unrigged character with the humanoid template, bound by nearest bone. */
async function avatar(): Promise<RigDocument> {
  const bytes = new Uint8Array(
    readFileSync(fileURLToPath(new URL('../../../public/models/unrigged-humanoid.glb', import.meta.url))),
  );
  const { document } = await importGltf(bytes);
  const positions = document.meshes[0].primitives[0].positions;
  const min = [Infinity, Infinity, Infinity] as [number, number, number];
  const max = [-Infinity, -Infinity, -Infinity] as [number, number, number];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  return edits.bind(edits.applyTemplate(document, 'humanoid', { min, max }), { method: 'nearest' });
}

describe('VRM 1.0 preset', () => {
  it(
    'loads in @pixiv/three-vrm with every required humanoid bone on the bone of that role, and validates',
    { timeout: 60_000 },
    async () => {
      const doc = await avatar();
      const { glb } = await glbOf(doc, null, 'vrm', {
        vrm: { name: 'Student', authors: ['A. Student'], commercialUsage: 'personalProfit' },
      });
      const report = await validateWithKhronos(glb);
      expect(report.errors).toBe(0);
      const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
      const { VRMLoaderPlugin, VRMRequiredHumanBoneName } = await import('@pixiv/three-vrm');
      const loader = new GLTFLoader();
      loader.register((parser) => new VRMLoaderPlugin(parser));
      const gltf = await loader.parseAsync(glb.slice().buffer, '');
      const vrm = gltf.userData.vrm;
      expect(vrm, 'three-vrm found no VRM').toBeTruthy();
      expect(vrm.meta.metaVersion).toBe('1');
      expect(vrm.meta.name).toBe('Student');
      expect(vrm.meta.authors).toEqual(['A. Student']);
      expect(vrm.meta.commercialUsage).toBe('personalProfit');
      // The template's names say each role (Bonework's humanoid template, written down in its README).
      const template: Record<string, string> = {
        hips: 'Hips',
        spine: 'Spine',
        head: 'Head',
        leftUpperArm: 'UpperArm.L',
        leftLowerArm: 'LowerArm.L',
        leftHand: 'Hand.L',
        rightUpperArm: 'UpperArm.R',
        rightLowerArm: 'LowerArm.R',
        rightHand: 'Hand.R',
        leftUpperLeg: 'UpperLeg.L',
        leftLowerLeg: 'LowerLeg.L',
        leftFoot: 'Foot.L',
        rightUpperLeg: 'UpperLeg.R',
        rightLowerLeg: 'LowerLeg.R',
        rightFoot: 'Foot.R',
      };
      for (const role of Object.values(VRMRequiredHumanBoneName) as string[])
        expect(vrm.humanoid.getRawBoneNode(role)?.name, role).toBe(template[role].replace('.', ''));
      expect(vrm.firstPerson.meshAnnotations.length).toBeGreaterThan(0);
      expect(vrm.lookAt.offsetFromHeadBone.toArray()).toEqual([0, 0.06, 0]);
    },
  );

  it('a character without arms is refused, naming what is missing; nothing is written', async () => {
    let doc = await avatar();
    for (const name of ['Shoulder.L', 'Shoulder.R']) {
      // Remove each arm from the hand up (removeBone moves children up, so the hand goes first).
      for (const part of ['Hand', 'LowerArm', 'UpperArm', 'Shoulder'])
        doc = edits.removeBone(doc, `${part}.${name.slice(-1)}`);
    }
    await expect(glbOf(doc, null, 'vrm', { vrm: { authors: ['me'] } })).rejects.toThrow(
      /VRM humanoid: no bone reads as leftUpperArm, leftLowerArm, leftHand, rightUpperArm, rightLowerArm, rightHand/,
    );
  });

  it('the Fox is refused: it stands on four legs, though its fore legs read as arms', async () => {
    const { document } = await importGltf(new Uint8Array(readFileSync(sampleFile('Fox').path)));
    await expect(glbOf(document, null, 'vrm', { vrm: { authors: ['me'] } })).rejects.toMatchObject({
      code: 'vrm-not-humanoid',
      message: expect.stringContaining('VRM humanoid: the rig stands on four legs'),
    });
  });

  it('asks for an author', async () => {
    await expect(glbOf(await avatar(), null, 'vrm')).rejects.toMatchObject({
      code: 'bad-option',
      message: expect.stringContaining('meta.authors'),
    });
  });
});
