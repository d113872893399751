// Spring bone commands: marking a chain from a root bone, changing a setting and unmarking are one undo step
// each; a refusal (no bone below, a bone already in a chain, a drag over 1) shows its message and changes
// nothing; the marks survive the autosave.
import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import { edits, templateSkeleton } from '@bonework/skeleton';
import {
  markSpringChainCommand,
  setSpringSettingCommand,
  unmarkSpringChainCommand,
} from '../src/commands/springCommands';
import { loadSession, saveSession } from '../src/files/autosave';
import { editStateOf, emptyDocument } from '../src/model/editState';
import { createEditorStore } from '../src/store/store';

function opened() {
  let rig = { ...emptyDocument('Humanoid'), skeleton: templateSkeleton('humanoid') };
  rig = edits.addBone(rig, { name: 'Tail1', parent: 'Hips', head: [0, 0.9, -0.1] });
  rig = edits.addBone(rig, { name: 'Tail2', parent: 'Tail1', head: [0, 0.8, -0.3] });
  rig = edits.addBone(rig, { name: 'Tail3', parent: 'Tail2', head: [0, 0.7, -0.5] });
  const store = createEditorStore();
  store.getState().load(editStateOf(rig), null, null);
  store.getState().setMode('pose');
  return store;
}

describe('spring bone commands', () => {
  it('mark, set and unmark are one undo step each; refusals change nothing and say why', async () => {
    const store = opened();
    const s = () => store.getState();
    const steps = s().history.past.length;
    expect(s().run(markSpringChainCommand('Tail1'))).toBe(true);
    expect(s().edit.rig.springChains!.map((c) => [c.name, c.bones])).toEqual([['Tail1', ['Tail1', 'Tail2', 'Tail3']]]);
    expect(s().run(setSpringSettingCommand('Tail1', 'dragForce', 0.25))).toBe(true);
    expect(s().edit.rig.springChains![0].dragForce).toBe(0.25);
    expect(s().history.past.length).toBe(steps + 2);
    // The same value again is no step.
    s().run(setSpringSettingCommand('Tail1', 'dragForce', 0.25));
    expect(s().history.past.length).toBe(steps + 2);

    const before = s().edit;
    expect(s().run(setSpringSettingCommand('Tail1', 'dragForce', 2))).toBe(false);
    expect(s().error).toMatch(/dragForce must be between 0 and 1/);
    expect(s().run(markSpringChainCommand('Tail2'))).toBe(false);
    expect(s().error).toMatch(/"Tail2" is already in the spring chain "Tail1"/);
    expect(s().run(markSpringChainCommand('Tail3'))).toBe(false);
    expect(s().error).toMatch(/"Tail3" has no bone below it/);
    expect(s().edit).toBe(before);

    // Kept by the autosave.
    await saveSession({ edit: s().edit, origin: null, lastOpened: null, dirty: true });
    const { session } = await loadSession();
    expect(session?.edit.rig.springChains).toEqual(s().edit.rig.springChains);

    s().run(unmarkSpringChainCommand('Tail1'));
    expect(s().edit.rig.springChains).toEqual([]);
    s().undo();
    s().undo();
    expect(s().edit.rig.springChains![0].dragForce).toBe(0.5);
    s().redo();
    expect(s().edit.rig.springChains![0].dragForce).toBe(0.25);
  });
});
