// Issue 14 §1, tried as a new user would: CesiumMan with its skin removed (the mesh hangs under Z_UP → Armature),
// bones clicked onto it, bind. The bind binds to the bones the user made, never to the transform nodes above
// the mesh (they became joints: 18 joints for 16 bones, drawn and paintable, and the skin's root was Z_UP).
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { createSkeleton, unboundBones, type RigDocument } from '@bonework/skeleton';
import { importGltf } from '@bonework/gltf-io';
import { applyBindIn, bindTargetOf, quickWeights } from '../src/commands/bindCommands';
import { addBonesIn, meshBounds } from '../src/commands/rigCommands';
import { editStateOf, type EditState } from '../src/model/editState';

const ASSETS = fileURLToPath(new URL('../../../../shared/assets/gltf/', import.meta.url));

/** CesiumMan as a mesh alone: its nodes above the mesh kept, its skin, joints and animation gone. */
async function unskinnedCesiumMan(): Promise<RigDocument> {
  const bytes = new Uint8Array(readFileSync(ASSETS + 'CesiumMan/glTF-Binary/CesiumMan.glb'));
  const { document } = await importGltf(bytes);
  const keep = ['Z_UP', 'Armature', 'Cesium_Man'];
  const bones = document.skeleton.bones;
  const skeleton = createSkeleton(
    bones
      .filter((b) => keep.includes(b.name))
      .map((b) => ({ name: b.name, parent: b.parent >= 0 ? bones[b.parent].name : null, rest: b.rest })),
  );
  return {
    ...document,
    skeleton,
    skins: [],
    clips: [],
    meshes: document.meshes.map((m) => ({ ...m, primitives: m.primitives.map((p) => ({ ...p, skin: null })) })),
    instances: document.instances.map((i) => ({ ...i, skin: -1 })),
  };
}

/** 16 bones clicked in from the mesh's box: spine and head up the middle, arms and legs with X-mirror. */
function clickBones(rig: RigDocument): EditState {
  const { min, max } = meshBounds(rig)!;
  const at = (x: number, y: number): [number, number, number] => [
    (min[0] + max[0]) / 2 + x * (max[0] - min[0]),
    min[1] + y * (max[1] - min[1]),
    (min[2] + max[2]) / 2,
  ];
  const mirror = { mirror: true, centreTolerance: 1e-3 };
  let s = editStateOf(rig);
  s = addBonesIn(s, { parent: null, head: at(0, 0.5), stem: 'Hips' }, mirror);
  s = addBonesIn(s, { parent: 'Hips', head: at(0, 0.65), stem: 'Spine' }, mirror);
  s = addBonesIn(s, { parent: 'Spine', head: at(0, 0.8), stem: 'Neck' }, mirror);
  s = addBonesIn(s, { parent: 'Neck', head: at(0, 0.88), stem: 'Head' }, mirror);
  s = addBonesIn(s, { parent: 'Spine', head: at(0.15, 0.78), stem: 'Arm' }, mirror);
  s = addBonesIn(s, { parent: 'Arm.L', head: at(0.3, 0.78), stem: 'Forearm' }, mirror);
  s = addBonesIn(s, { parent: 'Forearm.L', head: at(0.45, 0.78), stem: 'Hand' }, mirror);
  s = addBonesIn(s, { parent: 'Hips', head: at(0.08, 0.45), stem: 'Thigh' }, mirror);
  s = addBonesIn(s, { parent: 'Thigh.L', head: at(0.08, 0.25), stem: 'Shin' }, mirror);
  s = addBonesIn(s, { parent: 'Shin.L', head: at(0.08, 0.05), stem: 'Foot' }, mirror);
  return s;
}

describe('binding a mesh that hangs under transform nodes (CesiumMan without its skin)', () => {
  it('binds to the 16 bones the user made, rooted at the first of them; Z_UP and Armature are no joints', async () => {
    const rig = await unskinnedCesiumMan();
    expect(rig.instances.map((i) => i.node)).toEqual(['Cesium_Man']);
    expect(rig.skeleton.bones.map((b) => b.name)).toEqual(['Z_UP', 'Armature', 'Cesium_Man']);
    const s = clickBones(rig);
    const made = s.rig.skeleton.bones.slice(3).map((b) => b.name);
    expect(made).toHaveLength(16);
    // What the renderer draws before the bind (skin joints and these) is what will deform.
    expect(unboundBones(s.rig).map((i) => s.rig.skeleton.bones[i].name)).toEqual(made);

    const target = bindTargetOf(s.rig, 0);
    expect(target.joints).toEqual(made);
    const bound = applyBindIn(s, target, quickWeights(target, 'nearest')).rig;
    expect(bound.skins).toHaveLength(1);
    expect(bound.skins[0].joints).toEqual(made);
    expect(bound.skins[0].inverseBindMatrices).toHaveLength(16 * 16);
    expect(bound.skins[0].skeletonRoot).toBe('Hips');
    // Every joint index names one of the user's bones.
    const skin = bound.meshes[0].primitives[0].skin!;
    expect(Math.max(...skin.joints)).toBeLessThan(16);
    // After the bind nothing is left unbound: the drawn (and paintable) bones are the 16 joints alone.
    expect(unboundBones(bound)).toEqual([]);
  });
});
