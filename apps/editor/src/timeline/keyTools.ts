// What the Key menu does: runs a key tool on the active clip (the selected bones' tracks, or the whole clip
// when no bone is selected) as one undo step, and says in the status bar what came of it.
import type { SimplifyResult, SimplifyTolerance } from '@bonework/skeleton';
import type { Command } from '../commands/command';
import {
  bakeRangeCommand,
  cleanKeysCommand,
  loopMatchCommand,
  reverseKeysCommand,
  scaleKeysCommand,
  simplifyKeysCommand,
  snapKeysCommand,
} from '../commands/keyToolCommands';
import { editorStore } from '../store/store';
import { activeClip } from './actions';
import { playRange } from './playback';
import { timelineStore } from './timelineStore';

type Targets = ReadonlySet<string> | undefined;

/** The bones a tool is limited to: the selection, or none (the whole clip). */
function selectedBones(): Targets {
  const { selection } = editorStore.getState();
  return selection.length ? new Set(selection) : undefined;
}

/**
 * Runs the tool's command; says so when it changed nothing (no undo step is recorded then). Returns true
 * when the clip changed.
 */
function runTool(name: string, make: (clip: number, targets: Targets) => Command): boolean {
  const active = activeClip();
  const s = editorStore.getState();
  if (!active) {
    s.setStatus(`${name}: pick a clip first`);
    return false;
  }
  if (!s.run(make(active.index, selectedBones()))) return false;
  const changed = editorStore.getState().edit.rig.clips[active.index] !== active.clip;
  if (!changed) editorStore.getState().setStatus(`${name}: nothing to change`);
  else timelineStore.getState().set({ selectedKeys: [] }); // keys were renumbered or moved
  return changed;
}

const plural = (n: number, word: string) => `${n.toLocaleString('en')} ${word}${n === 1 ? '' : 's'}`;

/** Simplifies within the tolerance; the status bar tells how many keys remain and the largest error. */
export function simplifyKeys(tolerance: SimplifyTolerance): void {
  let result: SimplifyResult | null = null;
  const changed = runTool('Simplify', (clip, targets) =>
    simplifyKeysCommand(clip, tolerance, targets, (r) => (result = r)),
  );
  const r = result as SimplifyResult | null;
  if (!changed || !r) return;
  const e = r.maxError;
  editorStore
    .getState()
    .setStatus(
      `Simplified: ${plural(r.keys, 'key')} of ${r.originalKeys.toLocaleString('en')} remain ` +
        `(largest error ${e.rotation.toFixed(3)}°, ${Math.max(e.translation, e.scale).toPrecision(2)} units)`,
    );
}

export const cleanKeys = () => runTool('Clean', cleanKeysCommand);

export const snapKeys = () => runTool('Snap to frames', (c, t) => snapKeysCommand(c, timelineStore.getState().fps, t));

export const scaleKeysAroundPlayhead = (factor: number) =>
  runTool('Scale', (c, t) => scaleKeysCommand(c, factor, editorStore.getState().playback.time, t));

/** The play range (the clip's span when none is set). */
function range(): { start: number; end: number } {
  return playRange(activeClip()?.clip, { range: timelineStore.getState().range });
}

export const reverseKeys = () => runTool('Reverse', (c, t) => reverseKeysCommand(c, range(), t));

export const loopMatchKeys = () => runTool('Loop-match', loopMatchCommand);

export const bakeRange = () => runTool('Bake', (c, t) => bakeRangeCommand(c, range(), timelineStore.getState().fps, t));
