// Bad input on export, checked before anything is written (every export, whatever the preset): what would
// make a broken file is an ExportError naming the part; what glTF cannot hold and nothing depends on (a clip
// with no keys, a track with no keys) is left out with a warning. The document given is never changed.
import type { Clip, RigDocument } from '@bonework/skeleton';
import { firstNonFinite } from '../../preflight/accessors';
import { ExportError } from './exportError';

function notFinite(part: string, what: string, values: ArrayLike<number>, per: number): void {
  const at = firstNonFinite(values);
  if (at < 0) return;
  const element = Math.floor(at / per);
  throw new ExportError(
    'not-finite',
    part,
    `${what} ${element} is ${String(values[at])}; every value must be a finite number`,
  );
}

/**
 * glTF says a skinned mesh's own node transform is ignored (only the joints move it); we, three.js and the
 * validator follow that, but Babylon.js moves the mesh with its keyed node (its quirk, held by a test in
 * babylon-oracle.test.ts). The file is valid, so it is written, with a warning naming what will play apart.
 */
function warnSkinnedNodeKeys(doc: RigDocument, warn: (message: string) => void): void {
  const skinnedNodes = new Set(doc.instances.filter((i) => i.skin >= 0).map((i) => i.node));
  for (const clip of doc.clips) {
    const keyed = [...new Set(clip.tracks.filter((t) => skinnedNodes.has(t.target)).map((t) => t.target))];
    for (const node of keyed)
      warn(
        `clip "${clip.name}" keys "${node}", the node of a skinned mesh: glTF ignores its transform for the mesh (three.js and Bonework do), but Babylon.js moves the mesh with it; key a joint instead to play the same everywhere`,
      );
  }
}

/** The document as it can be written, or an ExportError for what cannot; `warn` says what was left out. */
export function checkDocument(doc: RigDocument, warn: (message: string) => void): RigDocument {
  const seen = new Set<string>();
  for (const bone of doc.skeleton.bones) {
    if (seen.has(bone.name))
      throw new ExportError(
        'name-clash',
        `bone "${bone.name}"`,
        'two bones have this name; rename one before exporting',
      );
    seen.add(bone.name);
    for (const field of ['translation', 'rotation', 'scale'] as const) {
      const values = bone.rest[field];
      if (values.some((v) => !Number.isFinite(v)))
        throw new ExportError(
          'not-finite',
          `bone "${bone.name}"`,
          `rest ${field} is (${values.join(', ')}); every value must be a finite number`,
        );
    }
  }
  for (const skin of doc.skins) {
    if (skin.joints.length === 0)
      throw new ExportError(
        'empty-skin',
        `skin "${skin.name}"`,
        'has no joints (glTF needs at least one); bind the mesh again',
      );
    notFinite(`skin "${skin.name}"`, 'inverse bind matrix of joint', skin.inverseBindMatrices, 16);
  }
  doc.meshes.forEach((mesh, m) =>
    mesh.primitives.forEach((primitive, p) =>
      notFinite(`mesh "${mesh.name || m}" primitive ${p}`, 'position of vertex', primitive.positions, 3),
    ),
  );
  warnSkinnedNodeKeys(doc, warn);
  let changed = false;
  const clips: Clip[] = [];
  for (const clip of doc.clips) {
    const tracks = clip.tracks.filter((track) => {
      const part = `clip "${clip.name}" track ${track.target}.${track.path}`;
      if (track.times.length === 0) {
        warn(`${part} has no keys; left out`);
        return false;
      }
      notFinite(part, 'key time', track.times, 1);
      notFinite(part, 'value of key', track.values, track.values.length / track.times.length);
      return true;
    });
    if (tracks.length === 0) {
      warn(`clip "${clip.name}" has no keys (glTF needs at least one channel); left out`);
      changed = true;
      continue;
    }
    changed ||= tracks.length !== clip.tracks.length;
    clips.push(tracks.length === clip.tracks.length ? clip : { ...clip, tracks });
  }
  return changed ? { ...doc, clips } : doc;
}
