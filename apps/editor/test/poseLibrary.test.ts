// The pose library's commands: each one undo step; apply sets the hand-made pose (blended: the slerp's
// half-angle closed form), refusals change nothing, and the library survives the autosave.
import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import { templateSkeleton, type Quat, type Transform } from '@bonework/skeleton';
import { applyPoseCommand, deletePoseCommand, savePoseCommand } from '../src/commands/poseLibraryCommands';
import { setBonePoseCommand } from '../src/commands/poseCommands';
import { loadSession, saveSession } from '../src/files/autosave';
import { editStateOf, emptyDocument } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';

const turnZ = (deg: number): Quat => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];

function opened() {
  const store = createEditorStore();
  store
    .getState()
    .load(editStateOf({ ...emptyDocument('Humanoid'), skeleton: templateSkeleton('humanoid') }), null, null);
  store.getState().setMode('pose');
  return store;
}

const restOf = (s: ReturnType<ReturnType<typeof opened>['getState']>, bone: string): Transform =>
  s.edit.rig.skeleton.bones.find((b) => b.name === bone)!.rest;

describe('pose library commands', () => {
  it('save, apply (blended, flipped) and delete are one undo step each; undo gives the pose back', () => {
    const store = opened();
    const s = () => store.getState();
    const rest = restOf(s(), 'UpperArm.L');
    s().run(setBonePoseCommand('UpperArm.L', { ...rest, rotation: turnZ(80) }, 'pose'));
    expect(s().run(savePoseCommand(' Reach ', ['UpperArm.L'], null, 0))).toBe(true);
    expect(s().edit.rig.poseLibrary!.map((p) => p.name)).toEqual(['Reach']);
    const steps = s().history.past.length;

    s().run(setBonePoseCommand('UpperArm.L', null, 'clear'));
    s().run(applyPoseCommand('Reach', null, 0, { factor: 0.5 }));
    expect(s().history.past.length).toBe(steps + 2);
    // Half-way from rest (identity in the template) to 80° about Z: 40°.
    s().edit.pose['UpperArm.L'].rotation.forEach((x, i) => expect(x).toBeCloseTo(turnZ(40)[i], 9));

    s().run(applyPoseCommand('Reach', null, 0, { flipped: true }));
    // Mirrored in X: (x, −y, −z, w), so −80° about Z on the right arm.
    s().edit.pose['UpperArm.R'].rotation.forEach((x, i) => expect(x).toBeCloseTo(turnZ(-80)[i], 9));
    // Applying it again changes nothing and records nothing.
    const before = s().history.past.length;
    s().run(applyPoseCommand('Reach', null, 0, { flipped: true }));
    expect(s().history.past.length).toBe(before);

    s().undo();
    expect(s().edit.pose['UpperArm.R']).toBeUndefined();
    s().run(deletePoseCommand('Reach'));
    expect(s().edit.rig.poseLibrary).toEqual([]);
    s().undo();
    expect(s().edit.rig.poseLibrary!.map((p) => p.name)).toEqual(['Reach']);
  });

  it('refuses an empty name, an unknown pose and a pose of none of the selected bones, leaving the document as it was', () => {
    const store = opened();
    const s = () => store.getState();
    const edit = s().edit;
    expect(s().run(savePoseCommand('  ', ['Head'], null, 0))).toBe(false);
    expect(s().error).toMatch(/name/);
    expect(s().run(applyPoseCommand('Nope', null, 0))).toBe(false);
    expect(s().error).toMatch(/no pose "Nope"/);
    s().run(savePoseCommand('Look', ['Head'], null, 0));
    const saved = s().edit;
    expect(s().run(applyPoseCommand('Look', null, 0, { bones: new Set(['Hips']) }))).toBe(false);
    expect(s().edit).toBe(saved);
    expect(edit.rig.poseLibrary).toBeUndefined();
  });

  it('survives the autosave', async () => {
    const store = opened();
    const s = () => store.getState();
    s().run(setBonePoseCommand('Head', { ...restOf(s(), 'Head'), rotation: turnZ(15) }, 'pose'));
    s().run(savePoseCommand('Tilt', ['Head', 'Neck'], null, 0));
    await saveSession({ edit: s().edit, origin: null, lastOpened: null, dirty: true });
    const { session } = await loadSession();
    expect(session?.edit.rig.poseLibrary).toEqual(s().edit.rig.poseLibrary);
  });

  it('keeps the thumbnail taken at save with the pose, through undo and the autosave', async () => {
    const store = opened();
    const s = () => store.getState();
    const png =
      'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg==';
    s().run(savePoseCommand('Wave', ['Head'], null, 0, png));
    expect(s().edit.rig.poseLibrary![0].thumbnail).toBe(png);
    s().run(savePoseCommand('Still', ['Head'], null, 0));
    expect(s().edit.rig.poseLibrary![1].thumbnail).toBeUndefined();
    await saveSession({ edit: s().edit, origin: null, lastOpened: null, dirty: true });
    const { session } = await loadSession();
    expect(session?.edit.rig.poseLibrary![0].thumbnail).toBe(png);
    s().undo();
    s().undo();
    expect(s().edit.rig.poseLibrary).toBeUndefined();
  });
});
