// What to tell the user when a file does not open, or opens with warnings. gltf-io's message is exact (it
// names the part of the file) and stays as it is; this table adds, per kind of error, what to do about it.
import type { GltfErrorCode } from '@bonework/gltf-io';

const DAMAGED =
  'The file is damaged or was written by a faulty exporter: export it again from your 3D tool (the Khronos glTF Validator shows the details).';

/** One plain next step for every kind of GltfError. */
export const ERROR_HINTS: Readonly<Record<GltfErrorCode, string>> = {
  truncated: 'The file ends too early, probably cut off while downloading or copying: download or export it again.',
  'bad-magic': 'The file is not a glTF binary (GLB): export it again as .glb, or open the .gltf with its files.',
  'bad-version': 'Only glTF 2.0 files open here: export the model again as glTF 2.0 (.glb or .gltf).',
  'bad-json': 'The .gltf is not readable JSON text: export it again, or open the .glb version of the model.',
  'out-of-bounds': DAMAGED,
  'bad-reference': DAMAGED,
  'joint-out-of-range':
    'The skin weights point at bones that do not exist: export the model again with its armature and skin.',
  'bad-weights': 'Some skin weights are invalid: normalize the weights in your 3D tool and export again.',
  'node-cycle': DAMAGED,
  'multiple-parents': DAMAGED,
  'missing-resource':
    'The model keeps its data in other files: open it together with the files it names (select them all, or drop them at once), or export it again as one self-contained .glb.',
  'bad-uri': 'Data embedded in the file is damaged: export it again.',
  'network-uri': 'Nothing is downloaded here: save the file it names next to the .gltf and open both together.',
  'outside-folder':
    'The .gltf names a file outside its own folder: move that file next to the .gltf, fix the path in the file (or export it again), and open them together.',
  'unsupported-extension':
    'The file needs a glTF extension this editor cannot read: export it again without that extension (for example without compression).',
  'absurd-count': DAMAGED,
  'count-mismatch': DAMAGED,
  'too-deep':
    'The file nests its nodes or extras deeper than any real model, so it is damaged or made to break loaders: export it again from your 3D tool.',
  'bad-animation': 'An animation in the file is broken: fix or remove it in your 3D tool and export again.',
  invalid: DAMAGED,
};

/** A .glb is opened by itself, with nothing beside it: where the .gltf hint says to open files with it, this. */
const GLB_HINTS: Partial<Record<GltfErrorCode, string>> = {
  'network-uri':
    'Nothing is downloaded here, and this .glb names a file on the web: export the model again as one self-contained .glb, with its textures and data inside.',
};

/** The next step for an error in the file `fileName` (a .glb or a .gltf). */
export function errorHint(code: GltfErrorCode, fileName: string): string {
  return (/\.glb$/i.test(fileName) && GLB_HINTS[code]) || ERROR_HINTS[code];
}

/** A failed open: the exact cause (file name and gltf-io's message) and the hint for it. */
export interface OpenError {
  readonly cause: string;
  readonly hint: string;
}

export const NO_MODEL_HINT =
  'Choose a .glb or .fbx file, or a .gltf together with its .bin and image files. Other formats (OBJ, BLEND) need converting to glTF first, e.g. by exporting from Blender.';
const FBX_HINT =
  'Export the FBX again as a binary FBX 7.4 or later with its armature (Blender: File › Export › FBX), or export it as glTF (.glb) instead.';
const UNKNOWN_HINT = 'Try exporting the file again; if it still fails, check it with the Khronos glTF Validator.';

export function openErrorOf(
  error: unknown,
  fileName: string,
  isGltfError: (e: unknown) => e is { code: GltfErrorCode; message: string },
): OpenError {
  if (isGltfError(error)) return { cause: `${fileName}: ${error.message}`, hint: errorHint(error.code, fileName) };
  if (error instanceof Error && error.name === 'NoModelError') return { cause: error.message, hint: NO_MODEL_HINT };
  if (error instanceof Error && error.name === 'FbxError')
    return { cause: `${fileName}: ${error.message}`, hint: FBX_HINT };
  return { cause: `${fileName}: ${error instanceof Error ? error.message : String(error)}`, hint: UNKNOWN_HINT };
}

/** Import warnings that have something to do about them, and what. */
const WARNING_HINTS: readonly (readonly [RegExp, (match: RegExpMatchArray) => string])[] = [
  [/file "([^"]+)" is missing/, (m) => `To see the texture, open the model again together with ${m[1]}.`],
  [
    /is not a (PNG|JPEG|WebP) image/,
    (m) =>
      `The texture file is not a real ${m[1]} image: save it again from an image editor, then reopen the model with it.`,
  ],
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
