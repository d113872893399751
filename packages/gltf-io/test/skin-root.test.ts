// Issue 14 §1: every exported skin has a valid common root (the Khronos validator's SKIN_SKELETON_INVALID),
// whatever skeleton root the document names.
import { describe, expect, it } from 'vitest';
import {
  addBone,
  emptyWeights,
  removeBone,
  skinFromRest,
  type RigDocument,
  type Skin,
  type Transform,
} from '@bonework/skeleton';
import { exportGltf, importGltf, validateWithKhronos, type ExportResult } from '../src/index';
import { importGltfFile } from '../src/node';
import { open, packGlb } from './fixtures/broken/glb';
import { sampleFile } from './support/assets';

const at = (x: number, y: number, z: number): Transform => ({
  translation: [x, y, z],
  rotation: [0, 0, 0, 1],
  scale: [1, 1, 1],
});

async function khronos(result: ExportResult) {
  if (result.format !== 'glb') throw new Error('expected a GLB');
  return validateWithKhronos(result.glb);
}

/** The skin as exported: its `skeleton` node and its joints, by name. */
function exportedSkin(result: ExportResult) {
  if (result.format !== 'glb') throw new Error('expected a GLB');
  const bytes = result.glb;
  const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
  const skin = json.skins[0];
  return {
    skeleton: skin.skeleton === undefined ? null : (json.nodes[skin.skeleton].name as string),
    joints: (skin.joints as number[]).map((j) => json.nodes[j].name as string),
  };
}

/** A document whose one mesh instance is bound to `joints` with every vertex on the first one. */
function bound(doc: RigDocument, joints: readonly string[], skeletonRoot: string | null): RigDocument {
  const skin: Skin = { ...skinFromRest(doc.skeleton, 'skin', joints), skeletonRoot };
  const meshes = doc.meshes.map((mesh) => ({
    ...mesh,
    primitives: mesh.primitives.map((p) => ({ ...p, skin: emptyWeights(p.vertexCount, 0) })),
  }));
  return { ...doc, skins: [skin], meshes, instances: doc.instances.map((inst) => ({ ...inst, skin: 0 })) };
}

