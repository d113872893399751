// The session itself: it keeps the runtime on the document shown, routes events to the active tool, and leaving it
// cancels a modal tool.
import { describe, expect, it } from 'vitest';
import { paintSettings } from '../../src/paint/paintSettings';
import { makeRig } from '../fixtures';
import { at, fakeSession, key } from './fakes';

describe('ViewportSession', () => {
  it('draws on demand and builds the runtime of the document shown', () => {
    const { session, store, renderer, flush } = fakeSession(makeRig(), 'object');
    expect(session.rig).toBe(store.getState().edit.rig);
    expect(renderer.render).toHaveBeenCalledTimes(1);
    store.getState().select(['Hip']);
    flush();
    expect(renderer.render).toHaveBeenCalledTimes(2);
    expect(renderer.setDocument).toHaveBeenCalledTimes(1); // a selection uploads nothing
  });

  it('a press right after a document opens acts on that document, not the one still on screen', () => {
    const { session, store, picker } = fakeSession(makeRig(), 'object');
    const opened = makeRig();
    store.getState().load(opened, null, null);
    session.pointerDown(at(400, 300), true);
    session.pointerUp(at(400, 300));
    expect(session.rig).toBe(store.getState().edit.rig);
    expect(picker.pickBone).toHaveBeenLastCalledWith(400, 300, session.runtime);
  });

  it('one tool path is active: a mode switch enters that mode, dispose cancels a modal tool', () => {
    const f = fakeSession(makeRig(), 'weight-paint');
    expect(f.session.deepest().id).toBe('weight-paint');
    f.session.keyDown(key('f'));
    f.session.pointerMove(at(50, 0));
    expect(f.session.modal).toBe(true);
    f.session.dispose();
    expect(paintSettings.getState().radiusPx).toBe(40);
    expect(f.session.root.current).toBeNull();
  });
});
