import { describe, expect, it } from 'vitest';
import type { Quat, Transform } from '@bonework/skeleton';
import {
  clearPoseChannelIn,
  clipPosesBones,
  nothingToClearMessage,
  setBonePoseCommand,
} from '../src/commands/poseCommands';
import { clearPoseChannel } from '../src/keyboard/clearPose';
import { createEditorStore } from '../src/store/store';
import { editStateOf } from '../src/model/editState';
import { makeRig } from './fixtures';

const turnZ = (deg: number): Quat => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];

function opened() {
  const store = createEditorStore();
  store.getState().load(makeRig(), null, null);
  store.getState().setPlayback({ playing: false, time: 0.5 });
  store.getState().setMode('pose');
  return store;
}

describe('clear location / rotation / scale (Alt+G / Alt+R / Alt+S)', () => {
  it('clears one channel of the hand-made pose back to rest, as one undo step; the other channels stay', () => {
    const store = opened();
    const s = () => store.getState();
    const rest = s().edit.rig.skeleton.bones[5].rest; // Leg: the clip does not move it
    const posed: Transform = { translation: [1, 2, 3], rotation: turnZ(40), scale: [2, 2, 2] };
    s().run(setBonePoseCommand('Leg', posed));
    s().select(['Leg']);
    const steps = s().history.past.length;
    clearPoseChannel(s(), 'translation');
    expect(s().edit.pose.Leg).toEqual({ ...posed, translation: rest.translation });
    expect(s().history.past.length).toBe(steps + 1);
    expect(s().status).toBe('Clear location of "Leg"');
    clearPoseChannel(s(), 'rotation');
    clearPoseChannel(s(), 'scale');
    // Nothing hand-made is left, so the bone has no override at all.
    expect(s().edit.pose.Leg).toBeUndefined();
    s().undo();
    expect(s().edit.pose.Leg.scale).toEqual([2, 2, 2]);
  });

  it('clears to what the clip gives at the playhead, and drops the override once it matches the clip', () => {
    const state = editStateOf(makeRig());
    const rest = state.rig.skeleton.bones[3].rest; // Spine: the clip turns it 0° → 30°
    const handMade = { ...state, pose: { Spine: { ...rest, rotation: turnZ(90) } } };
    const cleared = clearPoseChannelIn(handMade, ['Spine'], 'rotation', 0, 0.5);
    expect(cleared.pose.Spine).toBeUndefined();
    // Without the clip, the rotation goes back to rest and the rest of the (identical) pose is dropped too.
    expect(clearPoseChannelIn(handMade, ['Spine'], 'rotation', null, 0).pose.Spine).toBeUndefined();
    // A channel with nothing hand-made in it changes nothing: no undo step is recorded for it.
    expect(clearPoseChannelIn(handMade, ['Spine'], 'scale', 0, 0.5)).toBe(handMade);
  });

  it('says in the status bar that the clip sets a pose it does not clear, and changes nothing', () => {
    const store = opened();
    const s = () => store.getState();
    s().select(['Spine']);
    const before = s().edit;
    clearPoseChannel(s(), 'rotation');
    expect(s().edit).toBe(before);
    expect(s().status).toBe(
      'No hand-made rotation to clear: the clip "Wave" sets the rotation of "Spine". Edit its keys on the timeline.',
    );
    clearPoseChannel(s(), 'translation');
    expect(s().status).toBe('No hand-made location to clear: "Spine" is at its rest location.');
    expect(nothingToClearMessage(before, ['Spine', 'Head'], 'rotation', 0)).toContain('sets the rotation of 2 bones');
  });

  it('asks for Pose mode and for a selected bone', () => {
    const store = opened();
    const s = () => store.getState();
    clearPoseChannel(s(), 'scale');
    expect(s().status).toBe('Select a bone first (click it in the outliner or the viewport)');
    s().setMode('object');
    s().select(['Leg']);
    clearPoseChannel(s(), 'scale');
    expect(s().status).toBe('Clear scale works in Pose mode: choose the Pose tab');
  });

  it('knows when the clip poses the bones (Reset pose then says why it has nothing to reset)', () => {
    const state = editStateOf(makeRig());
    expect(clipPosesBones(state, 0)).toBe(true);
    expect(clipPosesBones(state, null)).toBe(false);
  });
});
