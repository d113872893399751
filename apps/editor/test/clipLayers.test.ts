// Clip layers are the user's work: each change one undo step, autosaved and read back checked, kept true when a
// clip is deleted, and cleared by the bake that holds them (in the same step). The viewport poses by them: the
// oracle is the runtime's own layered evaluation, set up by hand, and a plain evaluation where they are gone.
import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import { createClip, edits } from '@bonework/skeleton';
import { deleteBoneIn, renameBoneIn } from '../src/commands/boneCommands';
import { bakeIkIn } from '../src/commands/ikCommands';
import { ikPinIn, ikPoseIn } from '../src/ik/ikPose';
import { editStateOf, emptyDocument } from '../src/model/editState';
import { clipFromCompact, RigRuntime, SerializeError, type RigDocument, type RuntimeLayer } from '@bonework/skeleton';
import { deleteClipCommand } from '../src/commands/clipCommands';
import { loadSession, saveSession } from '../src/files/autosave';
import { readSessionRecords, RECORD_VERSION } from '../src/files/sessionRecord';
import { bakeLayersCommand, layersOf, setLayersCommand } from '../src/timeline/layers';
import { readLayers } from '../src/timeline/layersRecord';
import { makeRig } from './fixtures';
import { fakeSession } from './tools/fakes';

function rigWithNod(): RigDocument {
  const rig = makeRig();
  const nod = clipFromCompact('Nod', {
    Head: {
      rotation: [
        [0, [0, 0, 0, 1]],
        [1, [Math.sin(0.3), 0, 0, Math.cos(0.3)]],
      ],
    },
  });
  return { ...rig, clips: [...rig.clips, nod, { ...nod, name: 'Nod 2' }] };
}

const LAYER: RuntimeLayer = { clip: 1, mode: 'additive', weight: 0.5, mask: null };

