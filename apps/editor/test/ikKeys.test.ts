// Keying IK poses: an IK pose is ordinary rotation keys (Insert keyframe, Auto key); Bake IK is one undo step.
import { describe, expect, it } from 'vitest';
import { createClip, edits, RigRuntime, type RigDocument } from '@bonework/skeleton';
import { bakeIkCommand, setIkPinCommand } from '../src/commands/ikCommands';
import { insertKeyframeIn } from '../src/commands/keyCommands';
import { setBonePoseCommand } from '../src/commands/poseCommands';
import { ikPoseIn, posed } from '../src/ik/ikPose';
import { editStateOf, emptyDocument } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';
import { timelineStore } from '../src/timeline/timelineStore';

const figure = (): RigDocument =>
  edits.applyTemplate(emptyDocument('Figure'), 'humanoid', { min: [-1, 0, -0.3], max: [1, 1.8, 0.3] });
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const handAt = (rig: RigDocument, clip: number, time: number) => {
  const r = new RigRuntime(rig).evaluate(clip, time);
  return r.pose.worldViews[r.layout.indexOf('Hand.L')].subarray(12, 15);
};

describe('keying an IK pose', () => {
  it('Insert keyframe writes rotation keys that put the hand on the IK target at that time', () => {
    const target = [0.45, 1.1, 0.25];
    const state = ikPoseIn(editStateOf(figure()), null, 0, 'Hand.L', target);
    const keyed = insertKeyframeIn(state, null, 0.5, ['UpperArm.L', 'LowerArm.L', 'Hand.L'], 'rotation');
    const clip = keyed.rig.clips[0];
    expect(clip.tracks.map((t) => `${t.target} ${t.path}`).sort()).toEqual([
      'Hand.L rotation',
      'LowerArm.L rotation',
      'UpperArm.L rotation',
    ]);
    expect(keyed.pose).toEqual({}); // the keys reproduce the pose: the bones follow their keys
    expect(dist(handAt(keyed.rig, 0, 0.5), target)).toBeLessThan(1e-4);
  });

  it('Auto key keys the bones an IK drag turned, in the same undo step', () => {
    const store = createEditorStore();
    store.getState().load(figure(), null, null);
    store.getState().setMode('pose');
    timelineStore.setState({ autoKey: true });
    try {
      const target = [0.4, 1.0, 0.2];
      store.getState().run({ label: 'IK "Hand.L"', apply: (s) => ikPoseIn(s, null, 0, 'Hand.L', target) });
      const s = store.getState();
      expect(s.history.past).toHaveLength(1);
      expect(s.edit.rig.clips[0].tracks.map((t) => t.target).sort()).toEqual(['LowerArm.L', 'UpperArm.L']);
      expect(dist(handAt(s.edit.rig, 0, 0), target)).toBeLessThan(1e-4);
    } finally {
      timelineStore.setState({ autoKey: false });
    }
  });
});

describe('Bake IK in the editor', () => {
  it('is one undo step: keys per frame for the pinned leg, its hand-set pose dropped; undo restores', () => {
    let rig = figure();
    const y = rig.skeleton.bones.find((b) => b.name === 'Hips')!.rest.translation[1];
    const hips = {
      target: 'Hips',
      path: 'translation' as const,
      interpolation: 'LINEAR' as const,
      times: Float32Array.of(0, 1),
      values: Float32Array.of(0, y - 0.05, 0, 0.03, y - 0.15, 0.08),
    };
    rig = { ...rig, clips: [createClip('Bob', [hips])] };
    const store = createEditorStore();
    store.getState().load(rig, null, null);
    store.getState().setMode('pose');
    store.getState().setPlayback({ clip: 0, time: 0, playing: false });
    // Pinned where it stands at rest (a leg at full stretch is only approached, softly: the hips go lower).
    store.getState().run(setIkPinCommand('Foot.L', true, null, 0));
    const planted = Array.from(
      (() => {
        const p = posed(store.getState().edit, null, 0)!;
        return p.runtime.pose.worldViews[p.runtime.layout.indexOf('Foot.L')].subarray(12, 15);
      })(),
    );
    // A hand-set hips pose: the pin holds the foot through hand-set leg rotations.
    const hipsRest = rig.skeleton.bones.find((b) => b.name === 'Hips')!.rest;
    store.getState().run(setBonePoseCommand('Hips', { ...hipsRest, translation: [0, y - 0.1, 0] }));
    expect(Object.keys(store.getState().edit.pose).sort()).toEqual(['Foot.L', 'Hips', 'LowerLeg.L', 'UpperLeg.L']);
    const before = store.getState().edit;
    expect(store.getState().run(bakeIkCommand(0, 0, 1, 24))).toBe(true);
    const after = store.getState().edit;
    expect(store.getState().history.past.at(-1)?.label).toBe('Bake IK 0.00–1.00 s');
    expect(Object.keys(after.pose).filter((b) => b.endsWith('Leg.L') || b === 'Foot.L')).toEqual([]);
    for (let f = 0; f <= 24; f += 3) {
      const r = new RigRuntime(after.rig).evaluate(0, f / 24);
      expect(dist(r.pose.worldViews[r.layout.indexOf('Foot.L')].subarray(12, 15), planted)).toBeLessThan(1e-5);
    }
    store.getState().undo();
    expect(store.getState().edit).toBe(before);
    // Nothing pinned: refused with the reason, nothing changed.
    store.getState().run(setIkPinCommand('Foot.L', false, 0, 0));
    const unpinned = store.getState().edit;
    expect(store.getState().run(bakeIkCommand(0, 0, 1, 24))).toBe(false);
    expect(store.getState().error).toMatch(/pin a hand or foot/);
    expect(store.getState().edit).toBe(unpinned);
  });
});
