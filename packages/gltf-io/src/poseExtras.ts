// Bonework's pose library in a glTF: glTF has no poses, so they travel in the root's
// `extras.bonework.poseLibrary`, by bone (node) name, beside the IK chains (ikExtras.ts). Other engines
// ignore extras; Bonework reopens them. A library that cannot be read is left out with a warning.
import { poseLibraryToJson, readPoseLibrary, type LibraryPose, type RigDocument } from '@bonework/skeleton';

type Extras = Record<string, unknown>;

/** The root extras with the document's pose library written (and none left over when it has none). */
export function extrasWithPoseLibrary(extras: Extras, doc: RigDocument): Extras {
  const { bonework, ...rest } = extras;
  const others = bonework && typeof bonework === 'object' ? { ...(bonework as Extras) } : {};
  delete others.poseLibrary;
  const poses = doc.poseLibrary ?? [];
  const next = poses.length > 0 ? { ...others, poseLibrary: poseLibraryToJson(poses) } : others;
  return Object.keys(next).length > 0 ? { ...rest, bonework: next } : rest;
}

/** The pose library a file's root extras carry, or undefined (none, or unreadable: then a warning). */
export function poseLibraryFromExtras(extras: unknown, warn: (message: string) => void): LibraryPose[] | undefined {
  const value = (extras as { bonework?: { poseLibrary?: unknown } } | undefined)?.bonework?.poseLibrary;
  if (value === undefined) return undefined;
  try {
    return readPoseLibrary(value, 'extras.bonework.poseLibrary');
  } catch (error) {
    warn(`the file's pose library cannot be read (${(error as Error).message}); the model opens without it`);
    return undefined;
  }
}
