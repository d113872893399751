// Keyboard shortcuts, as Blender users know them. The list drives both the handler and the help panel.
import { deleteBoneCommand } from '../commands/boneCommands';
import type { Command } from '../commands/command';
import type { EditState } from '../model/editState';
import { openInsertMenu, timelineArrow } from '../timeline/actions';
import { editorStore } from '../store/store';
import { viewportBridge } from '../viewport/viewportBridge';
import { clearPoseChannel } from './clearPose';
import { copyPose, pastePose, selectMirror } from './poseTools';
import { isTypingInField } from './typing';
import type { PoseChannel } from '../commands/poseCommands';

export interface Shortcut {
  /** As shown in the help panel. */
  readonly keys: string;
  readonly action: string;
}

export const SHORTCUTS: readonly Shortcut[] = [
  { keys: 'G', action: 'Grab (move) the active bone — Pose mode; click or Enter confirms, Esc cancels' },
  { keys: 'R', action: 'Rotate the active bone — Pose mode' },
  { keys: 'S', action: 'Scale the active bone — Pose mode' },
  {
    keys: 'X / Y / Z, digits',
    action:
      'During G / R / S: constrain to an axis (twice: local), type the value (R Z 45 Enter); Shift precise, Ctrl snaps',
  },
  {
    keys: 'Alt+G / Alt+R / Alt+S',
    action:
      "Clear the location / rotation / scale of the selected bones' hand-made pose — Pose mode (a clip's keys are edited on the timeline)",
  },
  { keys: 'Ctrl+C / Ctrl+V', action: 'Copy / paste the pose of the selected bones — Pose mode' },
  { keys: 'Ctrl+Shift+V', action: 'Paste the copied pose flipped onto the .L/.R twins — Pose mode' },
  { keys: 'Ctrl+Shift+M', action: 'Select the mirror (.L/.R twin) of the selected bones' },
  { keys: 'E', action: 'Extrude a child from the active bone — Edit mode (G and R move and rotate joints there)' },
  { keys: 'X / Delete', action: 'Delete the selected bones (children move up to the parent)' },
  { keys: 'Tab', action: 'Toggle Edit / Object mode (with the viewport focused; Shift+Tab moves the focus on)' },
  { keys: 'A', action: 'Select all bones' },
  { keys: 'Alt+A', action: 'Select none' },
  { keys: 'F / Numpad .', action: 'Frame the selection' },
  {
    keys: 'Numpad 1 / 3 / 7',
    action: 'Front / right / top view, orthographic (Ctrl: back / left / bottom); orbiting goes back to perspective',
  },
  { keys: 'Numpad 5', action: 'Perspective / orthographic' },
  { keys: 'Home', action: 'Frame everything' },
  { keys: 'Space', action: 'Play / pause the clip' },
  { keys: 'I', action: 'Insert keyframe for the selected bones (menu: location, rotation, scale, all)' },
  { keys: '← / →', action: 'Previous / next frame' },
  { keys: '↓ / ↑', action: 'Previous / next key' },
  { keys: 'F2', action: 'Rename the active bone' },
  { keys: 'Ctrl+Z', action: 'Undo' },
  { keys: 'Ctrl+Shift+Z / Ctrl+Y', action: 'Redo' },
  { keys: '?', action: 'Show this list' },
  { keys: 'Esc', action: 'Close a dialog, cancel a drag' },
];

/** Alt+G / Alt+R / Alt+S: Blender's clear location / rotation / scale. */
const CLEAR_KEYS: Readonly<Record<string, PoseChannel>> = { g: 'translation', r: 'rotation', s: 'scale' };

/** The letter pressed with Alt: on a Mac, Option turns G into ©, so the key's place names it then. */
function altLetter(e: KeyboardEvent, key: string): string {
  return /^[a-z]$/.test(key) ? key : /^Key[A-Z]$/.test(e.code) ? e.code.slice(3).toLowerCase() : key;
}

