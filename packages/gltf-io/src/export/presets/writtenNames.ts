// The name each bone is written under for a preset: its engine name when a naming is asked for and the bone
// has a humanoid role (the role finder of @bonework/skeleton), else its own; Godot's importer replaces ':' and
// '/', so they become '_' here, where a clash can still be seen. Names stay unique: a bone whose name an engine
// name takes gets a number, with a warning.
import { edits, humanoidRoles, type RigDocument } from '@bonework/skeleton';
import type { GltfSource } from '../../source';
import { engineBoneName, type BoneNaming } from './boneNames';

export function writtenNames(
  doc: RigDocument,
  source: GltfSource | null,
  naming: BoneNaming,
  sanitize: boolean,
  warn: (message: string) => void,
): Map<string, string> {
  const bones = doc.skeleton.bones;
  const wanted = bones.map((bone) => (sanitize ? bone.name.replace(/[:/]/g, '_') : bone.name));
  const fromRole = new Set<number>();
  if (naming !== 'keep') {
    for (const [role, { bone }] of humanoidRoles(doc.skeleton)) {
      const name = engineBoneName(naming, role);
      if (name === null) continue;
      wanted[bone] = name;
      fromRole.add(bone);
    }
  }
  // Engine names first, then the others in bone order; a name already taken gets .001, .002…
  const taken = new Set<string>();
  const out = new Map<string, string>();
  const order = [...fromRole, ...bones.map((_, i) => i).filter((i) => !fromRole.has(i))];
  for (const i of order) {
    let name = wanted[i];
    if (taken.has(name)) {
      const unique = edits.uniqueBoneName(taken, name);
      warn(`bone "${bones[i].name}": "${name}" is taken by another bone; written as "${unique}"`);
      name = unique;
    }
    taken.add(name);
    out.set(bones[i].name, name);
  }
  // The file's own names were not unique (the model numbered them): say that the written ones differ.
  if (source) {
    const seen = new Map<string, number>();
    for (const name of source.nodeNames) seen.set(name, (seen.get(name) ?? 0) + 1);
    const repeated = [...seen].filter(([name, n]) => n > 1 && name !== '').map(([name]) => `"${name}"`);
    if (repeated.length > 0)
      warn(
        `nodes named ${repeated.join(', ')} more than once in the file are written with unique names (engines address bones by name)`,
      );
  }
  return out;
}
