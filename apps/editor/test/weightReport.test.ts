// The weight report's commands and the influence limit in painting (issue 19 §3–4): a fix is one undo step
// that undo restores by identity; painting under a limit of 4 never makes a 5th influence, under 8 it may.
import { describe, expect, it } from 'vitest';
import { templateSkeleton, weightReport, type RigDocument, type SkinWeights } from '@bonework/skeleton';
import { setVertexWeightCommand, type PaintTarget } from '../src/commands/paintCommands';
import { fixWeightsCommand, setInfluenceLimitCommand } from '../src/commands/weightReportCommands';
import { editStateOf } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';
import { makeRig } from './fixtures';

const target: PaintTarget = { instance: 0, mesh: 0, primitive: 0 };
const used = (w: SkinWeights, v: number) =>
  Array.from(w.weights.subarray(w.influences * v, w.influences * (v + 1))).filter((x) => x > 0).length;
const sum = (w: SkinWeights, v: number) =>
  Array.from(w.weights.subarray(w.influences * v, w.influences * (v + 1))).reduce((a, b) => a + b, 0);

/** makeRig with a fifth joint (Root) and vertex 0 on four joints at 0.25 each. */
function fourOnOne(limit?: 4 | 8): RigDocument {
  const rig = makeRig();
  const prim = rig.meshes[0].primitives[0];
  const joints = prim.skin!.joints.slice();
  const weights = prim.skin!.weights.slice();
  joints.set([0, 1, 2, 3], 0);
  weights.set([0.25, 0.25, 0.25, 0.25], 0);
  const skin = rig.skins[0];
  return {
    ...rig,
    skins: [
      {
        ...skin,
        joints: [...skin.joints, 'Root'],
        inverseBindMatrices: Float32Array.from([
          ...skin.inverseBindMatrices,
          ...skin.inverseBindMatrices.subarray(0, 16),
        ]),
      },
    ],
    meshes: [{ ...rig.meshes[0], primitives: [{ ...prim, skin: { influences: 4, joints, weights } }] }],
    ...(limit ? { influenceLimit: limit } : {}),
  };
}

/** The humanoid template with one mesh of two vertices on the right leg, the second with 0.3 of the left leg. */
function bleedingRig(): RigDocument {
  const skeleton = templateSkeleton('humanoid');
  const joints = ['UpperLeg.R', 'UpperLeg.L'];
  return {
    name: 'legs',
    skeleton,
    skins: [{ name: 'skin', joints, inverseBindMatrices: new Float32Array(32), skeletonRoot: null }],
    meshes: [
      {
        name: 'legs',
        morphWeights: [],
        primitives: [
          {
            vertexCount: 2,
            positions: new Float32Array(6),
            normals: null,
            uvs: null,
            indices: null,
            skin: {
              influences: 4,
              joints: Uint16Array.of(0, 0, 0, 0, 0, 1, 0, 0),
              weights: Float32Array.of(1, 0, 0, 0, 0.7, 0.3, 0, 0),
            },
            morphTargets: [],
            material: -1,
          },
        ],
      },
    ],
    instances: [{ node: 'Hips', mesh: 0, skin: 0, morphWeights: null }],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Hips'] }],
    scene: 0,
  };
}

describe('painting under the influence limit', () => {
  it('a 5th bone on a vertex of 4 replaces the smallest when the limit is 4', () => {
    const next = setVertexWeightCommand(target, 0, 'Root', 0.2).apply(editStateOf(fourOnOne()));
    const skin = next.rig.meshes[0].primitives[0].skin!;
    expect(skin.influences).toBe(4);
    expect(used(skin, 0)).toBe(4);
    expect(sum(skin, 0)).toBeCloseTo(1, 5);
  });

  it('is added as a 5th influence when the limit is 8 (the skin widens to 8 slots)', () => {
    const next = setVertexWeightCommand(target, 0, 'Root', 0.2).apply(editStateOf(fourOnOne(8)));
    const skin = next.rig.meshes[0].primitives[0].skin!;
    expect(skin.influences).toBe(8);
    expect(used(skin, 0)).toBe(5);
    expect(sum(skin, 0)).toBeCloseTo(1, 5);
    // The others kept their share of what is left: 0.8 / 4 each.
    for (let s = 0; s < 8; s++)
      if (skin.joints[s] !== 4 && skin.weights[s] > 0) expect(skin.weights[s]).toBeCloseTo(0.2, 5);
  });
});

describe('weight report commands', () => {
  it('remove bleed is one undo step; undo restores the weights by identity', () => {
    const store = createEditorStore();
    store.getState().load(bleedingRig(), null, null);
    const before = store.getState().edit.rig.meshes[0].primitives[0].skin;
    expect(weightReport(store.getState().edit.rig).bleeding.count).toBe(1);
    expect(store.getState().run(fixWeightsCommand({ kind: 'remove-bleed' }))).toBe(true);
    expect(store.getState().history.past.at(-1)?.label).toBe('Remove bleed');
    expect(weightReport(store.getState().edit.rig).bleeding.count).toBe(0);
    store.getState().undo();
    expect(store.getState().edit.rig.meshes[0].primitives[0].skin).toBe(before);
    expect(store.getState().history.past).toHaveLength(0);
  });

  it('a fix with nothing to do and an unchanged limit record no step', () => {
    const store = createEditorStore();
    store.getState().load(bleedingRig(), null, null);
    store.getState().run(fixWeightsCommand({ kind: 'normalize' }));
    store.getState().run(setInfluenceLimitCommand(4));
    expect(store.getState().history.past).toHaveLength(0);
    store.getState().run(setInfluenceLimitCommand(8));
    expect(store.getState().edit.rig.influenceLimit).toBe(8);
    store.getState().undo();
    expect(store.getState().edit.rig.influenceLimit).toBeUndefined();
  });
});