describe('clip layers', () => {
  it('are one undo step per change, drawn by the viewport, and gone again on undo', () => {
    const rig = rigWithNod();
    const f = fakeSession(rig, 'object');
    const s = () => f.store.getState();
    s().setPlayback({ clip: 0, time: 0.5, playing: false });
    expect(s().run(setLayersCommand('Add layer', [LAYER]))).toBe(true);
    expect(s().history.past.length).toBe(1);
    expect(s().edit.rig).toBe(rig); // the rig (what export writes) is untouched
    f.flush();
    const layered = new RigRuntime(rig).evaluateLayered(0, [LAYER], 0.5);
    expect(Array.from(f.session.runtime!.pose.rotations)).toEqual(Array.from(layered.pose.rotations));
    // The same list again is no step.
    expect(s().run(setLayersCommand('Add layer', layersOf(s().edit)))).toBe(true);
    expect(s().history.past.length).toBe(1);

    s().undo();
    expect(layersOf(s().edit)).toEqual([]);
    f.flush();
    const plain = new RigRuntime(rig).evaluate(0, 0.5);
    expect(Array.from(f.session.runtime!.pose.rotations)).toEqual(Array.from(plain.pose.rotations));
    s().redo();
    expect(layersOf(s().edit)).toEqual([LAYER]);
  });

  it('a weight drag is a draft shown live until committed as one step', () => {
    const f = fakeSession(rigWithNod(), 'object');
    const s = () => f.store.getState();
    s().run(setLayersCommand('Add layer', [LAYER]));
    for (const weight of [0.6, 0.7, 0.8])
      s().setDraft('Layer 1 weight', { ...s().edit, layers: [{ ...LAYER, weight }] });
    expect(layersOf(s().edit)[0].weight).toBe(0.5);
    s().commitDraft();
    expect(layersOf(s().edit)[0].weight).toBe(0.8);
    expect(s().history.past.length).toBe(2);
  });

  it('reopen from the autosave', async () => {
    const f = fakeSession(rigWithNod(), 'object');
    const s = () => f.store.getState();
    const layers: RuntimeLayer[] = [LAYER, { clip: 2, mode: 'override', weight: 1, mask: ['Head'] }];
    s().run(setLayersCommand('Add layer', layers));
    await saveSession({ edit: s().edit, origin: null, lastOpened: null, dirty: true });
    const { session } = await loadSession();
    expect(session?.edit.layers).toEqual(layers);
  });

  it('a stored layer list is checked field by field, naming the wrong one', () => {
    const path = (layers: unknown) => {
      try {
        readLayers(layers, 'edit.layers');
      } catch (e) {
        return e instanceof SerializeError ? e.path : 'other';
      }
      return 'none';
    };
    expect(path([LAYER])).toBe('none');
    expect(path([{ ...LAYER, weight: 2 }])).toBe('edit.layers[0].weight');
    expect(path([LAYER, { ...LAYER, mode: 'multiply' }])).toBe('edit.layers[1].mode');
    expect(path([{ ...LAYER, clip: -1 }])).toBe('edit.layers[0].clip');
    expect(path([{ ...LAYER, mask: ['Head', 3] }])).toBe('edit.layers[0].mask[1]');
    expect(path({})).toBe('edit.layers');
    // And the session reader uses it: a damaged list sets the record aside instead of half-restoring it.
    const record = {
      version: RECORD_VERSION,
      edit: { rig: rigWithNod(), pose: {}, layers: [{ clip: 'x' }] },
      dirty: true,
    };
    expect(() => readSessionRecords(record, undefined)).toThrow(/edit\.layers\[0\]\.clip/);
  });

  it('follow their clips when a clip is deleted, and the bake clears the layers it holds in its own step', () => {
    const f = fakeSession(rigWithNod(), 'object');
    const s = () => f.store.getState();
    s().run(setLayersCommand('Add layer', [LAYER, { ...LAYER, clip: 2 }]));
    s().run(deleteClipCommand(1));
    expect(layersOf(s().edit)).toEqual([{ ...LAYER, clip: 1 }]); // "Nod 2" is clip 1 now
    expect(s().edit.rig.clips[1].name).toBe('Nod 2');

    const steps = s().history.past.length;
    expect(s().run(bakeLayersCommand(0, layersOf(s().edit), 24))).toBe(true);
    expect(layersOf(s().edit)).toEqual([]);
    expect(s().history.past.length).toBe(steps + 1);
    s().undo();
    expect(layersOf(s().edit)).toEqual([{ ...LAYER, clip: 1 }]);
  });

  it('survive the bone and IK edits, and a bone rename renames them in a layer mask', () => {
    const figure = edits.applyTemplate(emptyDocument('Figure'), 'humanoid', { min: [-1, 0, -0.3], max: [1, 1.8, 0.3] });
    const rig = { ...figure, clips: [createClip('Still', [], 1), createClip('Wave', [], 1)] };
    const masked: RuntimeLayer = { clip: 1, mode: 'override', weight: 1, mask: ['UpperArm.L', 'LowerArm.L'] };
    const state = { ...editStateOf(rig), layers: [LAYER, masked] };

    const renamed = renameBoneIn(state, 'UpperArm.L', 'Arm.L');
    expect(layersOf(renamed)).toEqual([LAYER, { ...masked, mask: ['Arm.L', 'LowerArm.L'] }]);
    expect(layersOf(renameBoneIn(state, 'Head', 'Skull'))).toBe(state.layers); // no mask names it: the same list
    expect(layersOf(deleteBoneIn(state, 'Toe.L'))).toBe(state.layers);
    const dragged = ikPoseIn(state, 0, 0, 'Hand.L', [0.45, 1.1, 0.25]);
    expect(dragged).not.toBe(state);
    expect(layersOf(dragged)).toBe(state.layers);
    const pinned = ikPinIn(state, 0, 0, 'Foot.L', true);
    expect(layersOf(pinned)).toBe(state.layers);
    expect(layersOf(bakeIkIn(pinned, 0, 0, 1, 24))).toBe(state.layers);
  });
});
