// Delete an animation clip. Clips refer to bones by name and nothing refers to a clip, so nothing else changes.
import type { RigDocument } from '../document';
import { EditError } from './editError';

export function deleteClip(doc: RigDocument, index: number): RigDocument {
  if (!doc.clips[index]) throw new EditError('unknown-clip', `there is no clip ${index}`);
  return { ...doc, clips: doc.clips.filter((_, i) => i !== index) };
}
