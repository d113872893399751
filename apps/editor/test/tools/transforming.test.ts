// G / R / S in Pose mode as a tool: the mouse drives the draft; every way of ending it confirms or cancels exactly.
import { describe, expect, it } from 'vitest';
import { makeRig } from '../fixtures';
import { at, fakeSession, key } from './fakes';

function grabbing() {
  const f = fakeSession(makeRig(), 'pose');
  f.store.getState().select(['Spine']);
  f.session.pointerMove(at(400, 300));
  f.session.startTransform('grab');
  f.session.pointerMove(at(460, 280));
  return f;
}

describe('Transforming (G/R/S in Pose mode)', () => {
  it('moves the active bone with the mouse as a draft, and a left click in the view commits one undo step', () => {
    const { session, store } = grabbing();
    expect(session.deepest().id).toBe('transforming');
    const draft = store.getState().draft!;
    expect(draft.label).toBe('Grab "Spine"');
    const moved = draft.state.pose.Spine.translation;
    expect(
      Math.hypot(...moved.map((v, k) => v - store.getState().edit.rig.skeleton.bones[3].rest.translation[k])),
    ).toBeGreaterThan(0.01);
    expect(session.pointerDown(at(460, 280), true)).toBe(true);
    expect(store.getState().draft).toBeNull();
    expect(store.getState().history.past.map((e) => e.label)).toEqual(['Grab "Spine"']);
    expect(store.getState().edit.pose.Spine.translation).toEqual(moved);
    expect(session.deepest().id).toBe('pose');
  });

  it('a click outside the viewport cancels (the click goes on), with no undo step', () => {
    const { session, store } = grabbing();
    const before = store.getState().edit;
    expect(session.pointerDown(at(900, 300), false)).toBe(false);
    expect(store.getState().draft).toBeNull();
    expect(store.getState().edit).toBe(before);
    expect(store.getState().history.past).toHaveLength(0);
    expect(store.getState().status).toBe('Grab cancelled');
    // The drag is over: moving the mouse changes nothing.
    session.pointerMove(at(500, 200));
    expect(store.getState().draft).toBeNull();
  });

  it('Tab cancels and goes on (not handled); Esc cancels; a right click cancels; Enter commits', () => {
    for (const [k, handled] of [
      ['Tab', false],
      ['Escape', true],
    ] as const) {
      const { session, store } = grabbing();
      expect(Boolean(session.keyDown(key(k)))).toBe(handled);
      expect(store.getState().draft).toBeNull();
      expect(store.getState().history.past).toHaveLength(0);
    }
    const right = grabbing();
    expect(right.session.pointerDown(at(460, 280, { button: 2 }), true)).toBe(true);
    expect(right.store.getState().draft).toBeNull();
    expect(right.store.getState().history.past).toHaveLength(0);
    const enter = grabbing();
    expect(enter.session.keyDown(key('Enter'))).toBe(true);
    expect(enter.store.getState().history.past).toHaveLength(1);
  });

  it('a mode switch cancels exactly; a draft replaced elsewhere just ends the drag', () => {
    const a = grabbing();
    const before = a.store.getState().edit;
    a.store.getState().setMode('object');
    expect(a.store.getState().draft).toBeNull();
    expect(a.store.getState().edit).toBe(before);
    expect(a.session.deepest().id).toBe('object');

    const b = grabbing();
    b.store.getState().setDraft('Something else', b.store.getState().edit);
    expect(b.session.deepest().id).toBe('pose');
    expect(b.store.getState().draft?.label).toBe('Something else');
  });

  it('a mouse outside the viewport does not move the bone', () => {
    const { session, store } = grabbing();
    const shown = store.getState().draft!.state;
    session.pointerMove(at(-200, 280));
    expect(store.getState().draft!.state).toBe(shown);
  });

  it('says where G works in other modes, and needs an active bone', () => {
    const object = fakeSession(makeRig(), 'object');
    object.session.startTransform('grab');
    expect(object.store.getState().status).toMatch(/work in Pose mode/);
    const pose = fakeSession(makeRig(), 'pose');
    pose.store.getState().select([]);
    pose.session.startTransform('rotate');
    expect(pose.store.getState().status).toMatch(/Select a bone first/);
    expect(pose.session.deepest().id).toBe('pose');
  });
});
