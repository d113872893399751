// The one rule for the files a .gltf names: a relative URI is a path inside the .gltf's folder, or it is
// refused. Node reads only those paths (node.ts adds the symlink check), the browser looks the files the user
// chose up by them (resources.ts), and export names the files it writes itself (export/fileNames.ts).
import { GltfError } from './errors';

export type FolderPath = { readonly path: string } | { readonly refused: string };

/**
 * A relative URI as a `/`-separated path inside its folder: percent-decoded, `\` read as `/` (as Windows
 * would), `.` and empty segments dropped, `..` applied. Refused, with how it gets out: a path that climbs out
 * of the folder, an absolute path or drive letter, a NUL. Callers deal with `data:` and network URIs first.
 */
export function folderPathOf(uri: string): FolderPath {
  const text = decodePercent(uri).replace(/\\/g, '/');
  if (text.includes('\0')) return { refused: 'a NUL character' };
  if (text.startsWith('/') || /^[a-z]:/i.test(text)) return { refused: 'an absolute path' };
  const segments: string[] = [];
  for (const segment of text.split('/')) {
    if (segment === '' || segment === '.') continue;
    if (segment !== '..') segments.push(segment);
    else if (segments.pop() === undefined) return { refused: 'through ..' };
  }
  return { path: segments.join('/') };
}

/** The one-line refusal of a URI outside the folder; `how` says how it gets out. Never any of a file's bytes. */
export function outsideFolder(part: string, uri: string, how: string, folder = 'the .gltf'): GltfError {
  return new GltfError(
    'outside-folder',
    part,
    `"${uri}" resolves outside the folder of ${folder} (${how}); only files inside it are read`,
  );
}

/** A name for an output file: no folder part and nothing a path reads specially, so it stays in its folder. */
export function isPlainFileName(name: string): boolean {
  return name !== '' && name !== '.' && name !== '..' && !/[/\\\0]/.test(name);
}

function decodePercent(uri: string): string {
  try {
    return decodeURIComponent(uri);
  } catch {
    return uri; // a malformed escape names a file with a literal `%` (and `..` is still checked)
  }
}
