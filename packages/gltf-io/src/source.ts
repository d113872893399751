import type { Document } from '@gltf-transform/core';
import type { RigDocument } from '@bonework/skeleton';

/**
 * What export needs to write an edited model back into the file it came from: the glTF-Transform Document
 * (never modified: export works on a clone) and how the imported model maps onto it. Comparing the edited
 * model with `imported` by identity tells what the editor touched; everything else is written back as read.
 */
export interface GltfSource extends SourceMapping {
  /** The file as a glTF-Transform Document, parsed on first use (import itself does not need it). */
  gltf(): Promise<Document>;
  /** The model exactly as importGltf returned it. */
  readonly imported: RigDocument;
  /** The file's `extensionsUsed`: export reports those it cannot write back (absent: none known). */
  readonly extensionsUsed?: readonly string[];
}

/** How the imported model maps onto the file's lists. */
export interface SourceMapping {
  /** Bone index (of `imported`) → glTF node index. */
  readonly nodeOfBone: readonly number[];
  /** glTF node index → the node's name in the file (before names were made unique). */
  readonly nodeNames: readonly string[];
  /** Per mesh: model primitive index → glTF primitive index. */
  readonly primitiveOf: readonly (readonly number[])[];
  /** Per animation: glTF channel indices that became tracks (in track order). */
  readonly channelsOf: readonly (readonly number[])[];
  /** Per animation: its name in the file (clip names are made unique). */
  readonly animationNames: readonly string[];
}
