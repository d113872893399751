import type { GltfError } from './errors';
import { checkAccessors } from './preflight/accessors';
import { resolveBuffers } from './preflight/buffers';
import { checkHierarchy } from './preflight/hierarchy';
import type { Json } from './preflight/json';
import { findSkinErrors } from './preflight/skinning';
import { checkInput, type GltfInput } from './read';

export interface KhronosReport {
  readonly errors: number;
  readonly warnings: number;
  readonly infos: number;
  readonly hints: number;
  /** The first messages, "code at pointer: message", errors first. */
  readonly messages: readonly string[];
}

/**
 * Runs the Khronos glTF validator (npm `gltf-validator`, Node and browser) on GLB bytes or on a `.gltf`
 * with its files (`main` names the .gltf in the map). External files are served from the map only.
 */
export async function validateWithKhronos(
  input: Uint8Array | { readonly files: ReadonlyMap<string, Uint8Array>; readonly main: string },
): Promise<KhronosReport> {
  const bytes = input instanceof Uint8Array ? input : input.files.get(input.main);
  if (!bytes) throw new RangeError(`validateWithKhronos: no file "${(input as { main: string }).main}"`);
  const files = input instanceof Uint8Array ? new Map<string, Uint8Array>() : input.files;
  // Loaded on first use: the validator is large, and the editor's bundle should not carry it unless asked.
  const { validateBytes } = await import('gltf-validator');
  const report = await validateBytes(bytes, {
    maxIssues: 50,
    externalResourceFunction: async (uri: string) => {
      const found = files.get(uri) ?? files.get(decodeURIComponent(uri));
      if (!found) throw new Error(`no file "${uri}"`);
      return found;
    },
  });
  const issues = report.issues;
  return {
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages: [...issues.messages]
      .sort((a, b) => a.severity - b.severity)
      .slice(0, 20)
      .map((m) => `${m.code}${m.pointer ? ` at ${m.pointer}` : ''}: ${m.message}`),
  };
}

/**
 * Bonework's own skin check for `rig validate`: the structural preflight (a GltfError is thrown for the first
 * defect that stops import), then every skin error the Khronos validator reports that import tolerates (see
 * findSkinErrors), as a list. A skeleton root that is not a common root, for one, is repaired on export.
 */
export function skinErrors(input: GltfInput): GltfError[] {
  const checked = checkInput(input);
  const root = checked.json as unknown as Json;
  const buffers = resolveBuffers(root, checked.resources, checked.bin);
  // The preflight has bounded the accessors already: no second budget.
  const accessors = checkAccessors(root, buffers, Infinity);
  return findSkinErrors(root, accessors, buffers, checkHierarchy(root));
}
