import { checkInput, documentOf, type GltfInput } from '../read';
import type { GltfSource } from '../source';
import { convertDocument, type ImportResult } from './convert';
import { canReadDirectly, readDirectly } from './direct';
import { imageWarnings } from './imageWarnings';
import { repairDocumentKeyTimes } from './keyTimes';

export interface ImportOptions {
  /** Name of the model (default: the glTF's first scene name, else "model"). */
  readonly name?: string;
}

/**
 * glTF or GLB → the Bonework model. Broken files give a GltfError naming the part; nothing is fetched.
 * The result's source gives the glTF-Transform Document so that exportGltf writes back what the model does
 * not carry. Files without data-changing extensions are read directly (the Document is parsed only when
 * export needs it); the others through glTF-Transform. A missing or undecodable texture is a warning, not an
 * error: the model imports without it.
 */
export async function importGltf(input: GltfInput, options: ImportOptions = {}): Promise<ImportResult> {
  const checked = checkInput(input);
  const name = options.name ?? (checked.json.scenes?.[0]?.name || 'model');
  const extensionsUsed = checked.json.extensionsUsed ?? [];
  if (canReadDirectly(checked.json)) {
    const { document, mapping, warnings } = readDirectly(checked.json, checked.bin, checked.resources, name);
    let gltf: ReturnType<GltfSource['gltf']> | null = null;
    // The Document export writes back from gets the key-time repairs the model has (warned about once, above).
    const repaired = async () => {
      const parsed = await documentOf(checked);
      repairDocumentKeyTimes(parsed);
      return parsed;
    };
    const source: GltfSource = {
      ...mapping,
      imported: document,
      extensionsUsed,
      gltf: () => (gltf ??= repaired()),
    };
    return { document, source, warnings: [...warnings, ...imageWarnings(document.images, checked.missingImages)] };
  }
  const gltf = await documentOf(checked);
  const repairs = repairDocumentKeyTimes(gltf);
  const { document, mapping, warnings } = convertDocument(gltf, name);
  const source: GltfSource = { ...mapping, imported: document, extensionsUsed, gltf: async () => gltf };
  return {
    document,
    source,
    warnings: [...repairs, ...warnings, ...imageWarnings(document.images, checked.missingImages)],
  };
}
