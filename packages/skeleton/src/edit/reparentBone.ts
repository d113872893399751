// Move a bone (with its subtree) under another parent, keeping its world rest; scenes follow.
import type { RigDocument } from '../document';
import { reparentBone as reparentInSkeleton } from '../rig/skeleton';
import { pruneChains } from './pruneChains';
import { scenesAfter } from './shared';

/** `parent` null makes the bone a root of the scenes it was in. Throws SkeletonError for a cycle. */
export function reparentBone(doc: RigDocument, name: string, parent: string | null): RigDocument {
  const skeleton = reparentInSkeleton(doc.skeleton, name, parent);
  if (skeleton === doc.skeleton) return doc;
  return pruneChains({ ...doc, skeleton, scenes: scenesAfter(doc, skeleton) });
}
