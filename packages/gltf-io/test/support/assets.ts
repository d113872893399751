// The Khronos sample models in ../shared/assets/gltf (beside the repository; see its INDEX.md).
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ASSETS = fileURLToPath(new URL('../../../../../shared/assets/gltf/', import.meta.url));

export interface SampleFile {
  readonly model: string;
  /** glTF-Binary, glTF (external files) or glTF-Embedded. */
  readonly variant: string;
  readonly path: string;
}

const VARIANTS = ['glTF-Binary', 'glTF', 'glTF-Embedded'];

/** Every model in every variant present. */
export function sampleFiles(): SampleFile[] {
  const files: SampleFile[] = [];
  for (const model of readdirSync(ASSETS).sort()) {
    for (const variant of VARIANTS) {
      const dir = join(ASSETS, model, variant);
      if (!existsSync(dir)) continue;
      const main = readdirSync(dir).find((f) => f.endsWith('.glb') || f.endsWith('.gltf'));
      if (main) files.push({ model, variant, path: join(dir, main) });
    }
  }
  return files;
}

/** The preferred file of a model: the GLB when there is one. */
export function sampleFile(model: string): SampleFile {
  const file = sampleFiles().find((f) => f.model === model);
  if (!file) throw new Error(`no sample model ${model} in ${ASSETS}`);
  return file;
}

/** Models with a skin (read from the file, not from a list kept by hand). */
export function skinnedModels(): string[] {
  return [...new Set(sampleFiles().map((f) => f.model))].filter((model) => {
    const json = readJson(sampleFile(model).path);
    return Array.isArray(json.skins) && json.skins.length > 0;
  });
}

/** The glTF JSON of a .gltf or .glb file. */
export function readJson(path: string): { [key: string]: any } {
  const bytes = readFileSync(path);
  if (path.endsWith('.gltf')) return JSON.parse(bytes.toString('utf8'));
  const length = bytes.readUInt32LE(12);
  return JSON.parse(bytes.subarray(20, 20 + length).toString('utf8'));
}
