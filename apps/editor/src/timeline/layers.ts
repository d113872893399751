// Clip layers of the timeline (EditState.layers: undone and autosaved with the document, never exported): which of
// them apply to a document (a clip index that no longer exists drops out), kept as one array while nothing changes
// so the runtime's layered sampler is compiled once; the edit that sets them, and the bake command.
import { bakeLayers, compileSkeleton, type RigDocument, type RuntimeLayer } from '@bonework/skeleton';
import type { Command } from '../commands/command';
import type { EditState } from '../model/editState';
import { uniqueClipName } from '../commands/clipCommands';

let memo: { clips: RigDocument['clips']; layers: readonly RuntimeLayer[]; valid: readonly RuntimeLayer[] } | null =
  null;

/** The layers whose clip the document has, the same array while the clips and layers stay the same. */
export function activeLayers(rig: RigDocument, layers: readonly RuntimeLayer[]): readonly RuntimeLayer[] {
  if (memo && memo.clips === rig.clips && memo.layers === layers) return memo.valid;
  const valid = layers.filter((l) => l.clip >= 0 && l.clip < rig.clips.length);
  memo = { clips: rig.clips, layers, valid: valid.length === layers.length ? layers : valid };
  return memo.valid;
}

const NONE: readonly RuntimeLayer[] = [];

/** The state's layers (none in a state made before layers were kept there). */
export const layersOf = (s: EditState): readonly RuntimeLayer[] => s.layers ?? NONE;

/** The layer list replaced, one undo step (none when it is the same list). */
export const setLayersCommand = (label: string, layers: readonly RuntimeLayer[]): Command => ({
  label,
  apply: (s) => (layers === layersOf(s) ? s : { ...s, layers }),
});

/**
 * Bakes the base clip with its layers into a new clip (appended, named "<base> layered"), one undo step: glTF has
 * no layers, so this is what export and other engines play. Refused (nothing changes) without a base or layers.
 */
export const bakeLayersCommand = (base: number, layers: readonly RuntimeLayer[], fps: number): Command => ({
  label: 'Bake layers',
  apply: (s) => {
    const clip = s.rig.clips[base];
    const valid = activeLayers(s.rig, layers);
    if (!clip) throw new Error('Bake layers: choose the base clip first');
    if (valid.length === 0) throw new Error('Bake layers: add a layer over the clip first');
    const baked = bakeLayers(
      compileSkeleton(s.rig.skeleton),
      clip,
      valid.map((l) => ({ ...l, clip: s.rig.clips[l.clip] })),
      { fps, name: uniqueClipName(s.rig.clips, `${clip.name} layered`) },
    );
    return { ...s, rig: { ...s.rig, clips: [...s.rig.clips, baked] }, layers: NONE };
  },
});
