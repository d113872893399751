/** Files as the user gave them (a .glb, or a .gltf with its .bin and images): what "Revert to saved" reopens. */
export interface NamedBytes {
  readonly name: string;
  readonly bytes: Uint8Array;
}

export interface FileSet {
  /** Document name: the main file's name without extension. */
  readonly name: string;
  readonly files: readonly NamedBytes[];
}

/** The document name for a set of files: the .glb or .gltf among them, without its extension. */
export function documentNameOf(fileNames: readonly string[]): string {
  const main = fileNames.find((n) => /\.(glb|gltf)$/i.test(n)) ?? fileNames[0] ?? 'Untitled';
  return main.replace(/^.*[\\/]/, '').replace(/\.[^.]+$/, '') || 'Untitled';
}
