import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { boneIndex, computeAutomaticWeights, restWorldMatrices, type SkinWeights } from '@bonework/skeleton';
import { applyBindIn, bindCommand, bindTargetOf, BindError, quickWeights } from '../src/commands/bindCommands';
import { resetPoseIn, setBonePoseIn } from '../src/commands/poseCommands';
import { addBonesIn } from '../src/commands/rigCommands';
import { editStateOf, type EditState } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';
import { unriggedHumanoid } from '../../../scripts/make-unrigged-sample';

/** The sample with a spine and a left arm chain: Spine → Arm → Forearm → Hand. */
function rigged(): EditState {
  let s = editStateOf(unriggedHumanoid());
  s = addBonesIn(s, { parent: null, head: [0, 1.0, 0], stem: 'Spine' }, { mirror: false });
  s = addBonesIn(s, { parent: 'Spine', head: [0.2, 1.42, 0], stem: 'Arm' }, { mirror: false });
  s = addBonesIn(s, { parent: 'Arm', head: [0.5, 1.42, 0], stem: 'Forearm' }, { mirror: false });
  s = addBonesIn(s, { parent: 'Forearm', head: [0.75, 1.42, 0], stem: 'Hand' }, { mirror: false });
  return s;
}

function expectNormalized(w: SkinWeights): void {
  for (let v = 0; v < w.weights.length; v += w.influences) {
    let sum = 0;
    for (let k = 0; k < w.influences; k++) sum += w.weights[v + k];
    expect(Math.abs(sum - 1)).toBeLessThan(1e-4);
  }
}

describe('bind commands', () => {
  it('merges the primitives into one input (world space) with every non-mesh bone as a joint', () => {
    const s = rigged();
    const target = bindTargetOf(s.rig, 0);
    const prims = s.rig.meshes[0].primitives;
    expect(target.joints).toEqual(['Spine', 'Arm', 'Forearm', 'Hand']);
    expect(target.input.positions.length / 3).toBe(prims[0].vertexCount + prims[1].vertexCount);
    expect(target.firstVertex).toEqual([0, prims[0].vertexCount]);
    expect(target.input.indices!.length).toBe(prims[0].indices!.length + prims[1].indices!.length);
    const top = Math.max(...target.input.indices!);
    expect(top).toBeLessThan(target.input.positions.length / 3);
    expect(top).toBeGreaterThan(prims[0].vertexCount); // the head's indices are offset past the body's vertices
    // The leaf (Hand) points into the part of the mesh around it: along the arm.
    const hand = target.input.bones[3];
    expect(hand.tail[0]).toBeGreaterThan(hand.head[0] + 0.02);
    expect(() => bindTargetOf(editStateOf(unriggedHumanoid()).rig, 0)).toThrow(BindError);
  });

  it('nearest-bone bind creates a skin bound at rest, sets the instance and scatters weights per primitive', () => {
    const s = rigged();
    const target = bindTargetOf(s.rig, 0);
    const weights = quickWeights(target, 'nearest');
    const bound = applyBindIn(s, target, weights).rig;
    expect(bound.skins).toHaveLength(1);
    expect(bound.instances[0].skin).toBe(0);
    expect(bound.skins[0].joints).toEqual(target.joints);
    expect(bound.skins[0].skeletonRoot).toBe('Spine');
    // Bound at rest: B_j · IBM_j is the mesh node's rest world (identity here) for every joint.
    const world = restWorldMatrices(bound.skeleton);
    target.joints.forEach((name, j) => {
      const b = boneIndex(bound.skeleton, name);
      const product = mat4.multiply(
        mat4.create(),
        world.subarray(16 * b, 16 * b + 16),
        bound.skins[0].inverseBindMatrices.subarray(16 * j, 16 * j + 16),
      );
      expect(mat4.equals(product, mat4.create())).toBe(true);
    });
    const [body, head] = bound.meshes[0].primitives;
    expect(body.skin!.weights.length).toBe(4 * body.vertexCount);
    expect(head.skin!.joints).toEqual(weights.joints.slice(4 * body.vertexCount));
    expectNormalized(body.skin!);
    expectNormalized(head.skin!);
    // The original document is untouched (undo is a pointer swap).
    expect(s.rig.meshes[0].primitives[0].skin).toBeNull();
  });

  it('empty bind gives every vertex to the root joint', () => {
    const s = rigged();
    const target = bindTargetOf(s.rig, 0);
    const w = quickWeights(target, 'empty');
    for (let v = 0; v < w.weights.length; v += 4) {
      expect(w.joints[v]).toBe(0);
      expect(w.weights[v]).toBe(1);
    }
  });

  it('automatic weights: the hand, forearm and upper arm own their parts of the arm, one undo step', () => {
    const s = rigged();
    const target = bindTargetOf(s.rig, 0);
    const progress: number[] = [];
    const weights = computeAutomaticWeights(target.input, { onProgress: (i) => progress.push(i) });
    expect(progress).toEqual([0, 1, 2, 3]);
    expectNormalized(weights);
    const strongest = (x: number, y: number) => {
      const p = target.input.positions;
      let best = -1,
        d = Infinity;
      for (let v = 0; v < p.length / 3; v++) {
        const dd = Math.hypot(p[3 * v] - x, p[3 * v + 1] - y, p[3 * v + 2]);
        if (dd < d) [best, d] = [v, dd];
      }
      let j = -1,
        w = -1;
      for (let k = 0; k < 4; k++)
        if (weights.weights[4 * best + k] > w) [j, w] = [weights.joints[4 * best + k], weights.weights[4 * best + k]];
      return target.joints[j];
    };
    expect(strongest(0.85, 1.42)).toBe('Hand');
    expect(strongest(0.62, 1.47)).toBe('Forearm');
    expect(strongest(0.35, 1.47)).toBe('Arm');
    expect(strongest(0, 0.5)).toBe('Spine'); // the legs have no bone of their own: the nearest one takes them

    const store = createEditorStore();
    store.getState().load(s, null, null);
    store.getState().run(bindCommand(target, weights, 'automatic'));
    expect(store.getState().history.past.map((e) => e.label)).toEqual(['Bind: automatic weights']);
    store.getState().undo();
    expect(store.getState().edit).toBe(s);
  });

  it('posing never changes the rest pose or the bind; Reset pose returns to rest', () => {
    const s = rigged();
    const target = bindTargetOf(s.rig, 0);
    const bound = applyBindIn(s, target, quickWeights(target, 'nearest'));
    const posed = setBonePoseIn(bound, 'Forearm', {
      translation: [0, 0.3, 0],
      rotation: [0, 0, Math.SQRT1_2, Math.SQRT1_2],
      scale: [1, 1, 1],
    });
    expect(posed.rig).toBe(bound.rig);
    expect(Object.keys(posed.pose)).toEqual(['Forearm']);
    const reset = resetPoseIn(posed);
    expect(reset.pose).toEqual({});
    expect(reset.rig).toBe(bound.rig);
  });
});
