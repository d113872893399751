import { describe, expect, it } from 'vitest';
import { beginStroke, buildPaintSurface, dab, defaultBrush, endStroke, paintableFromSkin } from '@bonework/skeleton';
import {
  jointOf,
  mirrorWeightsCommand,
  normalizeAllCommand,
  smoothAllCommand,
  paintStrokeCommand,
  setSkinWeightsIn,
  setVertexWeightCommand,
  type PaintTarget,
} from '../src/commands/paintCommands';
import { editStateOf } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';
import { makeRig } from './fixtures';

const target: PaintTarget = { instance: 0, mesh: 0, primitive: 0 };
const sums = (w: Float32Array) =>
  Array.from({ length: w.length / 4 }, (_, v) => w[4 * v] + w[4 * v + 1] + w[4 * v + 2] + w[4 * v + 3]);
const weightOf = (skin: { joints: Uint16Array; weights: Float32Array }, v: number, j: number) => {
  for (let s = 0; s < 4; s++)
    if (skin.joints[4 * v + s] === j && skin.weights[4 * v + s] > 0) return skin.weights[4 * v + s];
  return 0;
};

describe('paint commands', () => {
  it('setSkinWeightsIn copies only the path to the primitive', () => {
    const state = editStateOf(makeRig());
    const old = state.rig.meshes[0].primitives[0];
    const skin = { influences: 4 as const, joints: old.skin!.joints.slice(), weights: old.skin!.weights.slice() };
    const next = setSkinWeightsIn(state, 0, 0, skin);
    expect(next.rig.meshes[0].primitives[0].skin).toBe(skin);
    expect(next.rig.meshes[0].primitives[0].positions).toBe(old.positions);
    expect(next.rig.skeleton).toBe(state.rig.skeleton);
    expect(state.rig.meshes[0].primitives[0].skin).toBe(old.skin);
  });

  it('a stroke drawn through the draft is one undo step that restores the old arrays', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    const start = store.getState().edit;
    const prim = start.rig.meshes[0].primitives[0];
    const joint = jointOf(start, target, 'Head');
    expect(joint).toBe(2);
    const stroke = beginStroke(paintableFromSkin(prim.skin!), { joint }, prim.skin!);
    store.getState().setDraft('Paint stroke', setSkinWeightsIn(start, 0, 0, stroke.live));
    const surface = buildPaintSurface(prim.positions, prim.indices);
    // Vertex 3 sits at (0.3, 1, 0): a dab there with Add raises Head's weight from 0.
    dab(
      stroke,
      surface,
      { ...defaultBrush, blend: 'add', weight: 1, strength: 0.5, radius: 0.2, falloff: 'constant' },
      [0.3, 1, 0],
    );
    const { after } = endStroke(stroke);
    store.getState().cancelDraft();
    expect(store.getState().run(paintStrokeCommand(target, after))).toBe(true);

    const painted = store.getState().edit.rig.meshes[0].primitives[0].skin!;
    expect(painted).toBe(after);
    expect(weightOf(painted, 3, joint)).toBeCloseTo(0.5, 5);
    for (const s of sums(painted.weights)) expect(s).toBeCloseTo(1, 5);
    // Vertices outside the dab are byte-identical.
    for (const v of [0, 1, 2, 4, 5]) {
      expect(Array.from(painted.weights.subarray(4 * v, 4 * v + 4))).toEqual(
        Array.from(prim.skin!.weights.subarray(4 * v, 4 * v + 4)),
      );
    }
    expect(store.getState().history.past.at(-1)?.label).toBe('Paint stroke');
    store.getState().undo();
    expect(store.getState().edit.rig.meshes[0].primitives[0].skin).toBe(prim.skin);
  });

  it('the inspector sets one weight, keeps the sum at 1 and respects locks', () => {
    const state = editStateOf(makeRig());
    // Vertex 4: Spine 0.5, Hip 0.3, Leg 0.2.
    const next = setVertexWeightCommand(target, 4, 'Spine', 0.8).apply(state);
    const skin = next.rig.meshes[0].primitives[0].skin!;
    expect(weightOf(skin, 4, 1)).toBeCloseTo(0.8, 5);
    expect(sums(skin.weights)[4]).toBeCloseTo(1, 5);
    expect(weightOf(skin, 4, 0) / weightOf(skin, 4, 3)).toBeCloseTo(0.3 / 0.2, 4);

    const locked = setVertexWeightCommand(target, 4, 'Spine', 0.8, { locked: new Set(['Leg']) }).apply(state).rig
      .meshes[0].primitives[0].skin!;
    expect(weightOf(locked, 4, 3)).toBeCloseTo(0.2, 6);
    expect(weightOf(locked, 4, 1)).toBeCloseTo(0.8, 5);
    expect(weightOf(locked, 4, 0)).toBeCloseTo(0, 5);
  });

  it('Normalize all rescales a vertex that does not sum to 1 and leaves the others identical', () => {
    const state = editStateOf(makeRig());
    const prim = state.rig.meshes[0].primitives[0];
    const weights = prim.skin!.weights.slice();
    weights[0] = 0.5; // vertex 0: Hip 0.5
    const broken = setSkinWeightsIn(state, 0, 0, { ...prim.skin!, weights });
    const fixed = normalizeAllCommand(target, new Set()).apply(broken).rig.meshes[0].primitives[0].skin!;
    expect(sums(fixed.weights)[0]).toBeCloseTo(1, 6);
    expect(Array.from(fixed.weights.subarray(4))).toEqual(Array.from(weights.subarray(4)));
  });

  it('Smooth all moves weights towards the neighbours, keeps sums at 1 and leaves locked bones alone', () => {
    const state = editStateOf(makeRig());
    const old = state.rig.meshes[0].primitives[0].skin!;
    const next = smoothAllCommand(target, new Set(['Hip'])).apply(state).rig.meshes[0].primitives[0].skin!;
    expect(next).not.toBe(old);
    let moved = 0;
    for (let v = 0; v < 6; v++) {
      expect(weightOf(next, v, 0)).toBeCloseTo(weightOf(old, v, 0), 6); // Hip is locked
      if (Math.abs(weightOf(next, v, 1) - weightOf(old, v, 1)) > 1e-3) moved++;
    }
    expect(moved).toBeGreaterThan(0);
    for (const s of sums(next.weights)) expect(s).toBeCloseTo(1, 5);
  });

  it('Mirror weights copies +x onto the −x twins with each bone replaced by its twin', () => {
    const base = editStateOf(makeRig());
    const prim = base.rig.meshes[0].primitives[0];
    const positions = Float32Array.from([0.3, 1, 0, -0.3, 1, 0, 0, 2, 0, 0.2, 2, 0, -0.2, 2, 0, 0, 3, 0]);
    // Joints: 0 Hip, 1 Arm.L, 2 Arm.R, 3 Leg. v0 = Arm.L; v1 (its twin) = Hip; v3 = Arm.L .6 + Hip .4; v4 = Leg.
    const joints = Uint16Array.from([1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0]);
    const weights = Float32Array.from([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.6, 0.4, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]);
    const rig = {
      ...base.rig,
      skins: [{ ...base.rig.skins[0], joints: ['Hip', 'Arm.L', 'Arm.R', 'Leg'] }],
      meshes: [
        {
          ...base.rig.meshes[0],
          primitives: [{ ...prim, positions, skin: { influences: 4 as const, joints, weights } }],
        },
      ],
    };
    const skin = mirrorWeightsCommand(target).apply({ ...base, rig }).rig.meshes[0].primitives[0].skin!;
    expect(weightOf(skin, 1, 2)).toBeCloseTo(1, 6); // Arm.R on the twin of v0
    expect(weightOf(skin, 1, 0)).toBeCloseTo(0, 6);
    expect(weightOf(skin, 4, 2)).toBeCloseTo(0.6, 6);
    expect(weightOf(skin, 4, 0)).toBeCloseTo(0.4, 6);
    expect(weightOf(skin, 4, 3)).toBeCloseTo(0, 6);
    expect(weightOf(skin, 0, 1)).toBeCloseTo(1, 6); // the left side keeps its own
    expect(Array.from(skin.weights.subarray(8, 12))).toEqual([1, 0, 0, 0]); // on the plane: unchanged
  });
});
