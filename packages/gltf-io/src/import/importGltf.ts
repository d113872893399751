import { readDocument, type GltfInput } from '../read';
import { convertDocument, type ImportResult } from './convert';

export interface ImportOptions {
  /** Name of the model (default: the glTF's first scene name, else "model"). */
  readonly name?: string;
}

/**
 * glTF or GLB → the Bonework model. Broken files give a GltfError naming the part; nothing is fetched.
 * The result keeps the glTF-Transform Document so that exportGltf writes back what the model does not carry.
 */
export async function importGltf(input: GltfInput, options: ImportOptions = {}): Promise<ImportResult> {
  const gltf = await readDocument(input);
  const name = options.name ?? (gltf.getRoot().listScenes()[0]?.getName() || 'model');
  return convertDocument(gltf, name);
}
