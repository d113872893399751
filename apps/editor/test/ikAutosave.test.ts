// IK chains survive the autosave: saved with the document, read back after a reload, edits included.
import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import { edits } from '@bonework/skeleton';
import { loadSession, saveSession } from '../src/files/autosave';
import { editStateOf, emptyDocument } from '../src/model/editState';

describe('autosave of IK chains', () => {
  it('keeps the template chains, a pin and an FK switch across a reload', async () => {
    let rig = edits.applyTemplate(emptyDocument('Figure'), 'humanoid', { min: [-1, 0, -1], max: [1, 1.8, 1] });
    rig = edits.setIkPin(rig, 'Foot.L', { position: [0.1, 0.07, 0.02], rotation: [0, 0, 0, 1] });
    rig = edits.setIkMode(rig, 'Hand.R', false);
    await saveSession({ edit: editStateOf(rig), origin: null, lastOpened: null, dirty: true });
    const { session } = await loadSession();
    expect(session?.edit.rig.ikChains).toEqual(rig.ikChains);
    expect(session?.edit.rig.ikChains?.length).toBe(5);
  });
});
