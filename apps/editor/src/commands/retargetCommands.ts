// Import animations: another file's clips, retargeted onto the document's skeleton and appended after its own
// clips, as one undo step. The retargeting itself is @bonework/skeleton's (findBoneMap, Retargeter), as the
// CLI's `rig retarget` uses it.
import { Retargeter, type BoneMap, type Clip, type Skeleton } from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';
import { uniqueClipName } from './clipCommands';

export interface RetargetImportOptions {
  readonly inPlace?: boolean;
  readonly plantFeet?: boolean;
}

/** The source's clips retargeted through `map` and appended (named as in the source, made unique). */
export function retargetClipsIn(
  state: EditState,
  source: Skeleton,
  clips: readonly Clip[],
  map: BoneMap,
  options: RetargetImportOptions = {},
): EditState {
  const target = state.rig.skeleton;
  if (target.bones.length === 0) throw new Error('The document has no skeleton to retarget onto: add or import one');
  if (clips.length === 0) throw new Error('The file has no animation clips');
  if (Object.keys(map).length === 0)
    throw new Error('No bone of the document could be mapped to one of the file (neither names nor shapes match)');
  const retargeter = new Retargeter(source, target, map);
  const made: Clip[] = [];
  for (const clip of clips) {
    const out = retargeter.retarget(clip, { inPlace: options.inPlace, plantFeet: options.plantFeet });
    made.push({ ...out, name: uniqueClipName([...state.rig.clips, ...made], out.name || 'Clip') });
  }
  return { ...state, rig: { ...state.rig, clips: [...state.rig.clips, ...made] } };
}

export const retargetClipsCommand = (
  source: Skeleton,
  clips: readonly Clip[],
  map: BoneMap,
  options: RetargetImportOptions = {},
): Command => ({
  label: `Import ${clips.length === 1 ? `animation "${clips[0].name}"` : `${clips.length} animations`}`,
  apply: (s) => retargetClipsIn(s, source, clips, map, options),
});
