// G / R on a joint in Edit mode, and E (extrude, then move): one draft, one undo step, cancelled exactly.
import { describe, expect, it } from 'vitest';
import { makeRig } from '../fixtures';
import { at, fakeSession, key } from './fakes';

function moving(extrude = false) {
  const f = fakeSession(makeRig(), 'edit');
  f.store.getState().select(['Head']);
  f.session.pointerMove(at(400, 300));
  f.session.startTransform('grab', extrude);
  f.session.pointerMove(at(440, 300));
  return f;
}

describe('MovingJoint (G / R / E in Edit mode)', () => {
  it('G moves the joint at rest; Enter commits one undo step', () => {
    const f = moving();
    const before = f.store.getState().edit.rig.skeleton.bones.find((b) => b.name === 'Head')!.rest;
    expect(f.store.getState().draft?.label).toBe('Move "Head"');
    f.session.keyDown(key('Enter'));
    const after = f.store.getState().edit.rig.skeleton.bones.find((b) => b.name === 'Head')!.rest;
    expect(after.translation).not.toEqual(before.translation);
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Move "Head"']);
  });

  it('E extrudes a child that follows the mouse; Esc drops both', () => {
    const f = moving(true);
    const draft = f.store.getState().draft!;
    expect(draft.label).toBe('Extrude "Bone" from "Head"');
    expect(draft.state.rig.skeleton.bones.some((b) => b.name === 'Bone')).toBe(true);
    const before = f.store.getState().edit;
    f.session.keyDown(key('Escape'));
    expect(f.store.getState().edit).toBe(before);
    expect(f.store.getState().edit.rig.skeleton.bones.some((b) => b.name === 'Bone')).toBe(false);
    expect(f.store.getState().status).toBe('Extrude "Bone" from "Head" cancelled');
  });

  it('S says it works in Pose mode; G needs a bone that can move', () => {
    const f = fakeSession(makeRig(), 'edit');
    f.store.getState().select(['Head']);
    f.session.startTransform('scale');
    expect(f.store.getState().status).toMatch(/Scale works in Pose mode/);
    f.store.getState().select(['Body']); // the mesh's node is not a bone to move
    f.session.startTransform('grab');
    expect(f.store.getState().status).toMatch(/Select a bone first/);
    expect(f.session.deepest().id).toBe('edit');
  });

  it('a joint dropped onto its parent’s joint is refused until moved away', () => {
    const f = fakeSession(makeRig(), 'edit');
    f.store.getState().select(['Head']);
    // Looking down -Z at Head's joint, Spine's is at the same depth: a mouse offset on screen is the same in the world.
    Object.assign(f.camera, { yaw: 0, pitch: 0 });
    const head = f.session.runtime!.pose.world.subarray(16 * 4 + 12, 16 * 4 + 15);
    for (let k = 0; k < 3; k++) f.camera.target[k] = head[k];
    f.camera.update();
    f.session.pointerMove(at(400, 300));
    f.session.startTransform('grab');
    const [sx, sy] = f.session.toScreen(f.session.runtime!.pose.world.slice(16 * 3 + 12, 16 * 3 + 15));
    const [hx, hy] = f.session.toScreen(f.session.runtime!.pose.world.slice(16 * 4 + 12, 16 * 4 + 15));
    f.session.pointerMove(at(400 + sx - hx, 300 + sy - hy));
    f.session.keyDown(key('Enter'));
    expect(f.store.getState().status).toMatch(/is on the joint of "Spine"/);
    expect(f.session.deepest().id).toBe('movingJoint');
    f.session.keyDown(key('Escape'));
    expect(f.store.getState().history.past).toHaveLength(0);
  });
});
