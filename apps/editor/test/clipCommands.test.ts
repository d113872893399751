import { describe, expect, it } from 'vitest';
import {
  createClipCommand,
  deleteClipCommand,
  duplicateClipCommand,
  renameClipCommand,
  uniqueClipName,
} from '../src/commands/clipCommands';
import { createEditorStore } from '../src/store/store';
import { makeRig } from './fixtures';

describe('clip commands', () => {
  it('create, rename, duplicate and delete, each one undo step, with unique names', () => {
    const store = createEditorStore();
    const s = () => store.getState();
    s().load(makeRig(), null, null);
    const names = () => s().edit.rig.clips.map((c) => c.name);
    s().run(createClipCommand('Walk'));
    s().run(createClipCommand('Walk'));
    expect(names()).toEqual(['Wave', 'Walk', 'Walk.001']);
    s().run(renameClipCommand(2, 'Run'));
    s().run(renameClipCommand(1, 'Wave'));
    expect(names()).toEqual(['Wave', 'Wave.001', 'Run']);
    s().run(duplicateClipCommand(0));
    expect(names()).toEqual(['Wave', 'Wave.002', 'Wave.001', 'Run']);
    expect(s().edit.rig.clips[1].tracks).toBe(s().edit.rig.clips[0].tracks);
    s().run(deleteClipCommand(0));
    expect(names()).toEqual(['Wave.002', 'Wave.001', 'Run']);
    expect(s().edit.rig.clips[2].tracks).toEqual([]);
    for (let i = 0; i < 6; i++) s().undo();
    expect(names()).toEqual(['Wave']);
  });

  it('names copies as Blender does', () => {
    const clips = ['A', 'A.001'].map((name) => ({ name, duration: 0, tracks: [] }));
    expect(uniqueClipName(clips, 'A')).toBe('A.002');
    expect(uniqueClipName(clips, 'A.001')).toBe('A.002');
    expect(uniqueClipName(clips, 'B')).toBe('B');
  });
});
