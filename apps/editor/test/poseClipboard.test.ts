import { describe, expect, it } from 'vitest';
import {
  absolutePose,
  createSkeleton,
  relativePose,
  restWorldMatrices,
  templateSkeleton,
  type Quat,
  type Skeleton,
  type Transform,
} from '@bonework/skeleton';
import { copyPoseOf, mirrorSelection, pastePoseIn } from '../src/commands/poseClipboard';
import { setBonePoseCommand } from '../src/commands/poseCommands';
import { copyPose, pastePose, selectMirror } from '../src/keyboard/poseTools';
import { editStateOf, emptyDocument, type EditState } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';

const turnZ = (deg: number): Quat => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];
const delta = (rotation: Quat): Transform => ({ translation: [0, 0, 0], rotation, scale: [1, 1, 1] });
const restOf = (state: EditState, bone: string) => state.rig.skeleton.bones.find((b) => b.name === bone)!.rest;

function humanoid(): EditState {
  return editStateOf({ ...emptyDocument('Humanoid'), skeleton: templateSkeleton('humanoid') });
}

/** World joint positions with the hand-made pose applied (an independent walk over the rest pass). */
function joints(state: EditState): Map<string, [number, number, number]> {
  const posed: Skeleton = {
    bones: state.rig.skeleton.bones.map((b) => ({ ...b, rest: state.pose[b.name] ?? b.rest })),
  };
  const w = restWorldMatrices(posed);
  return new Map(posed.bones.map((b, i) => [b.name, [w[16 * i + 12], w[16 * i + 13], w[16 * i + 14]]]));
}

function opened(state: EditState) {
  const store = createEditorStore();
  store.getState().load(state, null, null);
  store.getState().setMode('pose');
  return store;
}

describe('copy pose, paste pose, paste flipped', () => {
  it('pastes the left arm flipped onto the right: the right arm becomes its mirror image, one undo step', () => {
    const store = opened(humanoid());
    const s = () => store.getState();
    const arm = absolutePose(restOf(s().edit, 'UpperArm.L'), delta(turnZ(-45)));
    s().run(setBonePoseCommand('UpperArm.L', arm));
    s().select(['UpperArm.L']);
    copyPose(s());
    expect(s().status).toBe('Copied the pose of "UpperArm.L"');
    const steps = s().history.past.length;
    pastePose(s(), true);
    expect(s().history.past.length).toBe(steps + 1);
    expect(s().status).toBe('Paste flipped pose onto "UpperArm.R"');
    // Z −45 about the left arm's rest frame is Z +45 about the right one's.
    const right = relativePose(restOf(s().edit, 'UpperArm.R'), s().edit.pose['UpperArm.R']);
    right.rotation.forEach((v, i) => expect(v).toBeCloseTo(turnZ(45)[i], 12));
    const at = joints(s().edit);
    for (const stem of ['LowerArm', 'Hand']) {
      const [x, y, z] = at.get(`${stem}.L`)!;
      const mirrored = at.get(`${stem}.R`)!;
      [-x, y, z].forEach((v, i) => expect(mirrored[i]).toBeCloseTo(v, 6));
    }
    expect(at.get('Hand.L')![1]).toBeLessThan(at.get('UpperArm.L')![1] - 0.1); // the arm did come down
    // Pasting again changes nothing and records nothing.
    pastePose(s(), true);
    expect(s().history.past.length).toBe(steps + 1);
    expect(s().status).toContain('changes nothing');
    s().undo();
    expect(s().edit.pose['UpperArm.R']).toBeUndefined();
  });

  it('paste pose puts the copied values (relative to rest) on bones of the same name; an unchanged paste is no step', () => {
    const state = humanoid();
    const posed = { ...state, pose: { Spine: absolutePose(restOf(state, 'Spine'), delta(turnZ(30))) } };
    const clipboard = copyPoseOf(posed, ['Spine', 'Nobody'], null, 0);
    expect(Object.keys(clipboard.poses)).toEqual(['Spine']);
    expect(pastePoseIn(posed, clipboard, false, null, 0)).toBe(posed);
    const pasted = pastePoseIn(state, clipboard, false, null, 0);
    expect(pasted.pose.Spine).toEqual(posed.pose.Spine);
    // A centre bone flips onto itself: Z +30 becomes Z −30.
    const flipped = pastePoseIn(state, clipboard, true, null, 0);
    relativePose(restOf(state, 'Spine'), flipped.pose.Spine).rotation.forEach((v, i) =>
      expect(v).toBeCloseTo(turnZ(-30)[i], 12),
    );
  });

  it('bones with other rests (imported, mirrored rest frames): the same values bend each about its own frame', () => {
    // An arm turned 30° about Y at rest, and its twin with the mirrored rest frame (x, −y, −z, w).
    const tilt: Quat = [0, Math.sin(Math.PI / 12), 0, Math.cos(Math.PI / 12)];
    const skeleton = createSkeleton([
      { name: 'Root', parent: null },
      { name: 'Arm.L', parent: 'Root', rest: { translation: [0.2, 1, 0], rotation: tilt, scale: [1, 1, 1] } },
      {
        name: 'Arm.R',
        parent: 'Root',
        rest: { translation: [-0.2, 1, 0], rotation: [0, -tilt[1], 0, tilt[3]], scale: [1, 1, 1] },
      },
      { name: 'Hand.L', parent: 'Arm.L', rest: { translation: [0.3, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
      {
        name: 'Hand.R',
        parent: 'Arm.R',
        rest: { translation: [-0.3, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] },
      },
    ]);
    const state = editStateOf({ ...emptyDocument(), skeleton });
    const left = { ...state, pose: { 'Arm.L': absolutePose(restOf(state, 'Arm.L'), delta(turnZ(-45))) } };
    const both = pastePoseIn(left, copyPoseOf(left, ['Arm.L'], null, 0), true, null, 0);
    const at = joints(both);
    const [x, y, z] = at.get('Hand.L')!;
    [-x, y, z].forEach((v, i) => expect(at.get('Hand.R')![i]).toBeCloseTo(v, 6));
  });

  it('says why it does nothing: outside Pose mode, with nothing selected or copied', () => {
    const store = opened(humanoid());
    const s = () => store.getState();
    copyPose(s());
    expect(s().status).toBe('Select the bones to copy first (click them in the outliner or the viewport)');
    pastePose(s(), false);
    expect(s().status).toBe('Nothing to paste: copy a pose first (Ctrl+C)');
    s().setMode('object');
    s().select(['Hips']);
    copyPose(s());
    expect(s().status).toBe('Copy pose works in Pose mode: choose the Pose tab');
    expect(s().poseClipboard).toBeNull();
  });
});

describe('select mirror', () => {
  it('selects the .L/.R twins; an unsided bone stays', () => {
    const { skeleton } = humanoid().rig;
    expect(mirrorSelection(skeleton, ['UpperArm.L', 'Hips', 'Foot.R'], 'UpperArm.L')).toEqual({
      selection: ['UpperArm.R', 'Hips', 'Foot.L'],
      active: 'UpperArm.R',
    });
    const store = opened(humanoid());
    store.getState().select(['Hand.R']);
    const steps = store.getState().history.past.length;
    selectMirror(store.getState());
    expect(store.getState().selection).toEqual(['Hand.L']);
    expect(store.getState().active).toBe('Hand.L');
    expect(store.getState().history.past.length).toBe(steps); // selection is no edit
  });
});