describe('export writes a valid skeleton root', () => {
  it('CesiumMan without its skin, new bones bound with the nodes above the mesh: 0 skin errors', async () => {
    // The user's case (issue 14): the mesh hangs under Z_UP → Armature, the skin and its joints are gone, the
    // user clicked new bones onto the mesh (new roots of the scene) and bound. The bind made the plain nodes
    // above the mesh joints too and named Z_UP the skeleton root, which is not above the new bones.
    const { document, source } = await importGltfFile(sampleFile('CesiumMan').path);
    const oldJoints = document.skins[0].joints;
    let skeleton = document.skeleton;
    for (const name of [...oldJoints].reverse()) skeleton = removeBone(skeleton, name);
    skeleton = addBone(skeleton, { name: 'Hips', parent: null, rest: at(0, 1, 0) });
    skeleton = addBone(skeleton, { name: 'Spine', parent: 'Hips', rest: at(0, 0.3, 0) });
    const stripped: RigDocument = {
      ...document,
      skeleton,
      scenes: document.scenes.map((scene) => ({ ...scene, roots: [...scene.roots, 'Hips'] })),
    };
    const rig = bound(stripped, ['Z_UP', 'Armature', 'Hips', 'Spine'], 'Z_UP');

    const result = await exportGltf(rig, source, { format: 'glb' });
    const report = await khronos(result);
    expect(report.messages.filter((m) => m.startsWith('SKIN_SKELETON_INVALID'))).toEqual([]);
    expect(report.errors, report.messages.join('\n')).toBe(0);
    expect(exportedSkin(result).skeleton).not.toBe('Z_UP');
  });

  it('a skeleton root that is not above every joint is replaced by the joints’ common root, with a warning', async () => {
    const { document, source } = await importGltfFile(sampleFile('CesiumMan').path);
    // torso_joint_3 is a joint, but the leg joints are not below it.
    const rig: RigDocument = { ...document, skins: [{ ...document.skins[0], skeletonRoot: 'torso_joint_3' }] };
    const result = await exportGltf(rig, source, { format: 'glb' });
    const report = await khronos(result);
    expect(report.errors, report.messages.join('\n')).toBe(0);
    expect(exportedSkin(result).skeleton).toBe('Skeleton_torso_joint_1');
    expect(result.warnings.some((w) => /skin .*"torso_joint_3" is not above every joint/.test(w))).toBe(true);
  });

  it('a skeleton root below the joints (a leaf joint) is replaced too', async () => {
    const { document, source } = await importGltfFile(sampleFile('RiggedSimple').path);
    const leaf = document.skins[0].joints[document.skins[0].joints.length - 1];
    const rig: RigDocument = { ...document, skins: [{ ...document.skins[0], skeletonRoot: leaf }] };
    const result = await exportGltf(rig, source, { format: 'glb' });
    expect((await khronos(result)).errors).toBe(0);
    expect(exportedSkin(result).skeleton).not.toBe(leaf);
  });

  it('a valid skeleton root above the joints is kept as it is', async () => {
    const { document, source } = await importGltfFile(sampleFile('CesiumMan').path);
    const rig: RigDocument = { ...document, skins: [{ ...document.skins[0], skeletonRoot: 'Armature' }] };
    const result = await exportGltf(rig, source, { format: 'glb' });
    expect((await khronos(result)).errors).toBe(0);
    expect(exportedSkin(result).skeleton).toBe('Armature');
    expect(result.warnings).toEqual([]);
  });

  it('joints in two separate trees: no skeleton is written, and the warning says the joints have no common root', async () => {
    const { document, source } = await importGltfFile(sampleFile('RiggedSimple').path);
    const skeleton = addBone(document.skeleton, { name: 'Loose', parent: null, rest: at(2, 0, 0) });
    const withLoose: RigDocument = {
      ...document,
      skeleton,
      scenes: document.scenes.map((scene) => ({ ...scene, roots: [...scene.roots, 'Loose'] })),
    };
    const rig = bound(withLoose, [...document.skins[0].joints, 'Loose'], document.skins[0].joints[0]);
    const result = await exportGltf(rig, source, { format: 'glb' });
    expect(exportedSkin(result).skeleton).toBeNull();
    const report = await khronos(result);
    expect(report.messages.filter((m) => m.startsWith('SKIN_SKELETON_INVALID'))).toEqual([]);
    expect(result.warnings.some((w) => /joints have no common root/.test(w))).toBe(true);
  });
});

describe('a re-import of the repaired file', () => {
  it('reads the root export wrote', async () => {
    const { document, source } = await importGltfFile(sampleFile('CesiumMan').path);
    const rig: RigDocument = { ...document, skins: [{ ...document.skins[0], skeletonRoot: 'leg_joint_L_5' }] };
    const result = await exportGltf(rig, source, { format: 'glb' });
    if (result.format !== 'glb') throw new Error('expected a GLB');
    const back = await importGltf(result.glb);
    expect(back.document.skins[0].skeletonRoot).toBe('Skeleton_torso_joint_1');
  });
});

describe('a file whose skeleton root is invalid', () => {
  it('imports, and converts to a file the validator accepts', async () => {
    // RiggedSimple with skins[0].skeleton on its leaf joint (Bone.001): SKIN_SKELETON_INVALID in the input.
    const file = open('RiggedSimple/glTF-Binary/RiggedSimple.glb');
    file.json.skins[0].skeleton = 4;
    const input = packGlb(file.json, file.bin);
    expect((await validateWithKhronos(input)).messages.join('\n')).toMatch(/^SKIN_SKELETON_INVALID/m);
    const { document, source } = await importGltf(input);
    const result = await exportGltf(document, source, { format: 'glb' });
    const report = await khronos(result);
    expect(report.errors, report.messages.join('\n')).toBe(0);
    expect(exportedSkin(result).skeleton).toBe('Bone');
    expect(result.warnings).toEqual([
      'skin "Armature": skeleton root "Bone.001" is not above every joint; "Bone", the joints\' common root, written instead',
    ]);
  });
});
