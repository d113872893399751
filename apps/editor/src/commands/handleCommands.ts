// The graph editor's handle edits, each one undo step: handle types (V), easing presets (T) and handle
// drags. The maths is packages/skeleton's (authoring/tangents.ts, handleEdits.ts).
import {
  dragHandle,
  easeSegments,
  setHandleType,
  setKeyInterpolation,
  type Easing,
  type HandleType,
  type KeyRef,
} from '@bonework/skeleton';
import type { Command } from './command';
import { onClip } from './keyCommands';

/** The T menu's presets: easings of the segment leaving each key, or Blender's plain interpolations. */
export type EasingPreset = Easing | 'linear' | 'constant';

export const EASING_LABEL: Record<EasingPreset, string> = {
  'ease-in': 'Ease in',
  'ease-out': 'Ease out',
  'ease-in-out': 'Ease in-out',
  linear: 'Linear',
  constant: 'Constant',
};

export const HANDLE_LABEL: Record<HandleType, string> = {
  'auto-clamped': 'Auto clamped',
  auto: 'Automatic',
  vector: 'Vector',
  aligned: 'Aligned',
  free: 'Free',
};

const keyWord = (refs: readonly KeyRef[]) => (refs.length === 1 ? 'key' : `${refs.length} keys`);

export const setHandleTypeCommand = (clip: number, refs: readonly KeyRef[], type: HandleType): Command =>
  onClip(clip, `Set ${keyWord(refs)}' handles to ${HANDLE_LABEL[type].toLowerCase()}`, (c) =>
    refs.length ? setHandleType(c, refs, type) : c,
  );

export const easeKeysCommand = (clip: number, refs: readonly KeyRef[], preset: EasingPreset): Command =>
  onClip(clip, `${EASING_LABEL[preset]} ${keyWord(refs)}`, (c) => {
    if (!refs.length) return c;
    return preset === 'linear' || preset === 'constant'
      ? setKeyInterpolation(c, refs, preset)
      : easeSegments(c, refs, preset);
  });

/** One handle drag: the `side` handle of a key takes `slope` per second (the other side follows unless free). */
export const dragHandleCommand = (
  clip: number,
  ref: KeyRef,
  side: 'in' | 'out',
  slope: readonly number[],
  free: boolean,
): Command => onClip(clip, `Drag ${side} handle`, (c) => dragHandle(c, ref, side, slope, free));
