import { describe, expect, it } from 'vitest';
import { renameBoneCommand, deleteBoneCommand } from '../src/commands/boneCommands';
import { editStateOf, emptyDocument } from '../src/model/editState';
import { record, redo, undo, EMPTY_HISTORY } from '../src/store/history';
import { setBonePoseIn } from '../src/commands/poseCommands';
import { shownState } from '../src/store/documentSlice';
import { createEditorStore } from '../src/store/store';
import { makeRig } from './fixtures';

describe('history', () => {
  it('undo returns the state before, redo the state after, and a new edit clears redo', () => {
    const a = editStateOf(makeRig());
    const b = { ...a, pose: {} };
    const c = { ...a, pose: {} };
    let h = record(EMPTY_HISTORY, { label: 'ab', before: a, after: b });
    h = record(h, { label: 'bc', before: b, after: c });
    const u = undo(h, c)!;
    expect(u.state).toBe(b);
    const r = redo(u.history, b)!;
    expect(r.state).toBe(c);
    expect(record(u.history, { label: 'bx', before: b, after: a }).future).toHaveLength(0);
    expect(undo(EMPTY_HISTORY, a)).toBeNull();
    expect(redo(h, c)).toBeNull();
  });

  it('keeps at most the limit of steps, dropping the oldest', () => {
    const a = editStateOf(makeRig());
    let h = EMPTY_HISTORY;
    for (let i = 0; i < 5; i++) h = record(h, { label: `step ${i}`, before: a, after: a }, 3);
    expect(h.past.map((e) => e.label)).toEqual(['step 2', 'step 3', 'step 4']);
  });
});

describe('editor store', () => {
  it('runs a command as one undo step; undo and redo swap documents and track unsaved changes', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    const opened = store.getState().edit;
    expect(store.getState().isDirty()).toBe(false);

    expect(store.getState().run(renameBoneCommand('Spine', 'Chest'))).toBe(true);
    expect(store.getState().edit.rig.skeleton.bones[3].name).toBe('Chest');
    expect(store.getState().isDirty()).toBe(true);
    expect(store.getState().history.past).toHaveLength(1);

    store.getState().undo();
    expect(store.getState().edit).toBe(opened);
    store.getState().redo();
    expect(store.getState().edit.rig.skeleton.bones[3].name).toBe('Chest');
    store.getState().markSaved();
    expect(store.getState().isDirty()).toBe(false);
  });

  it('a refused command shows its message and leaves document and history as they were', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    const before = store.getState().edit;
    expect(store.getState().run(renameBoneCommand('Spine', 'Head'))).toBe(false);
    expect(store.getState().run(deleteBoneCommand('Body'))).toBe(false);
    expect(store.getState().edit).toBe(before);
    expect(store.getState().history.past).toHaveLength(0);
    expect(store.getState().error).toMatch(/Body/);
  });

  it('drops deleted bones from the selection, and loading a document clears history and selection', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    store.getState().select(['Head', 'Spine']);
    store.getState().run(deleteBoneCommand('Spine'));
    expect(store.getState().selection).toEqual(['Head']);
    expect(store.getState().active).toBe('Head');
    store.getState().load(makeRig(), null, null);
    expect(store.getState().selection).toEqual([]);
    expect(store.getState().history.past).toHaveLength(0);
    // A document with clips starts playing its first one.
    expect(store.getState().playback).toMatchObject({ clip: 0, playing: true });
  });

  it('"New" forgets the origin but keeps the last opened files for "Revert to saved"', () => {
    const store = createEditorStore();
    const files = { name: 'Fixture', files: [{ name: 'Fixture.glb', bytes: new Uint8Array([1, 2, 3]) }] };
    store.getState().load(makeRig(), null, files);
    store.getState().load(emptyDocument(), null, null);
    expect(store.getState().origin).toBeNull();
    expect(store.getState().lastOpened).toBe(files);
  });

  it('a draft is shown while it lasts, then becomes one undo step or leaves no trace', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    const opened = store.getState().edit;
    const pose = {
      translation: [0, 0, 0] as [number, number, number],
      rotation: [0, 0, 0, 1] as [number, number, number, number],
      scale: [2, 2, 2] as [number, number, number],
    };
    for (const scale of [1.5, 2])
      store
        .getState()
        .setDraft('Scale "Head"', setBonePoseIn(opened, 'Head', { ...pose, scale: [scale, scale, scale] }));
    expect(shownState(store.getState()).pose.Head.scale).toEqual([2, 2, 2]);
    expect(store.getState().edit).toBe(opened);
    store.getState().undo(); // ignored while dragging
    store.getState().cancelDraft();
    expect(shownState(store.getState())).toBe(opened);
    expect(store.getState().history.past).toHaveLength(0);

    store.getState().setDraft('Scale "Head"', setBonePoseIn(opened, 'Head', pose));
    store.getState().commitDraft();
    expect(store.getState().draft).toBeNull();
    expect(store.getState().edit.pose.Head.scale).toEqual([2, 2, 2]);
    expect(store.getState().history.past.map((e) => e.label)).toEqual(['Scale "Head"']);
    store.getState().undo();
    expect(store.getState().edit).toBe(opened);
  });

  it('UI state changes never touch the document or the history', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    const before = store.getState().edit;
    store.getState().setMode('pose');
    store.getState().selectAll();
    store.getState().setView({ wireframe: true });
    store.getState().togglePlay();
    expect(store.getState().edit).toBe(before);
    expect(store.getState().history.past).toHaveLength(0);
    expect(store.getState().selection).toHaveLength(6);
  });
});

describe('mode and playback follow the document', () => {
  const unrigged = () => {
    const rig = makeRig();
    return { ...rig, skins: [], clips: [], instances: rig.instances.map((i) => ({ ...i, skin: -1 })) };
  };

  it('a rigged or animated file opens in Object mode playing its first clip; an unrigged one or New in Edit, not playing', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    expect(store.getState().mode).toBe('object');
    expect(store.getState().playback).toEqual({ clip: 0, time: 0, playing: true });
    store.getState().setMode('pose');

    store.getState().load(unrigged(), null, null);
    expect(store.getState().mode).toBe('edit');
    expect(store.getState().playback.playing).toBe(false);

    // Rigid animation without a skin (AnimatedCube, BoxAnimated) is there to be watched: Object mode, playing.
    store.getState().load({ ...unrigged(), clips: makeRig().clips }, null, null);
    expect(store.getState().mode).toBe('object');
    expect(store.getState().playback.playing).toBe(true);

    store.getState().setMode('weight-paint');
    store.getState().load(emptyDocument(), null, null);
    expect(store.getState().mode).toBe('edit');

    store.getState().setMode('pose');
    store.getState().load(makeRig(), null, null);
    expect(store.getState().mode).toBe('object'); // not the Pose mode of the document before
  });

  it('entering Edit mode stops the clip, and Play there is refused with a reason', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    store.getState().setPlayback({ time: 0.5 });
    store.getState().setMode('edit');
    expect(store.getState().playback).toEqual({ clip: 0, time: 0.5, playing: false });
    store.getState().togglePlay();
    expect(store.getState().playback.playing).toBe(false);
    expect(store.getState().status).toMatch(/choose Object or Pose mode to play/);
    store.getState().setMode('pose');
    store.getState().togglePlay();
    expect(store.getState().playback.playing).toBe(true);
  });
});