/** The numpad's views by `code` (Num Lock on or off), as in Blender; Ctrl looks from the opposite side. */
function numpadView(code: string, ctrl: boolean): (() => void) | null {
  switch (code) {
    case 'Numpad1':
      return () => viewportBridge.viewFrom(ctrl ? 'back' : 'front');
    case 'Numpad3':
      return () => viewportBridge.viewFrom(ctrl ? 'left' : 'right');
    case 'Numpad7':
      return () => viewportBridge.viewFrom(ctrl ? 'bottom' : 'top');
    case 'Numpad5':
      return () => viewportBridge.toggleProjection();
    case 'NumpadDecimal':
      return () => editorStore.getState().requestFrame('selected');
  }
  return null;
}

/** Several bones deleted as one undo step. */
function deleteBones(names: readonly string[]): Command {
  return {
    label: names.length === 1 ? `Delete "${names[0]}"` : `Delete ${names.length} bones`,
    apply: (state: EditState) => names.reduce((s, name) => deleteBoneCommand(name).apply(s), state),
  };
}

/** Handles a keydown on the window; returns true when it was a shortcut. */
export function handleShortcut(e: KeyboardEvent): boolean {
  const s = editorStore.getState();
  if (s.confirmation || e.defaultPrevented) return false;
  if (s.draft) return true; // a modal drag owns the keyboard until it is confirmed or cancelled
  if (s.panel) {
    if (e.key === 'Escape') s.openPanel(null);
    return e.key === 'Escape';
  }
  if (isTypingInField(e.target)) return false;
  const ctrl = e.ctrlKey || e.metaKey;
  const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;

  if (ctrl && key === 'z') return (e.shiftKey ? s.redo() : s.undo(), true);
  if (ctrl && key === 'y') return (s.redo(), true);
  if (key === 'Tab') {
    // Tab keeps moving the focus through the page except on the viewport (or nothing focused). Shift+Tab
    // always moves it, so that the keyboard is never trapped on the viewport.
    const onCanvas = e.target instanceof HTMLCanvasElement || e.target === document.body;
    if (!onCanvas || ctrl || e.shiftKey) return false;
    s.setMode(s.mode === 'edit' ? 'object' : 'edit');
    return true;
  }
  if (ctrl && !e.altKey) {
    if (key === 'm' && e.shiftKey) return (selectMirror(s), true);
    // A text selection on the page is copied as text, as anywhere else.
    const textSelected = !(document.getSelection()?.isCollapsed ?? true);
    if (s.mode === 'pose' && key === 'c' && !e.shiftKey && !textSelected) return (copyPose(s), true);
    if (s.mode === 'pose' && key === 'v') return (pastePose(s, e.shiftKey), true);
  }
  const clearing = e.altKey && !ctrl && !e.shiftKey ? CLEAR_KEYS[altLetter(e, key)] : undefined;
  if (clearing) return (clearPoseChannel(s, clearing), true);
  const view = e.altKey || e.shiftKey ? null : numpadView(e.code, ctrl);
  if (view) return (view(), true);
  if (ctrl || (e.altKey && key !== 'a')) return false;
  const onButton = e.target instanceof HTMLButtonElement || e.target instanceof HTMLAnchorElement;

  switch (key) {
    case '?':
      s.openPanel('shortcuts');
      return true;
    case 'g':
      viewportBridge.startPoseDrag('grab');
      return true;
    case 'r':
      viewportBridge.startPoseDrag('rotate');
      return true;
    case 's':
      viewportBridge.startPoseDrag('scale');
      return true;
    case 'e':
      if (s.mode !== 'edit') return false;
      viewportBridge.startPoseDrag('grab', true);
      return true;
    case 'x':
    case 'Delete':
      if (s.selection.length) s.run(deleteBones(s.selection));
      return true;
    case 'a':
      if (e.altKey) s.select([]);
      else s.selectAll();
      return true;
    case 'f':
      s.requestFrame('selected');
      return true;
    case 'Home':
      s.requestFrame('all');
      return true;
    case ' ':
      if (onButton) return false; // Space presses the focused button
      s.togglePlay();
      return true;
    case 'i':
      openInsertMenu();
      return true;
    case 'ArrowLeft':
    case 'ArrowRight':
    case 'ArrowUp':
    case 'ArrowDown':
      return timelineArrow(key, e.target);
    case 'F2':
      if (s.active) s.setRenaming(s.active);
      return true;
    case 'Escape':
      if (s.error) s.showError(null);
      return true;
  }
  return false;
}
