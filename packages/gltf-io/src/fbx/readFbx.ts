// FBX in (binary and ASCII 7.x): a rigged character (skinned meshes, skeleton, clips) as a RigDocument, or
// its skeleton and clips as a source of animations. The reader and three.js's FBXLoader are loaded with the
// first FBX, in a chunk of their own, so that nothing of them is on the path of an ordinary start.
import type { RigDocument } from '@bonework/skeleton';

export interface FbxResult {
  /** The character: its bones (names as the file spells them, `mixamorig:Hips`), meshes, skins and clips. */
  readonly document: RigDocument;
  /** Metres per file unit (0.01 for Mixamo's and Blender's centimetres). */
  readonly unitScale: number;
  readonly format: 'binary' | 'ascii';
  /** 7400 for FBX 7.4. */
  readonly version: number;
  /** What the file has that the document does not carry (textures, lights…), and what the loader noted. */
  readonly warnings: readonly string[];
}

/** Reads an FBX file's bytes; `name` names the document. Throws an FbxError naming the part for a bad file. */
export async function readFbx(bytes: Uint8Array, name = 'model'): Promise<FbxResult> {
  const { parseFbx } = await import('./parseFbx');
  return parseFbx(bytes, name);
}
