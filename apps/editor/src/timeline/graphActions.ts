// What the graph editor's menus and shortcuts do to the selected keys: easing presets (T), handle types
// (V). Each is one undo step, none when there is no key selected.
import type { HandleType } from '@bonework/skeleton';
import { easeKeysCommand, setHandleTypeCommand, type EasingPreset } from '../commands/handleCommands';
import { editorStore } from '../store/store';
import { activeClip, selectedRefs } from './actions';
import type { KeyId } from './timelineStore';
import { timelineStore } from './timelineStore';

const idOf = (k: KeyId) => `${k.target}\u0000${k.path}\u0000${k.time}`;

/**
 * Keys set to Free whose two handles happen to be in line: the handles alone would read as aligned, so the
 * editor remembers (for this session) that a drag moves one side only. Free is not a glTF notion.
 */
const freeKeys = new Set<string>();

export const isMarkedFree = (id: KeyId) => freeKeys.has(idOf(id));

export function easeSelected(preset: EasingPreset): void {
  const active = activeClip();
  const refs = active ? selectedRefs(active.clip) : [];
  if (!active || refs.length === 0) return editorStore.getState().setStatus('Select keys to ease first');
  editorStore.getState().run(easeKeysCommand(active.index, refs, preset));
}

export function setSelectedHandleType(type: HandleType): void {
  const active = activeClip();
  const refs = active ? selectedRefs(active.clip) : [];
  if (!active || refs.length === 0) return editorStore.getState().setStatus('Select keys to set their handles first');
  if (!editorStore.getState().run(setHandleTypeCommand(active.index, refs, type))) return;
  for (const id of timelineStore.getState().selectedKeys) {
    if (type === 'free') freeKeys.add(idOf(id));
    else freeKeys.delete(idOf(id));
  }
}
