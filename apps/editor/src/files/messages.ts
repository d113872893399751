// What to tell the user when a file does not open, or opens with warnings. gltf-io's message is exact (it
// names the part of the file) and stays as it is; the catalogue adds, per error code, what to do about it, in the
// language shown (i18n/en.ts, i18n/de.ts).
import type { GltfErrorCode } from '@bonework/gltf-io';
import { en } from '../i18n/en';
import { t } from '../i18n/i18n';

/** One plain next step for every kind of GltfError, in English (the catalogue's reference text). */
export const ERROR_HINTS: Readonly<Record<GltfErrorCode, string>> = en.errors.gltf;

/** The next step for an error in the file `fileName` (a .glb or a .gltf), by its code, in the language shown. */
export function errorHint(code: GltfErrorCode, fileName: string): string {
  // A .glb is opened by itself, with nothing beside it: where the .gltf hint says to open files with it, its own.
  const glb = /\.glb$/i.test(fileName) && code in en.errors.glb;
  return t(glb ? `errors.glb.${code}` : `errors.gltf.${code}`);
}

/** A failed open: the exact cause (file name and gltf-io's message) and the hint for it. */
export interface OpenError {
  readonly cause: string;
  readonly hint: string;
}

/** The hint for files with no model among them, in English. */
export const NO_MODEL_HINT = en.errors.noModel;

export function openErrorOf(
  error: unknown,
  fileName: string,
  isGltfError: (e: unknown) => e is { code: GltfErrorCode; message: string },
): OpenError {
  const cause = (message: string) => t('errors.fileCause', { file: fileName, message });
  if (isGltfError(error)) return { cause: cause(error.message), hint: errorHint(error.code, fileName) };
  if (error instanceof Error && error.name === 'NoModelError')
    return { cause: error.message, hint: t('errors.noModel') };
  if (error instanceof Error && error.name === 'FbxError')
    return { cause: cause(error.message), hint: t('errors.fbx') };
  return { cause: cause(error instanceof Error ? error.message : String(error)), hint: t('errors.unknown') };
}

/** Import warnings that have something to do about them, and what. */
const WARNING_HINTS: readonly (readonly [RegExp, (match: RegExpMatchArray) => string])[] = [
  [/file "([^"]+)" is missing/, (m) => t('errors.missingTexture', { file: m[1] })],
  [/is not a (PNG|JPEG|WebP) image/, (m) => t('errors.notAnImage', { format: m[1] })],
];

/** The warnings as shown: each one verbatim, followed by its hint when it has one. */
export function warningTexts(warnings: readonly string[]): string[] {
  return warnings.map((warning) => {
    for (const [pattern, hint] of WARNING_HINTS) {
      const match = warning.match(pattern);
      if (match) return `${warning}. ${hint(match)}`;
    }
    return warning;
  });
}
